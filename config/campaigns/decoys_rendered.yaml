# Decoys with the rendered detector (issue 10; docs/DYNAMICS.md "Decoys and data
# association"): the interceptor among 3 decoys, every blob of target colour in
# the rendered camera a candidate, without and with a designation (2 m, 2 Hz).
# Net catch rule, drag; success = caught. Campaign seed 9212: fresh, chosen and
# written down before any of these flights (nothing was tuned on the rendered
# detector with decoys; 9201 flew the interceptor before its final-climb view
# guard, 9203 the detector before it dropped border-cut blobs, 9204 the
# interceptor before its fast-then-braking final climb, 9206 before its stage
# and commit, 9208 before it forbade the allocator's collective raise, 9210
# before its disturbance estimate).
# rmpcatch campaign config/campaigns/decoys_rendered.yaml --jobs 2
name: decoys_rendered
description: >-
  The interceptor on a linear 2 m/s target among 3 decoys (a bird, a second
  drone, a balloon) seen by the rendered detector (every blob a candidate):
  no designation, and a designation with 2 m error at 2 Hz. 50 seeds a cell,
  40 s, net catch rule, drag.
scenario: ../scenarios/catch_linear_2ms.yaml
seed: 9212
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: rendered
  pilot.kind: interceptor
  planner.switches.catching_enabled: true
  outcome.catch_rule: net
  vehicle.aerodynamics: "on"
  decoys.count: 3
  target.path: linear
  target.speed_mps: 2.0
cells:
  - {name: lin2_decoys3_rendered, set: {decoys.designation_std_m: 0.0}}
  - {name: lin2_decoys3_designation2m_rendered, set: {decoys.designation_std_m: 2.0}}
plots:
  pixel_error: []
  horizontal_error: []
  distance: []
  successes: all
  image_heatmap: []
  success_by_group: all
