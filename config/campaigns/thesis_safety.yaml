# Thesis §4.1.4 / §4.2.3 (Fig. 4.10): the prevent-ground-crash mode, in its two
# experiments: a target flying level over a mountain at small clearance and a
# target diving towards flat ground (floor 3 m). Success = the carrier never
# touches the terrain (outcome neither crashed nor diverged; a "lost" target
# still counts, as in the thesis, which judged only the crash). 10 seeds per
# experiment: the geometry is fixed, the sensing noise differs per seed.
#   build/rmpcatch campaign config/campaigns/thesis_safety.yaml --jobs 2
# docs/SAFETY.md has the numbers; mountain_compare.yaml flies the same flights
# with the mode disabled.
name: thesis_safety
description: >-
  Prevent ground crash (thesis §4.1.4, Fig. 4.10): mountain crossing and
  ground dive, 10 seeds each, analytic detector; success = no ground contact.
seed: 2020
seeds_per_cell: 10
success: not_crashed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  detector.kind: analytic
cells:
  - name: mountain
    scenario: ../scenarios/mountain.yaml
    thesis: {success: "1/1", note: "min altitude > 1 m over the top, back to follow"}
  - name: ground_dive
    scenario: ../scenarios/ground_dive.yaml
    thesis: {success: "1/1", note: "two recoveries from the ground, then a coincidental catch"}
plots:
  altitude_modes: [mountain, ground_dive]
