# An intruder that evades (issue 23 item 3; docs/CONFIG.md "Evaders"): the
# target notices the carrier (within 15 m, all round, on its state 0.3 s old)
# and flees (away, tilted up), jinks (runs away, redrawing its direction ever
# faster as the carrier closes) or breaks (a hard level turn when the time to
# go falls under 1 s), with bounded speed and acceleration, over a grid of
# top speeds 3-8 m/s and accelerations 3-10 m/s², every pilot. The field
# world: drag on the carrier and the net catch rule (the target must come down
# through the net ring at <= 3 m/s). It cruises at 2 m/s along a drawn
# heading until it notices the carrier. No feasibility bound: its future
# depends on the carrier.
# rmpcatch campaign config/campaigns/evasive.yaml --jobs 2
name: evasive
description: >-
  Pilots thesis, interceptor, pn and pursuit against an evader (flee, jink,
  break) with top speed 3-8 m/s and acceleration 3-10 m/s², noticing the
  carrier within 15 m after 0.3 s; field world (drag, net rule), 40 s,
  analytic detector.
scenario: ../scenarios/catch_stationary.yaml
seed: 9601
seeds_per_cell: 50
common_seeds: true
success: caught
set:
  scenario.duration_s: 40.0
  detector.kind: analytic
  planner.switches.catching_enabled: true
  planner.profile: thesis
  world.profile: field
  target.path: evader
  target.speed_mps: 2.0
axes:
  target.evader.strategy: [flee, jink, break]
  target.evader.speed_max_mps: {values: [3.0, 4.0, 5.0, 6.0, 8.0], labels: [v3, v4, v5, v6, v8]}
  target.evader.accel_max_mps2: {values: [3.0, 5.0, 7.0, 10.0], labels: [a3, a5, a7, a10]}
  pilot.kind: {values: [rmp, interceptor, pn, pursuit], labels: [thesis, interceptor, pn, pursuit]}
plots:                             # the success surface (scripts/plots.py): rows pilots, columns strategies, y top speed, x acceleration
  pixel_error: []
  horizontal_error: []
  distance: []
  successes: []
  image_heatmap: []
  success_surface: all
