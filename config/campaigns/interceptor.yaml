# The interceptor's evaluation (issue 9; docs/PLANNER.md "The interceptor",
# docs/RESULTS.md). Campaign seed 9016: a fresh seed, outside the tuning seeds
# 1000-1999, never flown before this evaluation. (Seed 9009 evaluated the
# first design, before the final-approach exit radius and the IMM estimate;
# seed 9010 the second, before the final climb's view guard; seed 9011 the
# third, before the rendered cells dropped blobs cut by the frame's border;
# seed 9012 the fourth, before the final climb's fast-then-braking profile and
# capture-speed margin; seed 9013 the sixth, before the final climb's stage
# and commit; seed 9014 the seventh, before the interceptor forbade the
# allocator's collective raise (docs/CONTROLLER.md); seed 9015 the eighth,
# before its disturbance estimate (docs/PLANNER.md); docs/RESULTS.md says what they gave. A design change after an evaluation is
# evaluated again on a fresh seed.) The common set flies the thesis's world
# (world.profile: thesis: box rule, no drag) for every pilot; the rendered
# cells drop border-cut blobs (detector.border_blobs, which that world keeps)
# for every pilot. docs/results/interceptor_field flies the same file and seed
# in the field world (--set outcome.catch_rule=net --set vehicle.aerodynamics=on).
# 50 seeds a cell, common seeds (paired comparisons), analytic detector.
# rmpcatch campaign config/campaigns/interceptor.yaml --jobs 2
name: interceptor
description: >-
  Pilots thesis (the thesis's RMP planner), interceptor, pn (proportional
  navigation on the same track) and pursuit (docs/PILOTS.md) on the catch
  protocol: stationary, linear 1-5 m/s, random 2-4 m/s, a ±3 m zigzag at 3 m/s,
  a sudden 90° turn at 4 m/s; ground dive and mountain (catching off, success =
  followed); off-protocol linear 2 m/s cells (1280x960 camera with f = 900 px;
  15 Hz camera with 50 ms latency; initial yaw 90°; 600 px initial image error);
  the rendered detector on linear 2 and 4 m/s and random 4 m/s. 50 seeds a
  cell, 40 s, analytic detector unless the cell says rendered.
scenario: ../scenarios/catch_stationary.yaml
seed: 9016
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  planner.profile: thesis
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
axes:
  pilot.kind: {values: [rmp, interceptor, pn, pursuit], labels: [thesis, interceptor, pn, pursuit]}
cells:
  - {name: stationary, set: {target.path: stationary, target.speed_mps: 0.0}}
  - {name: linear_1ms, set: {target.path: linear, target.speed_mps: 1.0}}
  - {name: linear_2ms, set: {target.path: linear, target.speed_mps: 2.0}}
  - {name: linear_3ms, set: {target.path: linear, target.speed_mps: 3.0}}
  - {name: linear_4ms, set: {target.path: linear, target.speed_mps: 4.0}}
  - {name: linear_5ms, set: {target.path: linear, target.speed_mps: 5.0}}
  - {name: random_2ms, set: {target.path: random, target.speed_mps: 2.0}}
  - {name: random_3ms, set: {target.path: random, target.speed_mps: 3.0}}
  - {name: random_4ms, set: {target.path: random, target.speed_mps: 4.0}}
  - {name: zigzag_3ms, set: {target.path: zigzag, target.speed_mps: 3.0}}
  - {name: turn_4ms, set: {target.path: turn, target.speed_mps: 4.0}}
  - name: ground_dive
    scenario: ../scenarios/ground_dive.yaml
    success: followed
    set: {scenario.duration_s: 30.0, planner.switches.catching_enabled: false, planner.profile: thesis}
  - name: mountain
    scenario: ../scenarios/mountain.yaml
    success: followed
    set: {scenario.duration_s: 30.0, planner.switches.catching_enabled: false, planner.profile: thesis}
  - name: cam1280_linear_2ms
    set: {target.path: linear, target.speed_mps: 2.0, camera.width_px: 1280, camera.height_px: 960,
          camera.fx_px: 900.0, camera.fy_px: 900.0}
  - name: cam15hz_50ms_linear_2ms
    set: {target.path: linear, target.speed_mps: 2.0, camera.rate_hz: 15.0, camera.latency_s: 0.05}
  - name: yaw90_linear_2ms
    set: {target.path: linear, target.speed_mps: 2.0, carrier.yaw_deg: 90.0}
  - name: px600_linear_2ms
    set: {target.path: linear, target.speed_mps: 2.0, target.pixel_error_px: 600.0}
  - {name: rendered_linear_2ms, set: {target.path: linear, target.speed_mps: 2.0, detector.kind: rendered, detector.border_blobs: drop}}
  - {name: rendered_linear_4ms, set: {target.path: linear, target.speed_mps: 4.0, detector.kind: rendered, detector.border_blobs: drop}}
  - {name: rendered_random_4ms, set: {target.path: random, target.speed_mps: 4.0, detector.kind: rendered, detector.border_blobs: drop}}
