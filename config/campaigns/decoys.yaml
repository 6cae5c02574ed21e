# Decoys and designation (issue 10; docs/DYNAMICS.md "Decoys and data
# association", docs/RESULTS.md): the interceptor, the thesis planner and
# proportional navigation among 3 (and 6) decoys, without and with a
# designation of the target by an external sensor (a ground radar reporting
# its position with 2 or 4 m per-axis error at 2 Hz, or once at the start).
# Every cell flies the net catch rule with drag on; success = caught.
# Campaign seed 9211: fresh, outside the tuning seeds 1000-1999 (the
# designation's association was designed on campaign seed 1500), chosen and
# written down before any of these flights (9200 flew the interceptor before
# its final-climb view guard, 9202 before its fast-then-braking final climb,
# 9205 before its stage and commit, 9207 before it forbade the allocator's
# collective raise, 9209 before its disturbance estimate).
# rmpcatch campaign config/campaigns/decoys.yaml --jobs 2
name: decoys
description: >-
  Pilots thesis, interceptor and pn on a linear 2 m/s and a random 3 m/s
  target with 3 decoys (a bird, a second drone, a balloon; and 6 decoys in
  one cell): no designation (the first lock takes the candidate that looks
  closest); a designation with 2 or 4 m error at 2 Hz (candidates matched to
  the designation track before a camera track exists, a camera track that
  leaves it dropped, the carrier flying on it while the camera has none); a
  single designation at t = 0 with 2 m error. 50 seeds a cell, 40 s,
  analytic detector, net catch rule, drag.
scenario: ../scenarios/catch_linear_2ms.yaml
seed: 9211
seeds_per_cell: 50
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
  decoys.count: 3
axes:
  pilot.kind: {values: [rmp, interceptor, pn], labels: [thesis, interceptor, pn]}
cells:
  - {name: lin2_decoys3, set: {target.path: linear, target.speed_mps: 2.0}}
  - {name: lin2_decoys3_designation2m_once, set: {target.path: linear, target.speed_mps: 2.0, decoys.designation_std_m: 2.0, decoys.designation_period_s: 0.0}}
  - {name: lin2_decoys3_designation2m, set: {target.path: linear, target.speed_mps: 2.0, decoys.designation_std_m: 2.0}}
  - {name: lin2_decoys3_designation4m, set: {target.path: linear, target.speed_mps: 2.0, decoys.designation_std_m: 4.0}}
  - {name: lin2_decoys6_designation2m, set: {target.path: linear, target.speed_mps: 2.0, decoys.count: 6, decoys.designation_std_m: 2.0}}
  - {name: rand3_decoys3, set: {target.path: random, target.speed_mps: 3.0}}
  - {name: rand3_decoys3_designation2m_once, set: {target.path: random, target.speed_mps: 3.0, decoys.designation_std_m: 2.0, decoys.designation_period_s: 0.0}}
  - {name: rand3_decoys3_designation2m, set: {target.path: random, target.speed_mps: 3.0, decoys.designation_std_m: 2.0}}
  - {name: rand3_decoys3_designation4m, set: {target.path: random, target.speed_mps: 3.0, decoys.designation_std_m: 4.0}}
  - {name: rand3_decoys6_designation2m, set: {target.path: random, target.speed_mps: 3.0, decoys.count: 6, decoys.designation_std_m: 2.0}}
plots:
  pixel_error: []
  horizontal_error: []
  distance: []
  successes: all
  image_heatmap: []
  success_by_group: all
