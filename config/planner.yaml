# Defaults of the RMP planner (planner/, rmp/; docs/PLANNER.md). Embedded into
# the binary; this file is the schema of the `planner:` keys a scenario file or
# --set may override (unknown keys are rejected). Sources: "thesis" = the thesis
# (table/equation given), "SPEC" = ../shared/SPEC.md, "ours" = not in the thesis.
# The replanning rate is not here: it is the scenario's sim.planner_rate_hz (10 Hz,
# thesis §3.6), so there is one source for it.

planner:
  # Which RMP planner the rmp pilot flies (docs/PLANNER.md):
  #   thesis      - the thesis's planner, modes and Table 3.1 columns (reproduces docs/results)
  #   interceptor - the interceptor: intercept-point attractor on a target estimate,
  #                 final approach at capture speed, keep-in-view, terrain ahead, envelope
  profile: interceptor       # default; the thesis campaigns set thesis (the pilot only: the world is world.profile)

  # The interceptor profile (ours; tuned on seeds 1000-1999 only). Never reads
  # target.speed_mps or planner.target_speed_mps.
  interceptor:
    follow_height_m: 4.0           # standoff below the target while approaching / following, m, [0.5, 30]
    time_to_go_min_s: 0.8          # t_go = max(this, range / closing speed), s, [0.1, 10]
    closing_speed_base_mps: 3.0    # closing-speed limit = base + gain * |estimated target speed|, m/s, (0, 30]
    closing_speed_gain: 0.5        # [0, 5]
    velocity_gain_per_s: 3.0       # acceleration per m/s of velocity error, 1/s, (0, 50]
    target_accel_feedforward: 1.0  # weight of the estimated target acceleration, [0, 1]
    lead_max_s: 0.0                # the approach predicts the target at most this far ahead (0 = up to t_go), s, [0, 10]
    capture_speed_mps: 1.5         # bound on the relative speed at capture (the net's), m/s, (0, 10]
    capture_speed_margin_mps: 0.1  # the last gap is planned this much below the bound (tracking allowance), m/s, [0, capture_speed_mps)
    final_climb_fast_mps: 3.0      # final climb relative to the target far below it; <= the planned capture speed: that speed all the way, m/s, [0, 10]
    final_brake_mps2: 2.0          # braking from the fast climb to the planned capture speed, m/s^2, (0, 20]
    final_capture_gap_m: 0.5       # the last gap below the target flown at the planned capture speed, m, [0, 10]
    final_enter_radius_m: 0.5      # horizontally within this: final approach, m, (0, 5]
    final_exit_radius_m: 2.5       # back to approach beyond this, m, [final_enter_radius_m, 10] (tuning seeds: 1.2 lost every zigzag)
    final_velocity_gain_per_s: 4.0 # velocity gain in the final approach, 1/s, (0, 50]
    final_view_slow: 0.9           # view guard: the final climb slows beyond this fraction of the half-field tangent, [0, 2]
    final_view_open: 1.2           # ... and opens the gap at capture speed at this fraction; 0 = off, (final_view_slow, 2]
    final_view_tolerance_m: 0.05   # horizontal error the view guard ignores, m, [0, 2]
    final_stage_gap_m: 0.1         # stage and commit: hold the target this far above the capture height (box top / net plane) until aligned; 0 = off, m, [0, 5]
    final_stage_gain_per_s: 4.0    # relative climb per metre of height error near the stage gap, 1/s, (0, 50]
    final_commit_radius_m: 0.2     # commit to the capture when the predicted miss at contact is under this, m, (0, 2]
    final_abort_radius_m: 0.3      # back to the stage gap when it exceeds this, m, [final_commit_radius_m, 5]
    final_commit_band_m: 0.2       # commit only within this height above the stage height, m, [0, 5]
    final_commit_gain_per_s: 10.0  # vertical velocity gain once committed (staging on), 1/s, (0, 50]
    disturbance_tau_s: 2.0         # horizontal disturbance estimate (a steady push: wind on the drag), time constant, s; 0 = off, [0, 100]
    disturbance_limit_mps2: 3.0    # ... its magnitude at most this, m/s^2, [0, 20]
    disturbance_residual_limit_mps2: 1.0  # ... each replanning's residual at most this (a manoeuvre's lag is not a push), m/s^2, [0, 20]
    view_margin: 0.6               # keep-in-view acts beyond this fraction of the half field of view, (0, 1)
    view_gain_per_s2: 6.0          # keep-in-view acceleration per metre of lateral excess, 1/s², [0, 100]
    view_metric: 4.0               # keep-in-view metric at the image edge, [0, 1000]
    ground_band_m: 2.5             # never plan below this clearance over the terrain ahead, m, [0, 20]
    ground_decel_mps2: 3.0         # descent-rate bound v_z >= -sqrt(2 b (clearance - band)), m/s², (0, 9]
    ground_lookahead_s: 2.0        # terrain sampled along the path this far ahead, s, [0, 10]
    ground_lookahead_samples: 5    # ... at this many points, [1, 50]
    ground_gain_per_s: 4.0         # acceleration per m/s of descent-rate violation, 1/s, (0, 50]
    ground_metric: 50.0            # metric of the terrain barrier when active, [0, 1e4]
    memory_s: 0.0                  # track memory: how much of the target's past is kept to predict it by what it did when last here; 0 = off, s, [0, 600] (docs/PLANNER.md "Track memory")
    memory_min_age_s: 3.0          # ... a matched past state is at least this old, s, [0.1, 60]
    memory_match_m: 1.5            # ... position radius of a match, m, (0, 20]
    memory_match_mps: 2.0          # ... velocity radius of a match, m/s, (0, 20]
    strike_horizon_s: 0.0          # strike: intercept-point re-planning with minimum-jerk primitives, latest time to the capture state looked at; 0 = off, s, [0, 5] (docs/PLANNER.md "Strike")
    strike_min_s: 0.3              # ... earliest, s, [0.05, 5]
    strike_step_s: 0.05            # ... spacing of the times tried, s, [0.01, 1]
    strike_gap_m: 0.3              # ... the target this far above the capture height at that time, m, [0, 5]
    strike_rise_mps: 1.0           # ... the carrier rising this fast relative to the target then, m/s, [0, 10]
    # Watch (docs/PLANNER.md "Watch"): hold below the centre of a fast target's
    # recent track, deep enough to see all of it, and catch by the strike.
    watch_window_s: 0.0            # the track the watch is centred on, s (0 = off: the approach chases), [0, 60]
    watch_speed_min_mps: 4.0       # ... only when that track's mean speed is above this, m/s, [0, 50]
    watch_view_fraction: 0.7       # ... its spread filling at most this of the half field of view, (0, 1]
    watch_depth_max_m: 12.0        # ... at most this far below its mean height (at least follow_height_m), m, [0.5, 50]
    watch_accel_max_mps2: 2.0      # ... its horizontal acceleration at most this inside the view cone (the cone may ask for more), m/s², (0, 20]
    watch_cone_fraction: 0.7       # ... the view cone keeps the target within this fraction of the half field (0 = no cone: a track that does not need the camera, e.g. the cue's), [0, 1]
    strike_horizon_free_s: 5.0     # the strike's horizon without a track-memory replay, s, [0, 5]
    envelope_margin: 0.9           # plan within this fraction of the thrust range and tilt limit, (0, 1]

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
