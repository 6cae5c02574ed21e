# Tuning grid of the interceptor profile (tuning seeds only: campaign seed
# 1000-1999; docs/PLANNER.md "Tuning"). Never used for a headline number.
# rmpcatch campaign config/campaigns/interceptor_tune.yaml --jobs 2
name: interceptor_tune
description: >-
  Tuning seeds (campaign seed 1001): thesis, interceptor, pn and pursuit pilots on the catch
  protocol, stationary, linear 1-5 m/s, random 2-4 m/s, 20 seeds a cell,
  analytic detector, 40 s.
scenario: ../scenarios/catch_stationary.yaml
seed: 1001
seeds_per_cell: 20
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
