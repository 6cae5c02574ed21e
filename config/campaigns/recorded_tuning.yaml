# The development set for tuning the interceptor against recorded real flights
# (issue 23 item 5): the cells of recorded.yaml (the three UZH-FPV flights of
# data/trajectories/, a start every 2 s, 4 yaws, 6 m and 10 m below), the
# interceptor only, one flight a cell on the tuning seed 1000 (tuning seeds are
# 1000-1999; the published recorded campaign flies seed 9501). 312 flights,
# ~10-20 s on 2 cores. Try a design with --set, e.g.
#   rmpcatch campaign config/campaigns/recorded_tuning.yaml --jobs 2 --no-plots \
#     --set planner.interceptor.strike_horizon_s=2.0
name: recorded_tuning
description: >-
  Tuning set: the interceptor catching three recorded racing
  quadrotor flights (UZH-FPV indoor_forward 3, 5 and 6, 10 Hz, up to 11.7 m/s),
  started every 2 s along each recording (while 8 s remain), at 4 yaws and 6 m
  or 10 m above the carrier; success = caught before the recording ends. 1
  seed a cell (tuning seed 1000), analytic detector, the field world (net rule, drag).
scenario: ../scenarios/catch_stationary.yaml
seed: 1000
seeds_per_cell: 1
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
axes:
  target.recorded.yaw_deg: {values: [0.0, 90.0, 180.0, 270.0], labels: [yaw0, yaw90, yaw180, yaw270]}
  pilot.kind: {values: [interceptor], labels: [interceptor]}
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
  successes: ["*_t00_*_yaw0_*", "*_t10_*_yaw0_*"]
  distance: ["*_t00_h6_yaw0_*"]
