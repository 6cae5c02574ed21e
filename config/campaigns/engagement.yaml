# The whole engagement at 100-300 m (issue 24 item 4; docs/FLIGHT.md "Pad,
# take-off and landing", "The engagement at 100-300 m"): the carrier rests on
# the pad at the origin; the ground cue at (-30, 0, 2) designates an intruder
# R m out and h m up flying at v m/s towards the pad (heading 180 +- 45 deg,
# level); the carrier takes off on the designation, flies out at its
# drag-limited top speed (20.9 m/s with the net's pocket), hands over to the
# pilot when its gimballed camera has the target, nets it (net physics: the
# target a body of target.mass_kg that cuts its motors in the net), flies it
# home and lands (success = `landed`; `released`: too heavy, let go, the
# carrier landed alone, is no success).
#
# Design: a full factorial of range x speed x path x mass x wind x false
# tracks x pilot is thousands of cells; this machine (2 cores shared by 4
# sessions) flies one-factor-at-a-time around a nominal cell instead:
#   nominal: R = 200 m, h = 40 m, linear 8 m/s, 1 kg, still air, no false tracks
#   each other cell changes ONE factor of the nominal (its name says which):
#   range 100 / 300 m; height 20 / 60 m; speed 4 / 12 m/s; path random /
#   evader (flee) / recorded (UZH-FPV indoor_forward_3, 100 m: the recording
#   lasts 50 s); mass 0.5 / 2 kg; wind 3+3 m/s with Dryden turbulence;
#   2 false tracks (birds).
# The interceptor flies every cell (50 flights; recorded 20); pn the nominal
# and v4 cells only, 20 flights each: single flights took 1-3.5 s of wall
# each on this loaded machine (pn's misses run the whole 180 s), so 710
# flights is what fits in the ~20 min this campaign could have here. The thesis planner
# (pilot rmp, planner.profile thesis) is not flown: it refuses the gimbal
# (it flies on body-frame image coordinates, docs/PERCEPTION.md "Gimbal"), and
# without the estimator it has no estimate for the outward flight to aim at
# (the engagement waits over the pad): see the campaign's description.
# Evaluation seed: campaign seed 24026 (flight seeds derived from it by cell
# and index, docs/CAMPAIGNS.md), chosen fresh for the distress rule
# (net.release_distress*) and the floor of the outward flight and the return
# (mission.floor_m) before any flight on it; 24025 (the release of a load too
# heavy to carry) and 24024 (the slippery pocket) had been flown and read
# before those; the cell recorded100_ambush flies on its own seed, 24028
# (its design changed after 24026). The engagement was tuned on run seeds
# 1000-1999 only (docs/FLIGHT.md).
# /usr/bin/python3 draws nothing here; the plots use Debian's python3.
# rmpcatch campaign config/campaigns/engagement.yaml --out docs/results/engagement --jobs 2
name: engagement
description: >-
  The engagement from the pad at 100-300 m (issue 24): cued by the ground
  sensor, take-off, outward flight at the drag-limited top speed, hand-over
  to the pilot's gimballed camera, capture in the net with contact physics,
  return and landing; success = landed. One factor at a time around the
  nominal cell (200 m, 40 m up, linear 8 m/s towards the pad, 1 kg, still
  air, no false tracks): range 100/300 m, height 20/60 m, speed 4/12 m/s,
  random/evader/recorded paths, mass 0.5/2 kg, wind, 2 false tracks; pilots
  interceptor (50 flights a cell; recorded 20) and pn (nominal and v4, 20
  flights each, for the machine's time), and the ambush pilot on the recorded
  path (50 flights). The thesis planner is not flown: it refuses the camera
  gimbal and flies on detections only, so the outward flight has no estimate
  to aim at (docs/FLIGHT.md). Analytic detector, 180 s limit.
scenario: ../scenarios/engagement_pad.yaml
seed: 24026
seeds_per_cell: 50
common_seeds: true
success: landed
set:
  scenario.duration_s: 180.0
  detector.kind: analytic
  camera.gimbal.enabled: true
  target.start: absolute
  target.position: [200.0, 0.0, 40.0]
  target.path: linear
  target.speed_mps: 8.0
  target.phi_min_deg: 135.0
  target.phi_max_deg: 225.0
  target.theta_min_deg: 90.0
  target.theta_max_deg: 90.0
  target.mass_kg: 1.0
cells:
  # the interceptor: every cell, 50 flights (recorded 20)
  - {name: nominal, set: {pilot.kind: interceptor}}
  - {name: r100, set: {pilot.kind: interceptor, target.position: [100.0, 0.0, 40.0]}}
  - {name: r300, set: {pilot.kind: interceptor, target.position: [300.0, 0.0, 40.0]}}
  - {name: h20, set: {pilot.kind: interceptor, target.position: [200.0, 0.0, 20.0]}}
  - {name: h60, set: {pilot.kind: interceptor, target.position: [200.0, 0.0, 60.0]}}
  - {name: v4, set: {pilot.kind: interceptor, target.speed_mps: 4.0}}
  - {name: v12, set: {pilot.kind: interceptor, target.speed_mps: 12.0}}
  - {name: random8, set: {pilot.kind: interceptor, target.path: random}}
  - name: evader8
    set: {pilot.kind: interceptor, target.path: evader, target.evader.strategy: flee, target.evader.speed_max_mps: 10.0}
  - name: recorded100
    seeds: 20
    set: {pilot.kind: interceptor, target.path: recorded, target.position: [100.0, 0.0, 40.0],
          target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.recorded.attitude_frame: rdf}
  - {name: m0.5, set: {pilot.kind: interceptor, target.mass_kg: 0.5}}
  - {name: m2, set: {pilot.kind: interceptor, target.mass_kg: 2.0}}
  - {name: wind, set: {pilot.kind: interceptor, wind.mean_mps: [3.0, 3.0, 0.0], wind.turbulence.enabled: true}}
  - {name: false2, set: {pilot.kind: interceptor, cue.false_targets.count: 2}}
  # pn: the nominal cell and the slow target, 20 flights each (the machine's time)
  - {name: pn_nominal, seeds: 20, set: {pilot.kind: pn}}
  - {name: pn_v4, seeds: 20, set: {pilot.kind: pn, target.speed_mps: 4.0}}
  # the ambush pilot on the recorded flight (added 2026-12-25, issue 23's best
  # pilot on recorded racing flights, with recorded_ambush.yaml's settings and
  # a softer terminal tracker, chosen on tuning seeds 1000-1001 of this cell:
  # terminal_kp 16 / kd 8 landed 33 of 60, 4 / 4 44 of 60; docs/FLIGHT.md).
  # Strikes begun only where the target is predicted to accelerate at most
  # 7 m/s² (chosen on tuning seeds 1000-1003, 120 flights: landed 85 either
  # way, peak tilt <= 35 deg in 62 of 89 caught instead of 31 of 95), so
  # evaluated on fresh seeds of its own (the other cells keep 24026): 24027
  # (50 flights, against the design without the gate: not separated), then
  # 24028 with 150 flights (docs/FLIGHT.md).
  - name: recorded100_ambush
    seed: 24028
    seeds: 150
    set: {pilot.kind: ambush, target.path: recorded, target.position: [100.0, 0.0, 40.0],
          target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.recorded.attitude_frame: rdf,
          sim.planner_rate_hz: 50.0, pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0,
          pilot.ambush.horizon_free_s: 2.5, pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6,
          pilot.ambush.terminal_s: 0.4, pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3,
          pilot.ambush.short_s: 3.0, pilot.ambush.terminal_kp: 4.0, pilot.ambush.terminal_kd: 4.0,
          pilot.ambush.strike_target_accel_max_mps2: 7.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
