# Sharp-cornered scripted paths (issue 23, goal "sharp-cornered scripted
# paths: no `collision`"): the target flies closed polygons whose corners
# turn its velocity in one physics step (scripted paths are never
# acceleration-bounded, docs/CONFIG.md target.waypoints): a 6 m square at
# 3 m/s (the issue's case: 90 deg corners every 2 s), a 10 m square at 5 m/s
# (every 2 s, 7.1 m/s of velocity change), an 8 m triangle at 4 m/s (120 deg
# corners every 2 s, 6.9 m/s); 5, 5 and 7 laps (40 s), 16 m up, 6 m above the
# carrier's start with 200 px of image error, then holding at the last
# corner (config/scenarios/corners_*.yaml). The field world (drag and the net
# rule) for every pilot. The interceptor, pn and pursuit with their defaults
# (the interceptor and evasive campaigns' settings); the ambush pilot with
# recorded_ambush.yaml's settings (the camera on its gimbal, 50 Hz, the
# constant-acceleration model, short_s 3 and short_skilled_s 1: the replay's
# skill, docs/PLANNER.md), without the skill (short3: short_s 3 alone), and
# with short_s 1 alone (short1: the memory's replay of the lap takes over
# from 1 s ahead instead of 3 s). Chosen on tuning seeds 1000-1001 of these
# cells, 100 flights a cell: short1 91, 96 and 99 of 100 caught, short3 84, 0
# and 8, the skill 84, 100 and 97. Evaluated first on seed 9901 (before the
# short1 cells), then on 9902 (before the skill); evaluation seed 9903, chosen
# before any of its flights was flown; 50 seeds a cell.
# rmpcatch campaign config/campaigns/sharp_corners.yaml --jobs 2
name: sharp_corners
description: >-
  Sharp-cornered scripted paths (issue 23): a 6 m square at 3 m/s, a 10 m
  square at 5 m/s and an 8 m triangle at 4 m/s, the velocity turning in one
  step at every corner, 5-7 laps, 6 m above the carrier's start; pilots
  interceptor, pn, pursuit (defaults) and ambush (recorded_ambush.yaml's
  settings). Success = caught; the goal is no `collision`. 50 seeds a cell,
  40 s, analytic detector, the field world (net rule, drag).
seed: 9903
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  world.profile: field             # drag and the net rule, for every pilot (docs/CONFIG.md "world")
cells:
  - {name: square6_3ms_interceptor, scenario: ../scenarios/corners_square6_3ms.yaml, set: {pilot.kind: interceptor}}
  - {name: square6_3ms_pn, scenario: ../scenarios/corners_square6_3ms.yaml, set: {pilot.kind: pn}}
  - {name: square6_3ms_pursuit, scenario: ../scenarios/corners_square6_3ms.yaml, set: {pilot.kind: pursuit}}
  - name: square6_3ms_ambush
    scenario: ../scenarios/corners_square6_3ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0, pilot.ambush.short_skilled_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: square6_3ms_ambush_short3
    scenario: ../scenarios/corners_square6_3ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: square6_3ms_ambush_short1
    scenario: ../scenarios/corners_square6_3ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - {name: square10_5ms_interceptor, scenario: ../scenarios/corners_square10_5ms.yaml, set: {pilot.kind: interceptor}}
  - {name: square10_5ms_pn, scenario: ../scenarios/corners_square10_5ms.yaml, set: {pilot.kind: pn}}
  - {name: square10_5ms_pursuit, scenario: ../scenarios/corners_square10_5ms.yaml, set: {pilot.kind: pursuit}}
  - name: square10_5ms_ambush
    scenario: ../scenarios/corners_square10_5ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0, pilot.ambush.short_skilled_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: square10_5ms_ambush_short3
    scenario: ../scenarios/corners_square10_5ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: square10_5ms_ambush_short1
    scenario: ../scenarios/corners_square10_5ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - {name: triangle8_4ms_interceptor, scenario: ../scenarios/corners_triangle8_4ms.yaml, set: {pilot.kind: interceptor}}
  - {name: triangle8_4ms_pn, scenario: ../scenarios/corners_triangle8_4ms.yaml, set: {pilot.kind: pn}}
  - {name: triangle8_4ms_pursuit, scenario: ../scenarios/corners_triangle8_4ms.yaml, set: {pilot.kind: pursuit}}
  - name: triangle8_4ms_ambush
    scenario: ../scenarios/corners_triangle8_4ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0, pilot.ambush.short_skilled_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: triangle8_4ms_ambush_short3
    scenario: ../scenarios/corners_triangle8_4ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 3.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
  - name: triangle8_4ms_ambush_short1
    scenario: ../scenarios/corners_triangle8_4ms.yaml
    set: {pilot.kind: ambush, sim.planner_rate_hz: 50.0, camera.gimbal.enabled: true, camera.gimbal.max_angle_deg: 90.0,
          pilot.ambush.chase_below_mps: 4.0, pilot.ambush.horizon_s: 4.0, pilot.ambush.horizon_free_s: 2.5,
          pilot.ambush.rise_mps: 1.25, pilot.ambush.end_accel_scale: 0.6, pilot.ambush.terminal_s: 0.4,
          pilot.ambush.terminal_align_m: 0.4, pilot.ambush.terminal_hold_m: 0.3, pilot.ambush.short_s: 1.0,
          planner.interceptor.target_accel_feedforward: 0.0,
          estimator.models: [{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2, initial_probability: 0.8},
                             {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4, initial_probability: 0.1},
                             {kind: constant_acceleration, process_noise_psd: 30, mean_sojourn_s: 2, initial_probability: 0.1}]}
