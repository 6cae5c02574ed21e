# Exposure blur (issue 10; docs/PERCEPTION.md "Exposure blur"): the interceptor
# on the default linear 2 m/s target with frames exposed 0 to 5 ms, seen by the
# rendered detector (the average of 5 sub-frames, thresholded) and by the
# analytic one (the swept-disc model). Net catch rule, drag; success = caught.
# Campaign seed 9306: fresh, chosen before any of these flights (nothing was
# tuned for blur; 9300 flew the interceptor before its final-climb view guard,
# 9301 the rendered detector before it dropped border-cut blobs, 9302 the
# interceptor before its fast-then-braking final climb, 9303 before its stage
# and commit, 9304 before it forbade the allocator's collective raise, 9305
# before its disturbance estimate).
# rmpcatch campaign config/campaigns/exposure.yaml --jobs 2
name: exposure
description: >-
  The interceptor on a linear 2 m/s target, exposure 0, 0.5, 1, 2 and 5 ms,
  rendered and analytic detectors, 30 seeds a cell, 20 s, net catch rule, drag.
scenario: ../scenarios/catch_linear_2ms.yaml
seed: 9306
seeds_per_cell: 30
common_seeds: true
success: caught
set:
  scenario.duration_s: 20.0
  pilot.kind: interceptor
  planner.switches.catching_enabled: true
  outcome.catch_rule: net
  vehicle.aerodynamics: "on"
  target.path: linear
  target.speed_mps: 2.0
axes:
  detector.kind: {values: [rendered, analytic], labels: [rendered, analytic]}
cells:
  - {name: exposure_0ms, set: {camera.exposure_s: 0.0}}
  - {name: exposure_0.5ms, set: {camera.exposure_s: 0.0005}}
  - {name: exposure_1ms, set: {camera.exposure_s: 0.001}}
  - {name: exposure_2ms, set: {camera.exposure_s: 0.002}}
  - {name: exposure_5ms, set: {camera.exposure_s: 0.005}}
plots:
  pixel_error: []
  horizontal_error: []
  distance: []
  successes: all
  image_heatmap: []
  success_by_group: all
