# Smoke campaign for CI and the campaign tests: 2 cells x 2 seeds of short
# follow flights with the analytic detector (each flight well under a second).
# rmpcatch campaign config/campaigns/smoke.yaml --out /tmp/smoke --jobs 2
name: smoke
description: "Two short follow cells (linear, random at 2 m/s) x 2 seeds, analytic detector."
scenario: ../scenarios/follow_linear_2ms.yaml
seed: 7
seeds_per_cell: 2
success: followed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  scenario.duration_s: 4.0
  detector.kind: analytic
axes:
  target.path: [linear, random]
thesis:
  linear: "15/15"
  random: "15/15"
