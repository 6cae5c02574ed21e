# Defaults of the RMP planner (planner/, rmp/; docs/PLANNER.md). Embedded into
# the binary; this file is the schema of the `planner:` keys a scenario file or
# --set may override (unknown keys are rejected). Sources: "thesis" = the thesis
# (table/equation given), "SPEC" = ../shared/SPEC.md, "ours" = not in the thesis.
# The replanning rate is not here: it is the scenario's sim.planner_rate_hz (10 Hz,
# thesis §3.6), so there is one source for it.

planner:
  initial_mode: follow       # mode before the first replanning: follow | catch | recover |
                             #   prevent_ground_crash | recover_distance (ours)

  horizon:                   # Algorithm 1 (thesis §3.6)
    num_points: 200          # trajectory points per replanning, >= 2 (thesis: 200)
    dt_s: 0.01               # spacing of the points, s, > 0 (thesis: 0.01 → 2 s)

  f_max_mps2: 8.0            # maximum acceleration f_max, m/s², > 0 (eq. 3.13, 3.15, 3.18; SPEC)

  # Table 3.1: damping by target speed. The column whose speed is nearest to
  # target_speed_mps is used (a tie picks the faster column).
  target_speed_mps: 0.0      # m/s, >= 0; scenarios set it from the target's speed
  damping:
    column_speeds_mps: [0.0, 2.0, 4.0]  # the table's columns, m/s, increasing (thesis)
    beta_uv: [5.0, 2.9, 1.8]            # image damper β_uv, 1/s, >= 0 (eq. 3.15, Table 3.1)
    beta_d: [5.0, 5.0, 2.7]             # distance damper β_d, 1/s, >= 0 (eq. 3.13, Table 3.1)
    beta_d2g: [0.5, 0.5, 0.5]           # ground damper β_d2g, 1/s, >= 0 (eq. 3.18, Table 3.1)
    alpha_d2g: [3.0, 3.0, 3.0]          # ground repulsion α_d2g, m²/s², >= 0 (eq. 3.18, Table 3.1)

  soft_normalization:        # eq. 3.20: s(x) = x / h(|x|), h(z) = z + σ c log(1 + exp(-2cz/σ))
    distance:                # values of the thesis's code (SPEC)
      sigma_m: 1.0           # σ, m, > 0
      c: 0.5                 # steepness, > 0
    image:
      sigma_px: 640.0        # σ, px, > 0
      c: 0.05                # steepness, > 0

  image_goal_px: [0.0, 0.0]  # (u_goal, v_goal), px from the image centre (thesis §3.5.1: centre)

  # Table 3.2 metrics and the per-mode shaping of §3.5. a_u, a_v are the image
  # metric as set (scaled by ((z - z_tm)/f)² per eq. 3.17); all metrics >= 0.
  # image_z_column_scale multiplies the z column of J_uv in the pullback only.
  # summation: thesis (eq. 3.21-3.24) | metric_weighted (eq. 3.1 + 3.2).
  modes:
    follow:                  # thesis §3.5.1
      a_u: 1.0
      a_v: 1.0
      a_d: 1.0
      a_d2g: 0.0
      image_z_column_scale: 0.5  # "halved" (thesis)
      d_goal_m: 5.0              # m, >= 0 (thesis)
      image_damper: true
      distance_damper: true
      beta_d_scale: 1.0          # multiplies β_d, >= 0
      dampers_off_below_m: 0.0   # both dampers off where d < this, m, >= 0 (0 = never)
      summation: thesis
    catch:                   # thesis §3.5.2
      a_u: 1.0
      a_v: 1.0
      a_d: 4.0
      a_d2g: 0.0
      image_z_column_scale: 0.0  # z column "set to zero" (thesis)
      d_goal_m: 0.0
      image_damper: true
      distance_damper: true
      beta_d_scale: 1.0
      dampers_off_below_m: 1.5   # "once the distance is very small": 1.5 m is ours (SPEC)
      summation: thesis
    recover:                 # thesis §3.5.3
      a_u: 5.0
      a_v: 5.0
      a_d: 1.0
      a_d2g: 0.0
      image_z_column_scale: 2.0  # "doubled" (thesis)
      d_goal_m: 5.0
      image_damper: false        # "deactivated completely" (thesis)
      distance_damper: true
      beta_d_scale: 1.0
      dampers_off_below_m: 0.0
      summation: thesis
    prevent_ground_crash:    # thesis §3.5.3: only the ground policy
      a_u: 0.0
      a_v: 0.0
      a_d: 0.0
      a_d2g: 1.0
      image_z_column_scale: 1.0  # unused while a_u = a_v = 0 (ours)
      d_goal_m: 5.0              # unused while a_d = 0 (ours)
      image_damper: true
      distance_damper: true
      beta_d_scale: 1.0
      dampers_off_below_m: 0.0
      summation: thesis
    recover_distance:        # thesis §3.5.3
      a_u: 1.0
      a_v: 1.0
      a_d: 2.0
      a_d2g: 0.0
      image_z_column_scale: 0.0  # z column "set to zero" (thesis)
      d_goal_m: 5.0
      image_damper: true
      distance_damper: true
      beta_d_scale: 0.5          # "damping reduced": x 0.5 is ours (SPEC)
      dampers_off_below_m: 0.0
      summation: thesis

  switches:                  # thesis §3.5.4, SPEC "Flight modes"
    catching_enabled: true          # follow → catch allowed; scenarios set it (follow-only runs: false)
    recover_distance_enabled: true  # follow → recover distance allowed; off in the thesis's follow runs
    ground_braking_decel_mps2: 0.0  # ours: enter/leave prevent ground crash v_down²/(2b) higher, m/s², [0, 100];
                                    #   0 = off (thesis's rule). See docs/SAFETY.md.
    prevent_ground_crash_enabled: true  # any → prevent ground crash allowed; false only for the
                                        #   with/without comparison (docs/SAFETY.md) (ours)
    # Image regions as centred fractions of the image (5 x 5 grid): inside q when
    # |u| < q W/2 and |v| < q H/2; outside q when |u| > q W/2 or |v| > q H/2.
    catch_region_fraction: 0.2          # inner fifth: follow → catch, (0, 1]
    follow_return_region_fraction: 0.6  # inner three fifths: recover → follow, (0, 1]
    recover_region_fraction: 0.8        # outside = outer fifth: → recover, (0, 1]
    ground_enter_altitude_m: 2.0        # any mode → prevent ground crash below, m (thesis)
    ground_exit_altitude_m: 2.2         # leave it above, m, >= enter (thesis)
    recover_distance_enter_m: 17.0      # follow → recover distance above, m (thesis)
    recover_distance_exit_m: 12.0       # back to follow below, m, <= enter (thesis)
    catch_no_recover_below_m: 1.5       # catch never → recover when d < this, m (ours, SPEC)

  numerics:                  # all ours: degenerate-input handling (docs/PLANNER.md)
    min_target_height_m: 0.1     # image map depth clamp; target not higher than this above
                                 #   the carrier counts as outside the image, m, > 0
    min_ground_distance_m: 0.001 # ground policy distance clamp (→ f_max up), m, > 0
    metric_regularisation: 1.0e-9  # relative ε of the metric_weighted root solve, > 0
    accel_limit_mps2: 16.0       # cap on the summed acceleration's norm, m/s², >= 0 (0 = none)
