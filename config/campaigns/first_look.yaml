# A first campaign, for the report's walk (README "From a campaign to a failed
# flight's replay"): the thesis's RMP planner and the interceptor pilot on
# three catch cells, 5 common seeds a cell, analytic detector, 40 s: 30 flights,
# well under a minute on two cores. The thesis planner loses the ±3 m zigzag
# (0/50 in docs/results/interceptor), so the report has a failing worst cell,
# and the report written at the campaign's end flies the first failed flight
# of each failing cell again for its 3D replay (the default, at most 5).
# rmpcatch campaign config/campaigns/first_look.yaml --jobs 2    # then open renders/campaign-first_look/report/index.html
name: first_look
description: >-
  The thesis planner and the interceptor on linear 2 m/s, linear 5 m/s and a
  ±3 m zigzag at 3 m/s (the catch protocol of config/campaigns/interceptor.yaml,
  5 seeds a cell): a small campaign with failing cells, to walk the HTML
  report from its worst cell to a failed flight's replay.
scenario: ../scenarios/catch_stationary.yaml
seed: 4242
seeds_per_cell: 5
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  planner.profile: thesis
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
axes:
  pilot.kind: {values: [rmp, interceptor], labels: [thesis, interceptor]}
cells:
  - {name: linear_2ms, set: {target.path: linear, target.speed_mps: 2.0}}
  - {name: linear_5ms, set: {target.path: linear, target.speed_mps: 5.0}}
  - {name: zigzag_3ms, set: {target.path: zigzag, target.speed_mps: 3.0}}
