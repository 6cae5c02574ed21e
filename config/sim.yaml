# Defaults of the simulation, the scenario and the outcome rules. Together with
# the other config/*.yaml files this is the embedded default configuration and
# the schema of every scenario file: a key not listed here is rejected.
# docs/CONFIG.md documents every key with units and range.

scenario:
  name: demo                 # output folder renders/<name>-<seed>/ unless --out
  seed: 1                    # flight seed (--seed overrides); all randomness derives from it
  duration_s: 40.0           # time limit, s, (0, 3600]
  # Catching on/off is planner.switches.catching_enabled (false = follow-only).

world:
  # The world the flight happens in, chosen on its own (never by the pilot):
  # field - drag on the carrier and the net catch rule (the default);
  # thesis - the SPEC's airless world and its catch box, which docs/results/
  #          reproduces (thesis_* campaigns). Keys set to auto follow it:
  #          vehicle.aerodynamics, outcome.catch_rule, detector.border_blobs.
  profile: field

pilot:
  # Who makes the carrier's reference trajectory, by name from the pilot
  # registry (docs/PILOTS.md):
  #   rmp       - the RMP planner of planner.profile (interceptor by default, or thesis)
  #   waypoints - the built-in waypoint mission (carrier.waypoints), no camera
  #   hover     - hold carrier.start, no camera
  #   pursuit   - plain pursuit of a point below the detected target (the
  #               worked example of docs/PILOTS.md)
  #   interceptor - the interceptor planner (as rmp with planner.profile: interceptor)
  #   pn        - proportional navigation on a tracked estimate, aimed below
  #               the target, plans kept in the airframe envelope (a baseline)
  #   python    - a pilot written in Python, pilot.python below; flown only from
  #               Python (rmpcatch.run/campaign, python3 -m rmpcatch; the rmpcatch
  #               executable refuses it: docs/PYTHON.md)
  # rmp flies planner.profile: interceptor (default) or thesis (the thesis's planner).
  kind: rmp
  # pilot.kind python: the pilot's import path module:Class, the module found on
  # sys.path / PYTHONPATH; Class() is made afresh for every flight (docs/PYTHON.md).
  python: ""
  # Each pilot's own settings are the section pilot.<kind>, whose keys, ranges
  # and defaults are in the pilot's file (docs/PILOTS.md), e.g.
  # pilot.pursuit.standoff_m (src/flight/pursuit_pilot.cpp) and pilot.pn.*
  # (src/flight/pn_pilot.cpp); `rmpcatch config FILE` lists them.

carrier:
  start: [0.0, 0.0, 10.0]    # initial position, m, world ENU
  yaw_deg: 0.0               # initial yaw, deg, [-180, 180]
  # Waypoint mission (pilot: waypoints): straight legs flown with a smooth
  # (minimum-jerk) profile at cruise_speed_mps, holding hold_s at each point.
  cruise_speed_mps: 3.0
  hold_s: 1.0
  waypoints: []              # list of [x, y, z] in m

# The landing pad (issue 24 item 2; docs/CONFIG.md "pad"): in the scene only
# with carrier.start: pad (the carrier then starts on it at rest, motors idle).
pad:
  position: [0.0, 0.0, 0.0]  # centre of the pad's base, m, world ENU, each [-1e4, 1e4]
  radius_m: 0.75             # m, [0.3, 10]
  height_m: 0.1              # m, [0.01, 10]

# The engagement from the pad (carrier.start: pad only; docs/FLIGHT.md "Pad,
# take-off and landing"): launch, take-off, outward flight to the designated
# track, hand-over to the pilot, and (return: true) the way home and the landing.
mission:
  launch_at_s: -1.0          # s, [-1, 3600]; < 0: take off on the cue's first designation
  takeoff_height_m: 3.0      # climbed straight up over the pad first, m, [0.5, 100]
  cruise_speed_mps: 0.0      # outward speed, m/s, [0, 50]; 0 = auto: the drag-limited top speed
  accel_max_mps2: 4.0        # the outward, return and landing references' acceleration bound, m/s^2, (0, 20]
  climb_speed_mps: 3.0       # their vertical speed bound (up and down), m/s, (0, 10]
  standoff_m: 4.0            # the outward flight aims this far under the designated track, m, [0, 50]
  handover_range_m: 10.0     # ... and hands over to the pilot within this of that point (or when the camera has the target), m, [0, 1000]
  floor_m: 3.0               # the outward flight and the return stop descending at this height over the pad (soft: the law's lag), m, [0, 500]
  return: false              # after the capture (net.physics: true) fly home and land: outcome landed
  return_speed_mps: 5.0      # m/s, (0, 50]
  return_height_m: 6.0       # over the pad's top, m, [1, 500]
  landing_speed_mps: 0.5     # descent speed onto the pad, m/s, [0.1, 3]

vehicle:
  # The airframe itself (mass, inertia, rotor layout, thrust limits) is the MJCF
  # model models/hexacopter.xml. These are the parts the model cannot express.
  motor_tau_up_s: 0.0125     # first-order motor lag, thrust rising, s (RotorS firefly)
  motor_tau_down_s: 0.025    # ... thrust falling, s
  motors_off_at_s: -1.0      # failure injection: all rotors stop at this time, s; negative = never
  # Rotor failures (docs/DYNAMICS.md "Rotor failure"): list of {rotor, at_s, efficiency}:
  # from at_s (s, [0, 3600]) rotor `rotor` ([0, 5], the model's thrust<k>) gives at
  # most efficiency ([0, 1); 0 = lost) x its maximum thrust. The controller
  # re-allocates over the remaining rotors and the pilot gets the reduced envelope
  # rotor_failure_detect_delay_s later (s, [0, 10]; 0 = perfect fault detection).
  rotor_failures: []
  rotor_failure_detect_delay_s: 0.0
  # Drag (docs/DYNAMICS.md): on | off | auto (= off in world.profile thesis,
  # the SPEC's airless world; on in the field world). Airspeed is relative to the wind.
  aerodynamics: auto
  rotor_drag_coeff: 8.06428e-5       # λ of F = -|ω| λ v⊥ per rotor, N/(rad/s · m/s), [0, 1e-2] (RotorS firefly)
  thrust_coeff: 8.54858e-6           # k_T of T = k_T ω², to get ω from thrust, N/(rad/s)², (0, 1e-3] (RotorS firefly)
  body_drag_coeff: [0.02, 0.02, 0.05] # c of F = -c |v| v per body axis, N/(m/s)², [0, 10] (ours)

wind:
  # The air (docs/DYNAMICS.md); still by default. It pushes the carrier (through
  # vehicle.aerodynamics) and displaces the target from its path.
  mean_mps: [0.0, 0.0, 0.0]  # mean wind, world ENU, m/s, each [-50, 50]
  gusts: []                  # list of {start_s, duration_s, peak_mps: [x, y, z]}: 1 - cos bumps
  turbulence:                # Dryden (MIL-F-8785C), in the mean wind's axes (u along, v lateral, w up)
    enabled: false
    sigma_mps: [1.46, 1.46, 0.77]  # intensities σ_u, σ_v, σ_w, m/s, [0, 20] (light, at 10 m)
    length_m: [67.6, 67.6, 10.0]   # scale lengths L_u, L_v, L_w, m, (0, 5000] (at 10 m)
  target_drag_per_s: 0.3     # how the wind moves the target: drag / mass, 1/s, [0, 10]
  target_hold_omega_rad_s: 1.0  # ... against its position hold of this bandwidth, rad/s, (0, 20]
  target_hold_damping: 1.0   # ... and damping ratio, (0, 5]

decoys:
  # Clutter (docs/DYNAMICS.md): decoys of the kinds below in turn (decoy i is
  # kinds[i mod the number of kinds]), coloured close to the target, started
  # around it. The detector reports each one it sees and the flight associates
  # candidates with the target estimate (both detectors).
  count: 0                   # [0, 12]
  distance_min_m: 2.0        # start from the target's start, m, [0, 100]
  distance_max_m: 8.0        # m, [distance_min_m, 100]
  # Each kind: look (bird 0.25 m | drone 0.4 m | balloon 0.5 m: size and colour
  # in the model), path (stationary | linear | random | zigzag | turn, with the
  # target's other path settings: direction band, floor, zigzag, turn), speed_mps
  # (m/s, [0, 20]) and, optionally, random_dphi_deg (random: heading change per
  # walk step, deg, [0, 180]; absent = target.random_dphi_deg). At least one
  # kind when count > 0.
  kinds:
    - {look: bird, path: random, speed_mps: 5.0, random_dphi_deg: 4.0}
    - {look: drone, path: linear, speed_mps: 2.0}
    - {look: balloon, path: stationary, speed_mps: 0.0}
  # Designation by an external sensor (a ground radar tracking the target): its
  # position with this per-axis error, at t = 0 and every designation_period_s,
  # tracked by a constant-velocity filter. Before any camera track, candidates
  # are matched to it; a camera track that disagrees with it is dropped.
  # 0 = none: the candidate that looks closest is taken.
  designation_std_m: 0.0     # m, [0, 100]
  designation_period_s: 0.5  # s, [0, 60]; 0 = only at t = 0
  designation_speed_std_mps: 5.0   # the filter's velocity σ before the 2nd report, m/s, [0, 50]
  designation_accel_std_mps2: 2.0  # the target's white acceleration, m/s², [0, 50]
  # Only among decoys (count > 0); for a designation without decoys use cue:.

cue:
  # A ground cue sensor (docs/FLIGHT.md "The cue sensor"; a radar at `site`):
  # scans of range / azimuth / elevation reports of the target, of false
  # targets (birds) and clutter, into a track manager that designates one
  # track to the pilot (flown on while the camera has no target; a fresh
  # designated track keeps the flight from `lost`). Camera pilots only.
  enabled: false
  site: [-30.0, 0.0, 2.0]      # m, world frame, each [-1e4, 1e4]
  rate_hz: 2.0                 # scans per second, [0.1, 100]; the first at t = 0
  latency_s: 0.2               # a scan is delivered this much later (rounded up to a tick), s, [0, 10]
  detection_probability: 0.95  # each object, each scan, [0, 1]
  max_range_m: 1500.0          # nothing farther is reported, m, (0, 1e5]
  noise:
    # white Gaussian, std = base + per_km * range / 1 km
    range_std_m: 1.0               # m, [0, 1000]
    range_std_per_km_m: 2.0        # m per km, [0, 1000]
    azimuth_std_deg: 0.5           # deg, [0, 30]
    azimuth_std_per_km_deg: 0.5    # deg per km, [0, 30]
    elevation_std_deg: 0.5         # deg, [0, 30]
    elevation_std_per_km_deg: 0.5  # deg per km, [0, 30]
  false_targets:
    # Birds seen by the cue only: start U[min, max] from the target's start in
    # a random direction (±5 m in height), fly level at speed_mps, heading a
    # random walk.
    count: 0                       # [0, 100]
    distance_min_m: 10.0           # m, [0, 1e4]
    distance_max_m: 60.0           # m, [distance_min_m, 1e4]
    speed_mps: 8.0                 # m/s, [0, 50]
    turn_std_deg_per_sqrt_s: 20.0  # heading random walk, deg/sqrt(s), [0, 360]
  acquire_timeout_s: 5.0       # until the first designation, at most this long, the flight is not lost for want of a detection, s, [0, 600]
  clutter_per_scan: 0.0        # false reports per scan (Poisson mean), uniform in range [0, max_range_m], azimuth, elevation [0, 45 deg], [0, 100]
  track:
    # The track manager (estimation::CueTracker): constant-velocity Kalman
    # tracks, chi-square gate, greedy nearest assignment, M-of-N confirmation.
    gate_probability: 0.999        # (0, 1), 3 dof
    confirm_hits: 3                # M, [1, confirm_window]
    confirm_window: 5              # N scans from birth, [1, 32]
    delete_after_misses: 4         # confirmed tracks: scans in a row without a report, [1, 1000]
    delete_position_std_m: 50.0    # largest position std above this: deleted, m, (0, 1e4]
    accel_std_mps2: 3.0            # white acceleration, m/s², [0, 100]
    initial_speed_std_mps: 10.0    # velocity std at birth, m/s, (0, 100]
  designate:
    # handover: the track whose estimate flown back to t = 0 is nearest the
    # hand-over point (the target's start plus N(0, handover_std_m^2 I): where
    # the alarm put the intruder), within radius_m (+ speed_mps x its birth
    # time), once confirmed and clearly nearest (distance <= ambiguity_ratio x
    # the next track's); first: the first confirmed track. Kept while it
    # lives; when it dies its last estimate is the next hand-over point.
    rule: handover                 # handover | first
    handover_std_m: 3.0            # m, [0, 1000]
    radius_m: 20.0                 # m, [0, 1e4]
    speed_mps: 15.0                # m/s, [0, 100]
    ambiguity_ratio: 0.5           # [0, 1]

randomize:
  # Domain randomisation for campaigns (docs/DYNAMICS.md): per flight seed the
  # airframe differs from the model, each value drawn uniformly; controller,
  # pilots and estimator keep the nominal values. The draws go into summary.json
  # and results.csv.
  enabled: false
  mass_fraction: 0.1           # mass x U[1 - f, 1 + f], [0, 0.5]
  inertia_fraction: 0.1        # each principal inertia x U[1 - f, 1 + f], [0, 0.5]
  thrust_coeff_fraction: 0.05  # each rotor's thrust coefficient x U[1 - f, 1 + f], [0, 0.3]
  motor_tau_fraction: 0.2      # both motor time constants x U[1 - f, 1 + f], [0, 0.9]
  camera_tilt_deg: 2.0         # camera mounting tilt U[0, this], direction U[0, 360), deg, [0, 20]

odometry:
  # What the carrier knows of its own state (docs/DYNAMICS.md): off = the truth
  # (SPEC). On: white noise per physics step plus biases that random-walk; the
  # controller, the pilot and the target estimator see it, metrics the truth.
  noise: false
  position_std_m: 0.02             # white noise std per sample, m, [0, 10]
  velocity_std_mps: 0.05           # m/s, [0, 10]
  attitude_std_deg: 0.5            # deg (a small rotation in the body frame), [0, 45]
  rate_std_radps: 0.01             # body rates, rad/s, [0, 10]
  position_walk_m_per_sqrt_s: 0.01     # bias random walks: bias std after t s = walk * sqrt(t), [0, 10]
  velocity_walk_mps_per_sqrt_s: 0.005  # [0, 10]
  attitude_walk_deg_per_sqrt_s: 0.05   # [0, 45]
  rate_walk_radps_per_sqrt_s: 0.001    # [0, 10]

target:
  # stationary | linear | random | scripted (SPEC "The experiments") | zigzag | turn
  # (evasive, ours: docs/CONFIG.md) | recorded (a recorded real flight: target.recorded)
  # | evader (reacts to the carrier: target.evader)
  path: linear
  speed_mps: 2.0             # m/s, [0, 20]
  # The target as a body (net.physics true only): its mass, its largest thrust
  # (a PD on its path, |F| <= thrust_max_n, > its weight), and what it does
  # once it has met the net: fly (keeps flying its path) | cut (motors off) |
  # fight (hovers and pulls away horizontally at full thrust).
  mass_kg: 1.0               # kg, [0.1, 10]
  thrust_max_n: 25.0         # N, (0, 500]
  after_capture: cut
  # Start: relative = distance_m drawn U[distance_min_m, distance_max_m] from the
  # carrier and image radius pixel_error_px in a random image direction;
  # absolute = position.
  start: relative
  distance_min_m: 5.0
  distance_max_m: 15.0
  pixel_error_px: 200.0
  position: [3.0, 0.0, 16.0]
  # Linear/random direction: azimuth phi U[phi_min, phi_max], polar angle from +z
  # theta U[theta_min, theta_max] (SPEC: theta in [60, 120] deg).
  phi_min_deg: 0.0
  phi_max_deg: 360.0
  theta_min_deg: 60.0
  theta_max_deg: 120.0
  random_step_s: 0.01        # random walk: update period, s
  random_dphi_deg: 1.5       # per update, phi += U[-dphi, dphi]
  random_dtheta_deg: 1.0     # per update, theta += U[-dtheta, dtheta]
  floor_clearance_m: 8.0     # linear/random/evasive reflect off this clearance above terrain (ground dive: 3); an evader never descends below it
  zigzag_amplitude_m: 3.0    # zigzag: lateral offset from the mean line within ±this, m, (0, 100]
  zigzag_angle_deg: 45.0     # zigzag: legs at ±this from the mean heading, deg, (0, 90)
  turn_after_s: 4.0          # turn: the sudden turn happens this long after the start, s, [0, 3600]
  turn_angle_deg: 90.0       # turn: by this much, left or right (drawn), deg, [0, 180]
  max_accel_mps2: 0.0        # linear/random/zigzag/turn: the target's velocity follows the path's at most this fast, m/s², [0, 1000]; 0 = jumps with it
  waypoints: []              # scripted: list of {position: [x, y, z], speed_mps: s}
  recorded:                  # path recorded (docs/CONFIG.md "Recorded flights"): a CSV flight placed on the start
    file: ""                 # CSV file: absolute, else relative to the working directory, else to the repository
    columns: "timestamp,tx,ty,tz,qx,qy,qz,qw"  # time (s), x, y, z (m)[, quaternion x, y, z, w]: 4 or 8 names
    attitude_frame: flu      # the quaternion's frame: flu (x forward, y left, z up) | rdf (x right, y down, z forward: UZH-FPV)
    yaw_deg: 0.0             # the recording turned about the vertical through the start, deg, [-360, 360]
    time_offset_s: 0.0       # start this far into the recording (that point is placed on the start), s, [0, duration)
    time_scale: 1.0          # recording seconds per flight second, (0, 10]: 2 = twice as fast
    smoothing_hz: 2.0        # smoothing spline: gain 1/(1 + (f/smoothing_hz)^4) on a sine of frequency f, Hz, (0, 100]
    max_gap_s: 0.5           # a longer step between consecutive samples is an error, s, (0, 60]
  evader:                    # path evader (docs/CONFIG.md "Evaders"): cruises at speed_mps along the drawn heading until it notices the carrier
    strategy: flee           # flee (away, tilted up) | jink (runs away, redrawing its direction ever faster as the carrier closes) | break (hard level turn when the time to go is short)
    speed_max_mps: 5.0       # m/s, (0, 50]; >= target.speed_mps
    accel_max_mps2: 5.0      # m/s², (0, 100]
    velocity_gain_per_s: 4.0 # its velocity follows the strategy's at this rate (then clipped to accel_max), 1/s, (0, 100]
    reaction_s: 0.3          # acts on the carrier's state this old, s, [0, 5]
    sense_range_m: 15.0      # notices the carrier within this range, m, (0, 10000]
    sense_half_angle_deg: 180.0  # ... inside this cone about straight down, deg, (0, 180] (180: all round)
    flee_up_weight: 0.5      # flee: upward tilt of the escape direction (0 level, 1 = 45° up), [0, 10]
    ceiling_m: 120.0         # flee: no climbing above this height over the ground at its start, m, (0, 10000]
    jink_cone_deg: 60.0      # jink: runs within this angle of straight away, deg, [0, 180]
    jink_rate_far_hz: 0.3    # jink: direction redraws per second with the carrier at jink_far_m or farther, [0, 50]
    jink_rate_near_hz: 2.0   # ... and at jink_near_m or nearer, [0, 50]
    jink_far_m: 10.0         # m, > jink_near_m
    jink_near_m: 2.0         # m, [0, 10000]
    break_time_to_go_s: 1.0  # break: when range / closing speed falls under this, s, (0, 30]
    break_duration_s: 1.0    # ... for this long, s, (0, 30]

net:
  # Net physics (issue 24; docs/DYNAMICS.md "Net physics"): false = the net rule
  # as before (a kinematic target, a ring crossing judged by speed). true = the
  # target is a MuJoCo body of target.mass_kg flying its path with bounded
  # thrust, the net a colliding ring and a spring-damper pocket on the carrier;
  # `caught` when the target stays in the pocket hold_s, `bounced` when it left
  # the net. Needs the net catch rule and a pilot on the camera.
  physics: false
  hold_s: 1.0                # s, [0, 60]: caught after this long in the pocket
  escape_m: 0.3              # m, (0, 10]: bounced this far outside the ring / above its plane
  ring_height_m: 0.40        # m above the carrier's origin, [0.25, 1]
  pocket_mass_kg: 0.1        # kg, [0.01, 1]
  pocket_stiffness_n_per_m: 400.0          # slide spring (z), [10, 1e5]
  pocket_damping_n_s_per_m: 30.0           # slide damper, [0, 1e4]
  pocket_tilt_stiffness_n_m_per_rad: 20.0  # hinge springs (x, y), [0.1, 1e4]
  pocket_tilt_damping_n_m_s_per_rad: 1.0   # hinge dampers, [0, 1e3]
  friction: 0.8              # sliding friction of the net and the target body, [0, 3]
  # The release (docs/FLIGHT.md "Release"; only while a caught target is carried
  # home, mission.return): the net lets the target go once the carried mass,
  # estimated from the rotors' vertical thrust and the vertical momentum over
  # release_window_s, exceeds release_mass_ratio x the mass the collective
  # limit lifts; the carrier lands alone (outcome `released`).
  release: true
  release_window_s: 1.0      # s, [0.1, 10]
  release_mass_ratio: 0.9    # [0.5, 2]: above 0.9, hovering leaves < 10 % of the collective to fly with
  # The distress rule (same section): also let go once the carrier, carrying,
  # has sunk faster than release_sink_mps or tilted beyond release_tilt_deg with
  # its controller saturated for release_distress_s (a load it cannot balance).
  release_distress: true
  release_sink_mps: 4.0      # m/s, [0.5, 20]: 1 m/s beyond the return's descent bound (mission.climb_speed_mps)
  release_tilt_deg: 60.0     # deg, [10, 180]: 15 deg beyond the controller's tilt limit
  release_distress_s: 0.5    # s, [0, 10]

scene:
  name: flat                 # flat | mountain (models/scene_<name>.xml)
  model_file: ""             # optional: your own MJCF scene instead (same names: carrier, target, up_camera)
  terrain:                   # the height field of the mountain scene, generated at load time
    type: hill               # hill (Gaussian peak) | ridge (Gaussian ridge along y) | flat
    peak_height_m: 8.0
    sigma_m: 10.0            # Gaussian width, m
    center_x_m: 20.0
    center_y_m: 0.0
    half_size_m: 60.0        # the height field spans [-half, half]^2, m
    grid_points: 121         # samples per side, [3, 1001]

sim:
  timestep_s: 0.002          # physics step, s (500 Hz), [1e-5, 0.01]
  planner_rate_hz: 10.0      # replanning rate (thesis: 10 Hz); must divide the physics rate
  log_rate_hz: 100.0         # log.csv rate; must divide the physics rate

outcome:
  # box: SPEC, caught inside the catch_horizontal_m x catch_vertical_m box; the
  # target touches nothing. net: caught when the target's centre passes down
  # through the carrier's net ring at most capture_speed_max_mps relative to it;
  # faster, or touching the carrier's body, is `collision`. auto = box in
  # world.profile thesis, net in the field world.
  catch_rule: auto
  capture_speed_max_mps: 3.0 # net rule, m/s, (0, 50]
  lost_after_s: 1.0          # no valid detection this long -> lost
  catch_horizontal_m: 0.6    # caught: horizontal centre distance below this ...
  catch_vertical_m: 0.25     # ... and vertical distance below this
  max_distance_m: 1000.0     # diverged: carrier farther than this from the origin
  max_speed_mps: 100.0       # diverged: carrier faster than this
