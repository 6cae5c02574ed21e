# Thesis §4.1.4 / §4.2.3: recover mode (Fig. 4.11: a 4 m/s target along +x
# with a large initial pixel error; u over time coloured by mode, and the
# horizontal distance) and recover distance mode (Fig. 4.12: a 4 m/s target
# climbing steeply; distance over time coloured by mode). Plots, 5 seeds each
# (the noise differs per seed). The recover_distance_off cell is the same
# flight with the mode disabled (the distance just grows). Success = followed
# (20 s without losing the target).
#   build/rmpcatch campaign config/campaigns/thesis_recover.yaml --jobs 2
name: thesis_recover
description: >-
  Recover (thesis Fig. 4.11) and recover distance (Fig. 4.12), 4 m/s, 5 seeds,
  analytic detector; recover_distance_off = the same climb with the mode off.
seed: 2020
seeds_per_cell: 5
common_seeds: true
success: followed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  detector.kind: analytic
cells:
  - name: recover
    scenario: ../scenarios/recover.yaml
    thesis: {note: "outer fifth -> recover -> inner three fifths -> follow; u peaks after the switch back"}
  - name: recover_distance
    scenario: ../scenarios/recover_distance.yaml
    thesis: {note: "distance 5 m shorter within 3 s of the switch; back to follow below 12 m"}
  - name: recover_distance_off
    scenario: ../scenarios/recover_distance.yaml
    set: {planner.switches.recover_distance_enabled: false}
plots:
  recover_u: [recover]
  recover_distance: ["recover_distance*"]
  pixel_error: []
  horizontal_error: []
  image_heatmap: []
