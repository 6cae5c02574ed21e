# Variant of thesis_follow.yaml with the recover distance mode ENABLED. The
# thesis ran its follow tests without it (§4.1.2) and evaluated it separately
# (§4.1.4); this asks what it changes over the whole follow grid. Same campaign
# seed and cells as thesis_follow, so flight i of each cell has the same seed
# (the same target start and path) in both campaigns: the results pair up.
#   build/rmpcatch campaign config/campaigns/thesis_follow_rd.yaml --jobs 2
# The thesis column below is the thesis's follow result WITHOUT recover distance.
name: thesis_follow_rd
description: >-
  Follow mode with recover distance enabled: linear/random x 2/4 m/s x
  200/400/600 px, 15 seeds, 20 s, catching disabled, analytic detector. Thesis
  figures are its follow runs without recover distance (compare thesis_follow).
scenario: ../scenarios/follow_linear_2ms.yaml
seed: 2020
seeds_per_cell: 15
success: followed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  scenario.duration_s: 20.0
  detector.kind: analytic
  planner.switches.catching_enabled: false
  planner.switches.recover_distance_enabled: true
axes:
  target.path: [linear, random]
  target.speed_mps: {values: [2.0, 4.0], labels: [2ms, 4ms]}
  target.pixel_error_px: {values: [200.0, 400.0, 600.0], labels: [200px, 400px, 600px]}
# The thesis's figures (§4.2.1; it gives exact counts only for 2 m/s).
thesis:
  linear_2ms_200px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "≈5"}
  linear_2ms_400px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "≈5"}
  linear_2ms_600px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "≈5"}
  random_2ms_200px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "> 5"}
  random_2ms_400px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "> 5"}
  random_2ms_600px: {success: "15/15", pixel_error_px: "≈300", horizontal_error_m: "≈1", distance_m: "> 5"}
  linear_4ms_200px: {success: "<15/15", pixel_error_px: "≈400", horizontal_error_m: "≈2", distance_m: "≈5",
                     note: "not every test succeeded; the rate fell with the initial pixel error"}
  linear_4ms_400px: {success: "<15/15", pixel_error_px: "≈400", horizontal_error_m: "≈2", distance_m: "≈5"}
  linear_4ms_600px: {success: "<15/15", pixel_error_px: "≈400+", horizontal_error_m: "≈2", distance_m: "≈5"}
  random_4ms_200px: {success: "< linear 4 m/s", pixel_error_px: "≈300", horizontal_error_m: "≈2 (large std)",
                     distance_m: "does not decrease"}
  random_4ms_400px: {success: "< linear 4 m/s", pixel_error_px: "≈300", horizontal_error_m: "≈2 (large std)",
                     distance_m: "does not decrease"}
  random_4ms_600px: {success: "very low", note: "so low the thesis did not plot it (Fig. 4.7)"}
