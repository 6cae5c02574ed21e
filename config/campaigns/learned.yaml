# The learned pilot's evaluation (issue 26 item 6; docs/PILOTS.md "learned"):
# the policy trained on rmpcatch.env by examples/python/train_ppo.py on
# catch_linear_2ms (tuning seeds 1000-1999 only), committed as
# data/policies/catch_linear_2ms.json, flown by the C++ pilot (pilot.kind:
# learned) beside the interceptor on the protocol cells, 50 common seeds a
# cell: the same target starts and paths for both pilots (paired). Campaign
# seed 9701: fresh, chosen before the evaluation and never flown before it.
# The field world (the default: net catch, drag), the analytic detector, 40 s,
# as the policy was trained. The weights key is read only by the learned pilot.
# rmpcatch campaign config/campaigns/learned.yaml --jobs 2
name: learned
description: >-
  The learned pilot (a PPO policy trained on catch_linear_2ms, pilot.kind
  learned) beside the interceptor on the catch protocol: stationary, linear
  1-5 m/s, random 2-4 m/s. 50 common seeds a cell, 40 s, analytic detector,
  field world.
scenario: ../scenarios/catch_linear_2ms.yaml
seed: 9701
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  pilot.learned.weights: data/policies/catch_linear_2ms.json
axes:
  pilot.kind: {values: [interceptor, learned], labels: [interceptor, learned]}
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
