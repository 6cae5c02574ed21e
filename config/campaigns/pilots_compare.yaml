# The worked-example pursuit pilot (docs/PILOTS.md) beside the thesis's RMP
# pilot on the thesis catch protocol, 50 fresh seeds a cell (seed 4242: never
# looked at while writing either pilot). Analytic detector.
# rmpcatch campaign config/campaigns/pilots_compare.yaml --jobs 2
name: pilots_compare
description: >-
  rmp (the thesis's planner) vs pursuit (docs/PILOTS.md's example) on the thesis
  catch protocol: stationary, 2 m/s linear, 2 m/s random, 4 m/s linear targets,
  40 s, 200 px initial pixel error, 50 seeds per cell, common seeds across cells.
scenario: ../scenarios/catch_stationary.yaml
seed: 4242
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
axes:
  pilot.kind: [rmp, pursuit]
cells:
  - {name: stationary, set: {target.path: stationary, target.speed_mps: 0.0}}
  - {name: linear_2ms, set: {target.path: linear, target.speed_mps: 2.0}}
  - {name: random_2ms, set: {target.path: random, target.speed_mps: 2.0}}
  - {name: linear_4ms, set: {target.path: linear, target.speed_mps: 4.0}}
