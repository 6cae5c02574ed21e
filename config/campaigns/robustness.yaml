# Robustness (issue 10; docs/DYNAMICS.md, docs/RESULTS.md): the interceptor,
# the thesis planner and proportional navigation in a world that pushes back.
# Every cell flies the net catch rule (the target must come down through the
# net ring at <= 3 m/s) with drag on; success = caught. Campaign seed 9105:
# fresh, outside the tuning seeds 1000-1999, chosen before any of these
# flights (9100 flew the interceptor before its final-climb view guard, 9101
# before its fast-then-braking final climb, 9102 before its stage and commit, 9103 before it forbade the allocator's
# collective raise, 9104 before its disturbance estimate);
# the interceptor is issue 9's (its stage and commit was checked on tuning
# seed 1720 of these cells, which is how its stage height came to be measured
# above the net's plane).
# Decoys are detected by the analytic detector here (the rendered detector
# among decoys is campaign decoys_rendered; docs/DYNAMICS.md).
# rmpcatch campaign config/campaigns/robustness.yaml --jobs 2
name: robustness
description: >-
  Pilots thesis (the thesis's RMP planner), interceptor and pn (proportional
  navigation on the same track), net catch rule and drag in every cell, on a
  linear 2 m/s and a random 3 m/s target, under: still air; 3 and 6 m/s mean
  wind with two 1 - cos gusts and light Dryden turbulence; odometry noise;
  camera latency 50 and 100 ms; domain randomisation; randomisation with
  odometry noise; rotor 0 lost at 5 s, catching and (success = followed)
  following only; 3 decoys (a bird, a second drone, a balloon). 30 seeds a cell, 40 s, analytic detector.
scenario: ../scenarios/catch_linear_2ms.yaml
seed: 9105
seeds_per_cell: 30
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  planner.profile: thesis
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  outcome.catch_rule: net
  vehicle.aerodynamics: "on"
axes:
  pilot.kind: {values: [rmp, interceptor, pn], labels: [thesis, interceptor, pn]}
cells:
  - {name: lin2_still, set: {target.path: linear, target.speed_mps: 2.0}}
  - name: lin2_wind3
    set: {target.path: linear, target.speed_mps: 2.0, wind.mean_mps: [3.0, 0.0, 0.0], wind.turbulence.enabled: true,
          wind.gusts: [{start_s: 3.0, duration_s: 2.0, peak_mps: [0.0, 3.0, 0.0]},
                       {start_s: 8.0, duration_s: 1.5, peak_mps: [2.0, 0.0, 1.0]}]}
  - name: lin2_wind6
    set: {target.path: linear, target.speed_mps: 2.0, wind.mean_mps: [6.0, 0.0, 0.0], wind.turbulence.enabled: true,
          wind.gusts: [{start_s: 3.0, duration_s: 2.0, peak_mps: [0.0, 3.0, 0.0]},
                       {start_s: 8.0, duration_s: 1.5, peak_mps: [2.0, 0.0, 1.0]}]}
  - {name: lin2_odometry, set: {target.path: linear, target.speed_mps: 2.0, odometry.noise: true}}
  - {name: lin2_latency50, set: {target.path: linear, target.speed_mps: 2.0, camera.latency_s: 0.05}}
  - {name: lin2_latency100, set: {target.path: linear, target.speed_mps: 2.0, camera.latency_s: 0.1}}
  - {name: lin2_randomized, set: {target.path: linear, target.speed_mps: 2.0, randomize.enabled: true}}
  - name: lin2_randomized_odometry
    set: {target.path: linear, target.speed_mps: 2.0, randomize.enabled: true, odometry.noise: true}
  - {name: lin2_decoys3, set: {target.path: linear, target.speed_mps: 2.0, decoys.count: 3}}
  - name: lin2_rotor_out_5s
    set: {target.path: linear, target.speed_mps: 2.0, vehicle.rotor_failures: [{rotor: 0, at_s: 5.0, efficiency: 0.0}]}
  - name: lin2_follow_rotor_out_5s
    success: followed
    set: {target.path: linear, target.speed_mps: 2.0, planner.switches.catching_enabled: false,
          vehicle.rotor_failures: [{rotor: 0, at_s: 5.0, efficiency: 0.0}]}
  - {name: rand3_still, set: {target.path: random, target.speed_mps: 3.0}}
  - name: rand3_wind3
    set: {target.path: random, target.speed_mps: 3.0, wind.mean_mps: [3.0, 0.0, 0.0], wind.turbulence.enabled: true,
          wind.gusts: [{start_s: 3.0, duration_s: 2.0, peak_mps: [0.0, 3.0, 0.0]},
                       {start_s: 8.0, duration_s: 1.5, peak_mps: [2.0, 0.0, 1.0]}]}
  - name: rand3_wind6
    set: {target.path: random, target.speed_mps: 3.0, wind.mean_mps: [6.0, 0.0, 0.0], wind.turbulence.enabled: true,
          wind.gusts: [{start_s: 3.0, duration_s: 2.0, peak_mps: [0.0, 3.0, 0.0]},
                       {start_s: 8.0, duration_s: 1.5, peak_mps: [2.0, 0.0, 1.0]}]}
  - {name: rand3_odometry, set: {target.path: random, target.speed_mps: 3.0, odometry.noise: true}}
  - {name: rand3_latency50, set: {target.path: random, target.speed_mps: 3.0, camera.latency_s: 0.05}}
  - {name: rand3_latency100, set: {target.path: random, target.speed_mps: 3.0, camera.latency_s: 0.1}}
  - {name: rand3_randomized, set: {target.path: random, target.speed_mps: 3.0, randomize.enabled: true}}
  - name: rand3_randomized_odometry
    set: {target.path: random, target.speed_mps: 3.0, randomize.enabled: true, odometry.noise: true}
  - {name: rand3_decoys3, set: {target.path: random, target.speed_mps: 3.0, decoys.count: 3}}
  - name: rand3_rotor_out_5s
    set: {target.path: random, target.speed_mps: 3.0, vehicle.rotor_failures: [{rotor: 0, at_s: 5.0, efficiency: 0.0}]}
  - name: rand3_follow_rotor_out_5s
    success: followed
    set: {target.path: random, target.speed_mps: 3.0, planner.switches.catching_enabled: false,
          vehicle.rotor_failures: [{rotor: 0, at_s: 5.0, efficiency: 0.0}]}
plots:
  pixel_error: []
  horizontal_error: []
  distance: []
  successes: all
  image_heatmap: []
  success_by_group: all
