# Does the carrier need the prevent-ground-crash mode, and can we do better?
# The flights of thesis_safety.yaml (mountain crossing, ground dive), paired by
# seed (common_seeds), with four planners:
#   full       - the thesis's planner (Table 3.2)
#   no_pgc     - prevent ground crash disabled (planner.switches.
#                prevent_ground_crash_enabled: false): the thesis says the
#                carrier "would have crashed"
#   enter_3m   - ours: enter the ground mode below 3 m (leave above 3.3 m)
#                instead of 2 / 2.2 m: more clearance, but the ground mode only
#                climbs, so the target runs away horizontally for longer
#   pgc_image  - ours: the ground mode keeps the image leaf (a_u = a_v = 1)
#                with its z column zeroed, so it keeps tracking the target
#                horizontally while only the ground leaf acts on the height
# Success = no ground contact. Compare crashes, min clearance (results.csv
# min_clearance_m), outcomes (lost = target no longer followed) and time lost
# following (sim_time_s - time_follow_s); docs/SAFETY.md has the table.
#   build/rmpcatch campaign config/campaigns/mountain_compare.yaml --jobs 2
name: mountain_compare
description: >-
  Mountain crossing and ground dive with the full planner, with prevent ground
  crash disabled, with a 3 m ground-mode threshold, with a ground mode that
  keeps the image leaf, and (ours) with the braking look-ahead (b = 3 m/s²),
  alone and with the image leaf; 10 paired seeds, analytic detector; success = no crash.
seed: 2020
seeds_per_cell: 10
common_seeds: true
success: not_crashed
set:
  planner.profile: thesis          # the thesis planner (the default profile is the interceptor)
  world.profile: thesis            # the SPEC's airless world and catch box (docs/CONFIG.md "world")
  detector.kind: analytic
cells:
  - {name: full_mountain, scenario: ../scenarios/mountain.yaml, group: mountain, label: full}
  - name: no_pgc_mountain
    scenario: ../scenarios/mountain.yaml
    group: mountain
    label: no_pgc
    set: {planner.switches.prevent_ground_crash_enabled: false}
    thesis: {note: "would have crashed"}
  - name: enter_3m_mountain
    scenario: ../scenarios/mountain.yaml
    group: mountain
    label: enter_3m
    set: {planner.switches.ground_enter_altitude_m: 3.0, planner.switches.ground_exit_altitude_m: 3.3}
  - name: pgc_image_mountain
    scenario: ../scenarios/mountain.yaml
    group: mountain
    label: pgc_image
    set: {planner.modes.prevent_ground_crash.a_u: 1.0, planner.modes.prevent_ground_crash.a_v: 1.0,
          planner.modes.prevent_ground_crash.image_z_column_scale: 0.0}
  - name: braking_mountain
    scenario: ../scenarios/mountain.yaml
    group: mountain
    label: braking
    set: {planner.switches.ground_braking_decel_mps2: 3.0}
  - name: braking_pgc_image_mountain
    scenario: ../scenarios/mountain.yaml
    group: mountain
    label: braking_pgc_image
    set: {planner.switches.ground_braking_decel_mps2: 3.0, planner.modes.prevent_ground_crash.a_u: 1.0,
          planner.modes.prevent_ground_crash.a_v: 1.0, planner.modes.prevent_ground_crash.image_z_column_scale: 0.0}
  - {name: full_ground_dive, scenario: ../scenarios/ground_dive.yaml, group: ground_dive, label: full}
  - name: no_pgc_ground_dive
    scenario: ../scenarios/ground_dive.yaml
    group: ground_dive
    label: no_pgc
    set: {planner.switches.prevent_ground_crash_enabled: false}
    thesis: {note: "would have flown into the ground"}
  - name: enter_3m_ground_dive
    scenario: ../scenarios/ground_dive.yaml
    group: ground_dive
    label: enter_3m
    set: {planner.switches.ground_enter_altitude_m: 3.0, planner.switches.ground_exit_altitude_m: 3.3}
  - name: pgc_image_ground_dive
    scenario: ../scenarios/ground_dive.yaml
    group: ground_dive
    label: pgc_image
    set: {planner.modes.prevent_ground_crash.a_u: 1.0, planner.modes.prevent_ground_crash.a_v: 1.0,
          planner.modes.prevent_ground_crash.image_z_column_scale: 0.0}
  - name: braking_ground_dive
    scenario: ../scenarios/ground_dive.yaml
    group: ground_dive
    label: braking
    set: {planner.switches.ground_braking_decel_mps2: 3.0}
  - name: braking_pgc_image_ground_dive
    scenario: ../scenarios/ground_dive.yaml
    group: ground_dive
    label: braking_pgc_image
    set: {planner.switches.ground_braking_decel_mps2: 3.0, planner.modes.prevent_ground_crash.a_u: 1.0,
          planner.modes.prevent_ground_crash.a_v: 1.0, planner.modes.prevent_ground_crash.image_z_column_scale: 0.0}
plots:
  altitude_modes: ["*mountain", "*ground_dive"]
  pixel_error: []
  horizontal_error: []
  image_heatmap: []
