# Ours vs the thesis: the thesis_catch protocol unchanged (same cells, seeds,
# detector) with one planner change of ours, the braking look-ahead of prevent
# ground crash (planner.switches.ground_braking_decel_mps2 = 3 m/s²), which
# keeps recover mode's fast descents off the ground.
#   build/rmpcatch campaign config/campaigns/ours_catch.yaml --jobs 2
name: ours_catch
description: >-
  Ours (braking look-ahead, b = 3 m/s²) on the thesis catch protocol. Catch mode (thesis §4.1.3, Fig. 4.9): stationary, 2 m/s linear, 2 m/s random,
  4 m/s linear, 4 m/s random, 15 seeds, 40 s, full pipeline, 200 px initial
  pixel error, analytic detector unless --set detector.kind=rendered.
scenario: ../scenarios/catch_stationary.yaml
seed: 2020
seeds_per_cell: 15
success: caught
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  # Ours: the braking look-ahead of prevent ground crash (docs/SAFETY.md).
  planner.switches.ground_braking_decel_mps2: 3.0
# Thesis: "The success rate for a stationary or a linearly moving target was
# 80% or higher" (>= 12/15); random 2 m/s 10/15; random 4 m/s 2/15.
cells:
  - name: stationary
    set: {target.path: stationary, target.speed_mps: 0.0}
    thesis: "≥12/15"
  - name: linear_2ms
    set: {target.path: linear, target.speed_mps: 2.0}
    thesis: "≥12/15"
  - name: random_2ms
    set: {target.path: random, target.speed_mps: 2.0}
    thesis: "10/15"
  - name: linear_4ms
    set: {target.path: linear, target.speed_mps: 4.0}
    thesis: "≥12/15"
  - name: random_4ms
    set: {target.path: random, target.speed_mps: 4.0}
    thesis: "2/15"
