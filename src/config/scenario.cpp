#include "rmpcatch/config/scenario.hpp"

#include <cmath>
#include <filesystem>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/config/load_controller.hpp"
#include "rmpcatch/config/load_cue.hpp"
#include "rmpcatch/config/load_perception.hpp"
#include "rmpcatch/config/load_pilot.hpp"
#include "rmpcatch/config/load_planner.hpp"
#include "rmpcatch/config/recording.hpp"
#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::config {

namespace {

// The target estimator's own parameters (config/estimator.yaml; its sensor-noise
// model is derived from the perception noise by the flight).
void loadEstimator(const ConfigNode& e, estimation::EstimatorParams& p) {
  const std::vector<ConfigNode> models = e.getList("models");
  if (models.empty() || models.size() > static_cast<std::size_t>(estimation::kMaxModels)) {
    e.fail("models", "must list 1 to " + std::to_string(estimation::kMaxModels) + " models, got " +
                         std::to_string(models.size()));
  }
  p.models.clear();
  double probability = 0.0;
  for (const ConfigNode& m : models) {
    m.checkKeys({"kind", "process_noise_psd", "mean_sojourn_s", "initial_probability"});
    estimation::MotionModelParams mp;
    mp.kind = m.getEnum("kind", {"constant_velocity", "constant_acceleration"}) == "constant_velocity"
                  ? estimation::MotionModelKind::kConstantVelocity
                  : estimation::MotionModelKind::kConstantAcceleration;
    mp.process_noise_psd = m.getDouble("process_noise_psd", Range::openClosed(0, 1e4));
    mp.mean_sojourn_s = m.getDouble("mean_sojourn_s", Range::openClosed(0, 1e4));
    mp.initial_probability = m.getDouble("initial_probability", Range::closed(0, 1));
    probability += mp.initial_probability;
    p.models.push_back(mp);
  }
  if (!(probability > 0.0)) e.fail("models", "the initial_probability values must not all be 0");
  p.cv_acceleration_std_m_s2 = e.getDouble("cv_acceleration_std_m_s2", Range::openClosed(0, 100));
  p.init_velocity_std_m_s = e.getDouble("init_velocity_std_m_s", Range::openClosed(0, 100));
  p.init_acceleration_std_m_s2 = e.getDouble("init_acceleration_std_m_s2", Range::openClosed(0, 100));
  p.gate_probability = e.getDouble("gate_probability", Range::open(0, 1));
  p.gate_extra_std_m = e.getDouble("gate_extra_std_m", Range::closed(0, 100));
  p.reinit_after_rejections = e.getInt("reinit_after_rejections", Range::closed(1, 10000));
  p.history_s = e.getDouble("history_s", Range::closed(0, 10));
  p.lost_after_s = e.getDouble("lost_after_s", Range::openClosed(0, 100));
  p.lost_position_std_m = e.getDouble("lost_position_std_m", Range::openClosed(0, 1000));
  p.noise.white_std_px = e.getDouble("white_std_px", Range::closed(0, 100));
  p.noise.white_depth_fraction = e.getDouble("white_depth_fraction", Range::closed(0, 10));
}

// The `auto` values the flight resolves from its pilot (flight.cpp: the net rule
// and catching need a pilot on the camera, collective_raise asks the pilot, the
// estimator runs for pilots that read it or with decoys), recorded as used. A
// pilot that cannot be built leaves them as given: the flight reports why.
void recordPilotChoices(const ScenarioParams& s, const ConfigNode& root) {
  std::unique_ptr<flight::Pilot> pilot;
  try {
    pilot = flight::makePilot(s);
  } catch (const std::exception&) {
    return;
  }
  const bool camera = pilot->usesCamera();
  const bool net = s.outcome.catch_rule == flight::OutcomeParams::CatchRule::kNet && camera;
  root.child("outcome").record("catch_rule", net ? "net" : "box");
  using Raise = control::ControllerParams::CollectiveRaise;
  const Raise raise = s.controller.collective_raise;
  const bool allow = raise == Raise::kAuto ? !pilot->forbidsCollectiveRaise() : raise == Raise::kAllow;
  root.child("controller").child("allocation").record("collective_raise", allow ? "allow" : "forbid");
  const bool estimator = camera && (s.estimator_always || pilot->readsTargetEstimate() || s.decoys.count > 0);
  root.child("estimator").record("run", estimator ? "on" : "off");
}

constexpr double kDeg = M_PI / 180.0;
// The physics step: 10 us (100 kHz) to 10 ms. Below that a flight is billions
// of silent steps (a hang), not a finer simulation.
const Range kTimestep = Range::closed(1e-5, 0.01);
// Replanning and log rates: 0.1 Hz to 1 kHz (each must divide the physics rate).
const Range kRate = Range::closed(0.1, 1000.0);

/// target.recorded.file: absolute; else relative to the working directory, else
/// to the repository (first that exists).
std::string resolveRecording(const ConfigNode& n, const std::string& key) {
  namespace fs = std::filesystem;
  const std::string p = n.getString(key);
  if (p.empty()) n.fail(key, "must name a CSV file when target.path is recorded");
  std::vector<std::string> tried{p};
#ifdef RMPCATCH_SOURCE_DIR
  if (!fs::path(p).is_absolute()) tried.push_back((fs::path(RMPCATCH_SOURCE_DIR) / p).string());
#endif
  return n.firstFile(key, tried, "file");
}

// The recorded path's keys; the file is read and fitted only when the path is recorded.
void loadRecorded(const ConfigNode& r, bool used, sim::TargetPathParams& tp) {
  tp.recorded_yaw_rad = r.getDouble("yaw_deg", Range::closed(-360, 360)) * kDeg;
  tp.recorded_time_offset_s = r.getDouble("time_offset_s", Range::closed(0, 1e6));
  tp.recorded_time_scale = r.getDouble("time_scale", Range::openClosed(0, 10));
  const double smoothing_hz = r.getDouble("smoothing_hz", Range::openClosed(0, 100));
  const double max_gap_s = r.getDouble("max_gap_s", Range::openClosed(0, 60));
  const sim::RecordedFrame frame =
      r.getEnum("attitude_frame", {"flu", "rdf"}) == "flu" ? sim::RecordedFrame::kFlu : sim::RecordedFrame::kRdf;
  RecordingColumns columns;
  try {
    columns = parseRecordingColumns(r.getString("columns"));
  } catch (const std::invalid_argument& e) {
    r.fail("columns", e.what());
  }
  (void)r.getString("file");  // read (and so recorded) whether used or not
  if (!used) return;
  const std::string file = resolveRecording(r, "file");
  const sim::Recording rec = readRecordingCsv(file, columns, max_gap_s);
  try {
    tp.recorded = std::make_shared<const sim::RecordedTrack>(rec, smoothing_hz, frame);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  const double d = tp.recorded->duration();
  if (!(tp.recorded_time_offset_s < d)) {
    r.fail("time_offset_s", "must be in [0, " + formatNumber(d) + ") s (the duration of " + file + "), got " +
                                formatNumber(tp.recorded_time_offset_s));
  }
}

// The evader's keys (sim/evader.hpp); its cruise speed is target.speed_mps.
void loadEvader(const ConfigNode& ta, bool used, double cruise_mps, sim::EvaderParams& ep) {
  const ConfigNode e = ta.child("evader");
  const std::string strategy = e.getEnum("strategy", {"flee", "jink", "break"});
  ep.strategy = strategy == "flee" ? sim::EvadeStrategy::kFlee
                : strategy == "jink" ? sim::EvadeStrategy::kJink
                                     : sim::EvadeStrategy::kBreak;
  ep.speed_max_mps = e.getDouble("speed_max_mps", Range::openClosed(0, 50));
  ep.accel_max_mps2 = e.getDouble("accel_max_mps2", Range::openClosed(0, 100));
  ep.velocity_gain_per_s = e.getDouble("velocity_gain_per_s", Range::openClosed(0, 100));
  ep.reaction_s = e.getDouble("reaction_s", Range::closed(0, 5));
  ep.sense_range_m = e.getDouble("sense_range_m", Range::openClosed(0, 1e4));
  ep.sense_half_angle_rad = e.getDouble("sense_half_angle_deg", Range::openClosed(0, 180)) * kDeg;
  ep.flee_up_weight = e.getDouble("flee_up_weight", Range::closed(0, 10));
  ep.ceiling_above_ground_m = e.getDouble("ceiling_m", Range::openClosed(0, 1e4));
  ep.jink_cone_rad = e.getDouble("jink_cone_deg", Range::closed(0, 180)) * kDeg;
  ep.jink_rate_far_hz = e.getDouble("jink_rate_far_hz", Range::closed(0, 50));
  ep.jink_rate_near_hz = e.getDouble("jink_rate_near_hz", Range::closed(0, 50));
  ep.jink_near_m = e.getDouble("jink_near_m", Range::closed(0, 1e4));
  ep.jink_far_m = e.getDouble("jink_far_m", Range::closed(0, 1e4));
  if (!(ep.jink_far_m > ep.jink_near_m)) {
    failAcross({{e, "jink_far_m"}, {e, "jink_near_m"}},
               "must be > target.evader.jink_near_m (" + formatNumber(ep.jink_near_m) + "), got " + formatNumber(ep.jink_far_m));
  }
  ep.break_time_to_go_s = e.getDouble("break_time_to_go_s", Range::openClosed(0, 30));
  ep.break_duration_s = e.getDouble("break_duration_s", Range::openClosed(0, 30));
  ep.cruise_speed_mps = cruise_mps;
  if (used) {
    requireAtLeast({e, "speed_max_mps"}, ep.speed_max_mps, {ta, "speed_mps"}, cruise_mps, "",
                   ", the evader's cruise speed");
  }
}

// The target: where it starts and the path it flies (sim/target_path.hpp).
void loadTarget(const ConfigNode& ta, ScenarioParams& s) {
  auto& tp = s.target_path;
  tp.kind = sim::parsePathKind(ta.getEnum("path", sim::pathKindNames()));
  tp.speed_mps = ta.getDouble("speed_mps", Range::closed(0, 20));
  s.target_start = ta.getEnum("start", {"relative", "absolute"}) == "absolute" ? ScenarioParams::TargetStart::kAbsolute
                                                                               : ScenarioParams::TargetStart::kRelative;
  s.target_distance_min_m = ta.getDouble("distance_min_m", Range{0.0, 100.0, true, false});
  s.target_distance_max_m = ta.getDouble("distance_max_m", Range{0.0, 100.0, true, false});
  requireAtLeast({ta, "distance_max_m"}, s.target_distance_max_m, {ta, "distance_min_m"}, s.target_distance_min_m);
  s.target_pixel_error_px = ta.getDouble("pixel_error_px", Range::closed(0, 5000));
  s.target_position = ta.getVec3("position", Range::closed(-1e4, 1e4));
  tp.phi_min_rad = ta.getDouble("phi_min_deg", Range::closed(-360, 720)) * kDeg;
  tp.phi_max_rad = ta.getDouble("phi_max_deg", Range::closed(-360, 720)) * kDeg;
  tp.theta_min_rad = ta.getDouble("theta_min_deg", Range::closed(0, 180)) * kDeg;
  tp.theta_max_rad = ta.getDouble("theta_max_deg", Range::closed(0, 180)) * kDeg;
  requireAtLeast({ta, "phi_max_deg"}, tp.phi_max_rad, {ta, "phi_min_deg"}, tp.phi_min_rad, "", "", false);
  requireAtLeast({ta, "theta_max_deg"}, tp.theta_max_rad, {ta, "theta_min_deg"}, tp.theta_min_rad, "", "", false);
  tp.random_step_s = ta.getDouble("random_step_s", Range{0.0, 10.0, true, false});
  tp.random_dphi_rad = ta.getDouble("random_dphi_deg", Range::closed(0, 180)) * kDeg;
  tp.random_dtheta_rad = ta.getDouble("random_dtheta_deg", Range::closed(0, 180)) * kDeg;
  tp.floor_clearance_m = ta.getDouble("floor_clearance_m", Range::closed(0, 1000));
  tp.zigzag_amplitude_m = ta.getDouble("zigzag_amplitude_m", Range::openClosed(0, 100));
  tp.zigzag_angle_rad = ta.getDouble("zigzag_angle_deg", Range::open(0, 90)) * kDeg;
  tp.turn_after_s = ta.getDouble("turn_after_s", Range::closed(0, 3600));
  tp.turn_angle_rad = ta.getDouble("turn_angle_deg", Range::closed(0, 180)) * kDeg;
  tp.max_accel_mps2 = ta.getDouble("max_accel_mps2", Range::closed(0, 1000));
  for (const ConfigNode& w : ta.getList("waypoints")) {
    w.checkKeys({"position", "speed_mps"});
    tp.waypoints.push_back({w.getVec3("position", Range::closed(-1e4, 1e4)),
                            w.getDouble("speed_mps", Range{0.0, 50.0, true, false})});
  }
  if (tp.kind == sim::PathKind::kScripted && tp.waypoints.empty()) {
    failAcross({{ta, "waypoints"}, {ta, "path"}}, "must list at least one {position, speed_mps} when target.path is scripted");
  }
  loadRecorded(ta.child("recorded"), tp.kind == sim::PathKind::kRecorded, tp);
  loadEvader(ta, tp.kind == sim::PathKind::kEvader, tp.speed_mps, s.target_evader);
}

// Decoys: how many, where they start, their kinds (look and motion, in turn)
// and the designation that tells the target from them.
void loadDecoys(const ConfigNode& dc, flight::DecoyParams& d) {
  d.count = dc.getInt("count", Range::closed(0, 12));
  d.distance_min_m = dc.getDouble("distance_min_m", Range::closed(0, 100));
  d.distance_max_m = dc.getDouble("distance_max_m", Range::closed(0, 100));
  requireAtLeast({dc, "distance_max_m"}, d.distance_max_m, {dc, "distance_min_m"}, d.distance_min_m);
  d.kinds.clear();
  for (const ConfigNode& k : dc.getList("kinds")) {
    k.checkKeys({"look", "path", "speed_mps", "random_dphi_deg"});
    sim::DecoyKindParams kind;
    kind.look = sim::parseDecoyLook(k.getEnum("look", sim::decoyLookNames()));
    kind.path = sim::parsePathKind(k.getEnum("path", {"stationary", "linear", "random", "zigzag", "turn"}));
    kind.speed_mps = k.getDouble("speed_mps", Range::closed(0, 20));
    if (k.has("random_dphi_deg")) kind.random_dphi_rad = k.getDouble("random_dphi_deg", Range::closed(0, 180)) * kDeg;
    d.kinds.push_back(kind);
  }
  if (d.count > 0 && d.kinds.empty()) {
    failAcross({{dc, "kinds"}, {dc, "count"}}, "must list at least one {look, path, speed_mps} when decoys.count > 0");
  }
  d.designation_std_m = dc.getDouble("designation_std_m", Range::closed(0, 100));
  d.designation_period_s = dc.getDouble("designation_period_s", Range::closed(0, 60));
  d.designation_speed_std_mps = dc.getDouble("designation_speed_std_mps", Range::closed(0, 50));
  d.designation_accel_std_mps2 = dc.getDouble("designation_accel_std_mps2", Range::closed(0, 50));
}

}  // namespace

int stepsPerPeriod(double rate_hz, double timestep_s, const ConfigNode& node, const std::string& key,
                   const ConfigNode& sim) {
  const std::uint64_t n = flight::periodTicksOrZero(rate_hz, timestep_s);  // the flight's own rule
  if (n == 0) {
    failAcross({{node, key}, {sim, "timestep_s"}}, "must divide the physics rate " + formatNumber(1.0 / timestep_s) +
                                                       " Hz (1/sim.timestep_s), got " + formatNumber(rate_hz));
  }
  return static_cast<int>(n);
}

namespace {

// Net physics (docs/DYNAMICS.md "Net physics"): net.* and the target body's target.* keys.
void loadNetPhysics(const ConfigNode& root, ScenarioParams& s) {
  const ConfigNode ta = root.child("target");
  sim::NetPhysicsParams& n = s.world.net_physics;
  n.target_mass_kg = ta.getDouble("mass_kg", Range::closed(0.1, 10));
  n.target_thrust_max_n = ta.getDouble("thrust_max_n", Range::openClosed(0, 500));
  s.target_after_capture = sim::parseTargetBehaviour(ta.getEnum("after_capture", sim::targetBehaviourNames()));
  const ConfigNode ne = root.child("net");
  n.enabled = ne.getBool("physics");
  if (n.enabled && !(n.target_thrust_max_n > n.target_mass_kg * 9.81)) {
    failAcross({{ta, "thrust_max_n"}, {ta, "mass_kg"}},
               "target.thrust_max_n must exceed the target's weight (mass_kg x 9.81 = " +
                   formatNumber(n.target_mass_kg * 9.81) + " N) when net.physics is true");
  }
  s.outcome.net_hold_s = ne.getDouble("hold_s", Range::closed(0, 60));
  s.outcome.net_escape_m = ne.getDouble("escape_m", Range::openClosed(0, 10));
  n.ring_height_m = ne.getDouble("ring_height_m", Range::closed(0.25, 1.0));
  n.pocket_mass_kg = ne.getDouble("pocket_mass_kg", Range::closed(0.01, 1.0));
  n.pocket_stiffness_n_per_m = ne.getDouble("pocket_stiffness_n_per_m", Range::closed(10, 1e5));
  n.pocket_damping_n_s_per_m = ne.getDouble("pocket_damping_n_s_per_m", Range::closed(0, 1e4));
  n.pocket_tilt_stiffness_n_m_per_rad = ne.getDouble("pocket_tilt_stiffness_n_m_per_rad", Range::closed(0.1, 1e4));
  n.pocket_tilt_damping_n_m_s_per_rad = ne.getDouble("pocket_tilt_damping_n_m_s_per_rad", Range::closed(0, 1e3));
  n.friction = ne.getDouble("friction", Range::closed(0, 3));
  flight::LoadReleaseParams& r = s.mission.release;
  r.enabled = ne.getBool("release");
  r.window_s = ne.getDouble("release_window_s", Range::closed(0.1, 10));
  r.mass_ratio = ne.getDouble("release_mass_ratio", Range::closed(0.5, 2));
  r.distress = ne.getBool("release_distress");
  r.sink_mps = ne.getDouble("release_sink_mps", Range::closed(0.5, 20));
  r.tilt_deg = ne.getDouble("release_tilt_deg", Range::closed(10, 180));
  r.distress_s = ne.getDouble("release_distress_s", Range::closed(0, 10));
}


// scenario: name, seed, duration.
void loadRun(const ConfigNode& sc, ScenarioParams& s) {
  s.name = sc.getString("name");
  if (!isValidName(s.name)) {
    sc.fail("name", "must be 1 to 100 letters, digits, . _ + - (not . or ..), got " + quoteForMessage(s.name));
  }
  s.seed = sc.getUint64("seed");
  s.duration_s = sc.getDouble("duration_s", Range{0.0, 3600.0, true, false});
}

// carrier: where the catcher starts and the waypoints pilot's route.
void loadCarrier(const ConfigNode& ca, const ConfigNode& pi, ScenarioParams& s) {
  // [x, y, z], or pad: at rest on the landing pad (the flight puts it there).
  s.mission.start_on_pad = ca.has("start") && ca.yaml()["start"].IsScalar();
  if (s.mission.start_on_pad) {
    const std::string start = ca.getString("start");
    if (start != "pad") ca.fail("start", "must be [x, y, z] (each in [-10000, 10000]) or pad, got '" + start + "'");
  } else {
    s.carrier_start = ca.getVec3("start", Range::closed(-1e4, 1e4));
  }
  s.carrier_yaw_rad = ca.getDouble("yaw_deg", Range::closed(-180, 180)) * kDeg;
  s.cruise_speed_mps = ca.getDouble("cruise_speed_mps", Range{0.0, 20.0, true, false});
  s.hold_s = ca.getDouble("hold_s", Range::closed(0, 60));
  s.carrier_waypoints = ca.getVec3List("waypoints", Range::closed(-1e4, 1e4));
  if (s.pilot.kind == "waypoints" && s.carrier_waypoints.empty()) {
    failAcross({{ca, "waypoints"}, {pi, "kind"}}, "must list at least one [x, y, z] when pilot.kind is waypoints");
  }
}

// pad: the landing pad's place and size; mission: the engagement from it.
void loadPadAndMission(const ConfigNode& pa, const ConfigNode& mi, ScenarioParams& s) {
  s.world.pad.position = pa.getVec3("position", Range::closed(-1e4, 1e4));
  s.world.pad.radius_m = pa.getDouble("radius_m", Range::closed(0.3, 10));
  s.world.pad.height_m = pa.getDouble("height_m", Range::closed(0.01, 10));
  flight::MissionParams& m = s.mission;
  m.launch_at_s = mi.getDouble("launch_at_s", Range::closed(-1, 3600));
  m.takeoff_height_m = mi.getDouble("takeoff_height_m", Range::closed(0.5, 100));
  m.cruise_speed_mps = mi.getDouble("cruise_speed_mps", Range::closed(0, 50));
  m.accel_max_mps2 = mi.getDouble("accel_max_mps2", Range::openClosed(0, 20));
  m.climb_speed_mps = mi.getDouble("climb_speed_mps", Range::openClosed(0, 10));
  m.standoff_m = mi.getDouble("standoff_m", Range::closed(0, 50));
  m.handover_range_m = mi.getDouble("handover_range_m", Range::closed(0, 1000));
  m.floor_m = mi.getDouble("floor_m", Range::closed(0, 500));
  m.return_home = mi.getBool("return");
  m.return_speed_mps = mi.getDouble("return_speed_mps", Range::openClosed(0, 50));
  m.return_height_m = mi.getDouble("return_height_m", Range::closed(1, 500));
  m.landing_speed_mps = mi.getDouble("landing_speed_mps", Range::closed(0.1, 3));
  s.world.pad.enabled = m.start_on_pad;  // the pad is in the scene only then
}

// vehicle: motor lag, motor and rotor failures, rotor and body drag.
void loadVehicle(const ConfigNode& ve, bool thesis_world, ScenarioParams& s) {
  s.world.motor.tau_up_s = ve.getDouble("motor_tau_up_s", Range{0.0, 1.0, true, false});
  s.world.motor.tau_down_s = ve.getDouble("motor_tau_down_s", Range{0.0, 1.0, true, false});
  s.motors_off_at_s = ve.getDouble("motors_off_at_s", Range::closed(-1, 3600));
  for (const ConfigNode& f : ve.getList("rotor_failures")) {
    f.checkKeys({"rotor", "at_s", "efficiency"});
    s.rotor_failures.push_back({f.getInt("rotor", sim::limits::kRotorIndex),
                                f.getDouble("at_s", sim::limits::kRotorFailureAt),
                                f.getDouble("efficiency", sim::limits::kRotorEfficiency)});
  }
  s.rotor_failure_detect_delay_s =
      ve.getDouble("rotor_failure_detect_delay_s", flight::FlightParams::kRotorFailureDetectDelay);
  const std::string aero = ve.getEnum("aerodynamics", {"auto", "on", "off"});
  s.world.aero.enabled = aero == "on" || (aero == "auto" && !thesis_world);
  ve.record("aerodynamics", s.world.aero.enabled ? "on" : "off");
  s.world.aero.rotor_drag_coeff = ve.getDouble("rotor_drag_coeff", Range::closed(0, 1e-2));
  s.world.aero.thrust_coeff = ve.getDouble("thrust_coeff", Range::openClosed(0, 1e-3));
  s.world.aero.body_drag_coeff = ve.getVec3("body_drag_coeff", Range::closed(0, 10));
}

// wind: mean, gusts, turbulence, and how the target drifts in it.
void loadWind(const ConfigNode& wi, ScenarioParams& s) {
  s.wind.mean_mps = wi.getVec3("mean_mps", Range::closed(-50, 50));
  for (const ConfigNode& g : wi.getList("gusts")) {
    g.checkKeys({"start_s", "duration_s", "peak_mps"});
    s.wind.gusts.push_back({g.getDouble("start_s", Range::closed(0, 3600)),
                            g.getDouble("duration_s", Range::openClosed(0, 3600)),
                            g.getVec3("peak_mps", Range::closed(-50, 50))});
  }
  const ConfigNode tu = wi.child("turbulence");
  s.wind.turbulence.enabled = tu.getBool("enabled");
  s.wind.turbulence.sigma_mps = tu.getVec3("sigma_mps", Range::closed(0, 20));
  s.wind.turbulence.length_m = tu.getVec3("length_m", Range::openClosed(0, 5000));
  s.target_wind.drag_per_s = wi.getDouble("target_drag_per_s", Range::closed(0, 10));
  s.target_wind.hold_omega_rad_s = wi.getDouble("target_hold_omega_rad_s", Range::openClosed(0, 20));
  s.target_wind.hold_damping = wi.getDouble("target_hold_damping", Range::openClosed(0, 5));
}

// randomize: domain randomisation of the vehicle.
void loadRandomize(const ConfigNode& rz, ScenarioParams& s) {
  s.randomize.enabled = rz.getBool("enabled");
  s.randomize.mass_fraction = rz.getDouble("mass_fraction", Range::closed(0, 0.5));
  s.randomize.inertia_fraction = rz.getDouble("inertia_fraction", Range::closed(0, 0.5));
  s.randomize.thrust_coeff_fraction = rz.getDouble("thrust_coeff_fraction", Range::closed(0, 0.3));
  s.randomize.motor_tau_fraction = rz.getDouble("motor_tau_fraction", Range::closed(0, 0.9));
  s.randomize.camera_tilt_max_rad = rz.getDouble("camera_tilt_deg", Range::closed(0, 20)) * kDeg;
}

// odometry: white noise and random walks of the state estimate.
void loadOdometry(const ConfigNode& od, ScenarioParams& s) {
  auto& o = s.odometry;
  o.enabled = od.getBool("noise");
  o.position_std_m = od.getDouble("position_std_m", Range::closed(0, 10));
  o.velocity_std_mps = od.getDouble("velocity_std_mps", Range::closed(0, 10));
  o.attitude_std_rad = od.getDouble("attitude_std_deg", Range::closed(0, 45)) * kDeg;
  o.rate_std_radps = od.getDouble("rate_std_radps", Range::closed(0, 10));
  o.position_walk_m_per_sqrt_s = od.getDouble("position_walk_m_per_sqrt_s", Range::closed(0, 10));
  o.velocity_walk_mps_per_sqrt_s = od.getDouble("velocity_walk_mps_per_sqrt_s", Range::closed(0, 10));
  o.attitude_walk_rad_per_sqrt_s = od.getDouble("attitude_walk_deg_per_sqrt_s", Range::closed(0, 45)) * kDeg;
  o.rate_walk_radps_per_sqrt_s = od.getDouble("rate_walk_radps_per_sqrt_s", Range::closed(0, 10));
}

// scene: the model file and the terrain's height field.
void loadScene(const ConfigNode& scn, ScenarioParams& s) {
  s.world.scene = scn.getEnum("name", {"flat", "mountain"});
  s.world.model_file = scn.getString("model_file");
  const ConfigNode te = scn.child("terrain");
  auto& tr = s.world.terrain;
  tr.type = te.getEnum("type", {"hill", "ridge", "flat"});
  if (s.world.scene == "flat") tr.type = "flat";  // the flat scene has no height field
  te.record("type", tr.type);
  tr.peak_height_m = te.getDouble("peak_height_m", Range::closed(0, 500));
  tr.sigma_m = te.getDouble("sigma_m", Range{0.0, 1000.0, true, false});
  tr.center_x_m = te.getDouble("center_x_m", Range::closed(-1e4, 1e4));
  tr.center_y_m = te.getDouble("center_y_m", Range::closed(-1e4, 1e4));
  tr.half_size_m = te.getDouble("half_size_m", Range{0.0, 1e4, true, false});
  tr.grid_points = te.getInt("grid_points", Range::closed(3, 1001));
}

// sim: the physics step and the rates that must divide it.
void loadSim(const ConfigNode& si, ScenarioParams& s) {
  s.world.timestep_s = si.getDouble("timestep_s", kTimestep);
  try {
    flight::ticksPerSecond(s.world.timestep_s);
  } catch (const std::invalid_argument& e) {
    si.fail("timestep_s", e.what());
  }
  s.planner_rate_hz = si.getDouble("planner_rate_hz", kRate);
  s.log_rate_hz = si.getDouble("log_rate_hz", kRate);
  stepsPerPeriod(s.planner_rate_hz, s.world.timestep_s, si, "planner_rate_hz", si);
  stepsPerPeriod(s.log_rate_hz, s.world.timestep_s, si, "log_rate_hz", si);
}

// outcome: the catch rule (the world's `auto`) and the limits that end a flight.
void loadOutcome(const ConfigNode& oc, bool thesis_world, ScenarioParams& s) {
  const std::string rule = oc.getEnum("catch_rule", {"auto", "box", "net"});
  s.outcome.catch_rule = rule == "net" || (rule == "auto" && !thesis_world) ? flight::OutcomeParams::CatchRule::kNet
                                                                              : flight::OutcomeParams::CatchRule::kBox;
  s.outcome.capture_speed_max_mps = oc.getDouble("capture_speed_max_mps", Range::openClosed(0, 50));
  s.outcome.lost_after_s = oc.getDouble("lost_after_s", Range{0.0, 3600.0, true, false});
  s.outcome.catch_horizontal_m = oc.getDouble("catch_horizontal_m", Range{0.0, 10.0, true, false});
  s.outcome.catch_vertical_m = oc.getDouble("catch_vertical_m", Range{0.0, 10.0, true, false});
  s.outcome.max_distance_m = oc.getDouble("max_distance_m", Range{0.0, 1e6, true, false});
  s.outcome.max_speed_mps = oc.getDouble("max_speed_mps", Range{0.0, 1e4, true, false});
}

// planner: its parameters, with the Table 3.1 column following the configured
// target speed (SPEC; 0 for a stationary target) unless
// planner.target_speed_mps was set explicitly.
void loadPlanner(const ConfigNode& pl, ScenarioParams& s) {
  s.planner = loadPlannerParams(pl);
  s.catch_enabled = s.planner.catching_enabled;
  if (pl.fileOf("target_speed_mps") == "config/planner.yaml") {
    const sim::TargetPathParams& tp = s.target_path;
    s.planner.target_speed_mps = tp.kind == sim::PathKind::kStationary ? 0.0 : tp.speed_mps;
    pl.record("target_speed_mps", s.planner.target_speed_mps);
  }
}

}  // namespace

namespace {

/// Every section into `s`, from s.config (a fresh resolved record, filled by the reads).
void loadSections(ScenarioParams& s) {
  const ConfigNode root = s.config.root();
  loadRun(root.child("scenario"), s);
  const ConfigNode pi = root.child("pilot");
  s.pilot = loadPilotParams(pi);
  loadCarrier(root.child("carrier"), pi, s);
  loadPadAndMission(root.child("pad"), root.child("mission"), s);
  // The one world switch: every `auto` of the world (drag, the catch rule,
  // border blobs) follows it, never the pilot or its planner profile.
  const bool thesis_world = root.child("world").getEnum("profile", {"field", "thesis"}) == "thesis";
  loadVehicle(root.child("vehicle"), thesis_world, s);
  loadWind(root.child("wind"), s);
  loadDecoys(root.child("decoys"), s.decoys);
  s.cue = loadCue(root.child("cue"));
  loadRandomize(root.child("randomize"), s);
  loadOdometry(root.child("odometry"), s);
  loadTarget(root.child("target"), s);
  loadNetPhysics(root, s);
  loadScene(root.child("scene"), s);
  const ConfigNode si = root.child("sim");
  loadSim(si, s);
  loadOutcome(root.child("outcome"), thesis_world, s);
  s.controller = loadControllerParams(root.child("controller"));
  stepsPerPeriod(s.controller.rate_hz, s.world.timestep_s, root.child("controller"), "rate_hz", si);
  loadPlanner(root.child("planner"), s);
  s.perception = loadPerception(root, thesis_world);
  loadEstimator(root.child("estimator"), s.estimator);
  s.estimator_always = root.child("estimator").getEnum("run", {"auto", "always"}) == "always";
  s.estimator_oracle = root.child("estimator").getBool("oracle");
  recordPilotChoices(s, root);
}

}  // namespace

ScenarioParams loadScenario(const Config& config) {
  ScenarioParams s;
  s.config = config.clone();
  loadSections(s);
  return s;
}

ScenarioParams loadScenario(Config&& config) {
  ScenarioParams s;
  s.config = std::move(config).withFreshRecord();
  loadSections(s);
  return s;
}

ScenarioParams loadScenario(const std::string& file, const std::vector<std::string>& sets) {
  Config c = Config::defaults();
  if (!file.empty()) c.overlayFile(file);
  for (const auto& a : sets) c.overlaySet(a);
  return loadScenario(std::move(c));
}

}  // namespace rmpcatch::config
