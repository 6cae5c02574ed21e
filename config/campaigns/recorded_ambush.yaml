# The ambush pilot on the recorded real flights (issue 23 item 5; docs/PLANNER.md
# "The ambush pilot"): the cells of recorded.yaml (the three UZH-FPV racing
# flights of data/trajectories/, the development set; a start every 2 s while
# 8 s remain, 4 yaws, 6 m and 10 m above the carrier, 200 px image error), for
# the ambush pilot as chosen on the tuning set (recorded_tuning.yaml, seed
# 1000: chase_below_mps 4, the terminal phase and the strike settings below;
# docs/PLANNER.md "The strike's terminal phase") beside the interceptor and pn, all three with the
# same sensing (the camera on its gimbal, up to 90 deg, so that a shallow
# loiter keeps the target in view) and the same pilot rate (50 Hz: the
# ambush's; the interceptor catches 47 of the tuning set's 312 at 10 Hz and 48
# at 50 Hz). The field world (net rule, drag), analytic detector, 2 seeds a
# cell. Since 2026-12-25 all three pilots share an estimator with a third,
# constant-acceleration model (chosen on the tuning seeds 1000-1002:
# docs/PLANNER.md "A constant-acceleration model for the recorded flights"),
# and the interceptor (the ambush's chase too) leaves the estimated target
# acceleration out of its prediction. Since 2026-12-25 (later) the ambush's
# short prediction (the estimate's constant acceleration) reaches 1.5 s ahead,
# blended into the memory's replay by 3 s (short_s 3: docs/PLANNER.md "A
# longer short prediction"), and since 2026-12-25 (later still) by 1 s while
# the replay has predicted the target better than the estimate does
# (short_skilled_s 1: docs/PLANNER.md "The replay's skill"; chosen on tuning
# seeds 1000 of this set and 1000-1001 of sharp_corners.yaml, so that one
# setting serves racing laps and patrol polygons). Evaluation seed 9507,
# chosen before any of its flights was flown (the design before the terminal
# phase was evaluated on seed 9503, the terminal phase with the estimator's
# defaults on 9504, the constant-acceleration model with short_s 1 on 9505,
# short_s 3 on 9506: docs/PLANNER.md).
# 78 explicit cells x 4 yaws x 3 pilots = 936 cells, 1872 flights.
# rmpcatch campaign config/campaigns/recorded_ambush.yaml --jobs 2
name: recorded_ambush
description: >-
  The ambush pilot beside the interceptor and pn on three recorded racing
  quadrotor flights (UZH-FPV indoor_forward 3, 5 and 6, 10 Hz, up to 11.7 m/s),
  started every 2 s along each recording (while 8 s remain), at 4 yaws and 6 m
  or 10 m above the carrier; success = caught before the recording ends. The
  camera on its gimbal, 50 Hz pilots, 2 seeds a cell, analytic detector, the
  field world (net rule, drag).
scenario: ../scenarios/catch_stationary.yaml
seed: 9507
seeds_per_cell: 2
common_seeds: true
success: caught
set:
  scenario.duration_s: 60.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  world.profile: field             # drag and the net rule, for every pilot (docs/CONFIG.md "world")
  target.path: recorded
  target.start: relative
  target.pixel_error_px: 200.0
  target.recorded.attitude_frame: rdf
  camera.gimbal.enabled: true
  camera.gimbal.max_angle_deg: 90.0
  sim.planner_rate_hz: 50.0
  pilot.ambush.chase_below_mps: 4.0
  pilot.ambush.horizon_s: 4.0
  pilot.ambush.horizon_free_s: 2.5
  pilot.ambush.rise_mps: 1.25
  pilot.ambush.end_accel_scale: 0.6
  pilot.ambush.terminal_s: 0.4
  pilot.ambush.terminal_align_m: 0.4
  pilot.ambush.terminal_hold_m: 0.3
  pilot.ambush.short_s: 3.0        # the estimate's constant acceleration to 1.5 s ahead, blended into the replay by 3 s
  pilot.ambush.short_skilled_s: 1.0  # ... by 1 s while the replay predicts the target better (docs/PLANNER.md "The replay's skill")
  estimator.models:                # the defaults' two slow models, and a constant-acceleration one
    - {kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8}
    - {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1}
    - {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}
  planner.interceptor.target_accel_feedforward: 0.0
axes:
  target.recorded.yaw_deg: {values: [0.0, 90.0, 180.0, 270.0], labels: [yaw0, yaw90, yaw180, yaw270]}
  pilot.kind: {values: [interceptor, ambush, pn], labels: [interceptor, ambush, pn]}
cells:
  - {name: fwd3_t00_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 0.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t00_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 0.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t02_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 2.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t02_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 2.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t04_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 4.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t04_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 4.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t06_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 6.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t06_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 6.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t08_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 8.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t08_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 8.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t10_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 10.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t10_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 10.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t12_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 12.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t12_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 12.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t14_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 14.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t14_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 14.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t16_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 16.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t16_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 16.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t18_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 18.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t18_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 18.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t20_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 20.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t20_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 20.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t22_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 22.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t22_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 22.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t24_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 24.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t24_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 24.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t26_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 26.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t26_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 26.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t28_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 28.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t28_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 28.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t30_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 30.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t30_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 30.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t32_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 32.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t32_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 32.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t34_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 34.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t34_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 34.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t36_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 36.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t36_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 36.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t38_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 38.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t38_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 38.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd3_t40_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 40.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd3_t40_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_3.csv, target.speed_mps: 5.6, target.recorded.time_offset_s: 40.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t00_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 0.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t00_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 0.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t02_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 2.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t02_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 2.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t04_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 4.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t04_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 4.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t06_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 6.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t06_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 6.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t08_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 8.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t08_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 8.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd5_t10_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 10.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd5_t10_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_5.csv, target.speed_mps: 2.7, target.recorded.time_offset_s: 10.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t00_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 0.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t00_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 0.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t02_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 2.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t02_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 2.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t04_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 4.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t04_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 4.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t06_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 6.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t06_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 6.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t08_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 8.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t08_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 8.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t10_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 10.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t10_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 10.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t12_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 12.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t12_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 12.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t14_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 14.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t14_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 14.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t16_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 16.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t16_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 16.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t18_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 18.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t18_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 18.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t20_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 20.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t20_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 20.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
  - {name: fwd6_t22_h6, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 22.0, target.distance_min_m: 6.0, target.distance_max_m: 6.0}}
  - {name: fwd6_t22_h10, set: {target.recorded.file: data/trajectories/uzh_fpv_indoor_forward_6.csv, target.speed_mps: 6.9, target.recorded.time_offset_s: 22.0, target.distance_min_m: 10.0, target.distance_max_m: 10.0}}
plots:
  # 1248 cells are too many for one chart (summary.md lists them all): the
  # success chart shows the starts at 0 s and 10 s without yaw, the time series
  # the first start of each recording at 6 m without yaw.
  successes: ["*_t00_*_yaw0_*", "*_t10_*_yaw0_*"]
  pixel_error: ["*_t00_h6_yaw0_*"]
  horizontal_error: ["*_t00_h6_yaw0_*"]
  distance: ["*_t00_h6_yaw0_*"]
  image_heatmap: all
