# Ours vs the thesis: the thesis_follow protocol unchanged (same grid, seeds,
# detector, catching and recover distance off) with one planner change of ours,
# the braking look-ahead of prevent ground crash (b = 3 m/s²).
#   build/rmpcatch campaign config/campaigns/ours_follow.yaml --jobs 2
name: ours_follow
description: >-
  Ours (braking look-ahead, b = 3 m/s²) on the thesis follow protocol. Follow mode (thesis §4.1.2, Figs. 4.4-4.8, 5.1): linear/random x 2/4 m/s x
  200/400/600 px initial pixel error, 15 seeds, 20 s, catching and recover
  distance disabled, analytic detector.
scenario: ../scenarios/follow_linear_2ms.yaml
seed: 2020
seeds_per_cell: 15
success: followed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  # Ours: the braking look-ahead of prevent ground crash (docs/SAFETY.md).
  planner.switches.ground_braking_decel_mps2: 3.0
  scenario.duration_s: 20.0
  detector.kind: analytic
  planner.switches.catching_enabled: false
  planner.switches.recover_distance_enabled: false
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
