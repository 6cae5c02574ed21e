# Evasive targets whose acceleration is bounded (issue 9: do the net-ring
# captures hold when the target turns as a real multicopter can?). The
# interceptor campaign's scripted zigzag (±3 m at 3 m/s) and sudden 90° turn
# (4 m/s, at 4.0 s) jump the target's velocity by 4.2 and 5.7 m/s in one
# physics step; here the same paths are flown unbounded and with the target's
# velocity following its path at most 10 m/s² (about 1 g, an agile
# multicopter) and 5 m/s² (a camera drone's ~27° tilt). docs/CONFIG.md
# target.max_accel_mps2. Nothing was tuned on this campaign: the pilots are
# issue 9's as evaluated by the interceptor campaign (seed 9016; the final
# climb's stage and commit was chosen on tuning seeds 1712 and 1713 of this
# campaign's cells, the forbidden collective raise checked on 1712-1716).
# Campaign seed 9404: a fresh seed, outside the tuning seeds
# 1000-1999 (9401 flew the interceptor before its stage and commit, 9402
# before it forbade the allocator's collective raise, 9403 before its
# disturbance estimate).
# rmpcatch campaign config/campaigns/evasive_bounded.yaml --jobs 2
name: evasive_bounded
description: >-
  Pilots thesis, interceptor, pn and pursuit on the interceptor campaign's two
  scripted evasive paths (a ±3 m zigzag at 3 m/s; a 90° turn at 4 m/s after
  4 s), with the target's acceleration unbounded (the velocity jumps), at most
  10 m/s² and at most 5 m/s². 50 seeds a cell, 40 s, analytic detector, the
  thesis's world (world.profile thesis: box rule, no drag).
scenario: ../scenarios/catch_stationary.yaml
seed: 9404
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
  - {name: zigzag_3ms, set: {target.path: zigzag, target.speed_mps: 3.0, target.max_accel_mps2: 0.0}}
  - {name: zigzag_3ms_a10, set: {target.path: zigzag, target.speed_mps: 3.0, target.max_accel_mps2: 10.0}}
  - {name: zigzag_3ms_a5, set: {target.path: zigzag, target.speed_mps: 3.0, target.max_accel_mps2: 5.0}}
  - {name: turn_4ms, set: {target.path: turn, target.speed_mps: 4.0, target.max_accel_mps2: 0.0}}
  - {name: turn_4ms_a10, set: {target.path: turn, target.speed_mps: 4.0, target.max_accel_mps2: 10.0}}
  - {name: turn_4ms_a5, set: {target.path: turn, target.speed_mps: 4.0, target.max_accel_mps2: 5.0}}
