#include "rmpcatch/flight/flight.hpp"

#include "rmpcatch/flight/feasibility.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/seed_streams.hpp"
#include "rmpcatch/estimation/chi_square.hpp"
#include "rmpcatch/estimation/measurement.hpp"
#include "rmpcatch/flight/feasibility.hpp"
#include "rmpcatch/perception/noise.hpp"

namespace rmpcatch::flight {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kFollowed: return "followed";
    case Outcome::kCaught: return "caught";
    case Outcome::kLost: return "lost";
    case Outcome::kCrashed: return "crashed";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kDiverged: return "diverged";
    case Outcome::kError: return "error";
    case Outcome::kCollision: return "collision";
    case Outcome::kEscaped: return "escaped";
  }
  return "?";
}

FlightResources::FlightResources() = default;
FlightResources::~FlightResources() = default;

void CallbackObserver::onTick(const Flight& flight) {
  if (flight.tick() % period_ == 0) on_tick_(flight);
}

// The camera as a sensor in the loop: frames on the camera clock, the SPEC
// noise on whatever the detector saw, and delivery after the latency in ticks.
struct CameraPipeline {
  CameraPipeline(const PerceptionParams& p, double dt, std::uint64_t seed)
      : clock(p.timing.rate_hz, dt),
        latency_ticks(delayTicks(p.timing.latency_s, dt)),
        noise(p.noise, CameraModel(p.intrinsics), streamSeed(seed, SeedStream::kCameraNoise)),
        dropouts(p.dropouts, streamSeed(seed, SeedStream::kDropouts)) {}
  struct Pending {
    std::uint64_t deliver_tick;
    Detection det;
    CarrierState pose;  ///< the carrier (= camera) at the frame time, for the estimator
  };
  EventClock clock;
  std::uint64_t latency_ticks;
  perception::GaussMarkovNoise noise;
  perception::Dropouts dropouts;
  std::deque<Pending> queue;
  long frames = 0;
};

namespace {

Vec3 targetStart(const FlightParams& s, std::uint64_t seed) {
  if (s.target_start == FlightParams::TargetStart::kAbsolute) return s.target_position;
  Rng rng(streamSeed(seed, SeedStream::kTargetStart));
  const double d = rng.uniform(s.target_distance_min_m, s.target_distance_max_m);
  const double angle = rng.uniform(0.0, 2.0 * M_PI);
  return sim::relativeStart(s.carrier_start, s.carrier_yaw_rad, d, s.target_pixel_error_px, angle,
                            s.perception.intrinsics);
}

std::unique_ptr<render::Detector> makeDetector(const PerceptionParams& p, render::Renderer* renderer) {
  if (p.detector == PerceptionParams::Detector::kAnalytic) {
    return std::make_unique<render::AnalyticWorldDetector>(p.intrinsics, p.analytic);
  }
  return std::make_unique<render::RenderedDetector>(*renderer, p.rendered);
}

}  // namespace

Flight::Flight(const FlightParams& params, FlightResources* resources)
    : params_(params), res_(resources ? resources : &local_resources_) {
  pilot_ = makePilot(params_);
  init();
}

Flight::Flight(const FlightParams& params, std::unique_ptr<Pilot> pilot, FlightResources* resources)
    : params_(params), res_(resources ? resources : &local_resources_), pilot_(std::move(pilot)) {
  if (!pilot_) throw std::invalid_argument("flight: no pilot");
  init();
}

void Flight::init() {
  dt_ = params_.world.timestep_s;
  n_ticks_ = static_cast<std::uint64_t>(std::llround(params_.duration_s / dt_));
  ctrl_ticks_ = periodTicks(params_.controller.rate_hz, dt_, "controller.rate_hz");
  pilot_ticks_ = periodTicks(params_.planner_rate_hz, dt_, "sim.planner_rate_hz");
  log_ticks_ = periodTicks(params_.log_rate_hz, dt_, "sim.log_rate_hz");

  camera_on_ = pilot_->usesCamera();
  rates_ = pilot_->fliesRates();
  // The net rule is an interception rule: pilots without the camera (hover,
  // waypoints) fly past an intangible target, as under the box rule.
  net_rule_ = params_.outcome.catch_rule == OutcomeParams::CatchRule::kNet && camera_on_;
  params_.world.target_collision = net_rule_;  // contacts decide `collision`
  params_.world.decoys = params_.decoys.count;
  world_ = std::make_unique<sim::World>(params_.world, res_->scenes);
  if (net_rule_ && !world_->net().present) {
    throw ParamError("outcome.catch_rule", "net needs a carrier model with a net ring (geoms named net_rim*); use box");
  }
  catch_rule_ = params_.catch_enabled && camera_on_;
  {
    // The collective limits must bracket the weight of the model's airframe.
    const VehicleParams& v = world_->vehicle();
    const double capacity_n = static_cast<double>(v.rotors.size()) * v.rotor_thrust_max_n;
    const double weight_fraction = v.mass_kg * v.gravity_mps2 / capacity_n;
    const control::ControllerParams& c = params_.controller;
    if (!(c.thrust_max_fraction > weight_fraction)) {
      throw ParamError("controller.thrust.max_fraction",
                       "must be above the hover fraction " + std::to_string(weight_fraction) + " of this airframe (" +
                           std::to_string(v.mass_kg) + " kg, " + std::to_string(capacity_n) + " N), got " +
                           std::to_string(c.thrust_max_fraction));
    }
    if (!(c.thrust_min_fraction < weight_fraction)) {
      throw ParamError("controller.thrust.min_fraction",
                       "must be below the hover fraction " + std::to_string(weight_fraction) + " of this airframe, got " +
                           std::to_string(c.thrust_min_fraction));
    }
  }
  controller_ = std::make_unique<control::TrackingController>(params_.controller, world_->vehicle());
  {
    using Raise = control::ControllerParams::CollectiveRaise;
    const Raise raise = params_.controller.collective_raise;
    controller_->setCollectiveRaise(raise == Raise::kAuto ? !pilot_->forbidsCollectiveRaise() : raise == Raise::kAllow);
  }
  envelope_ = control::envelopeOf(world_->vehicle(), controller_->thrustLimits());
  nominal_envelope_ = envelope_;
  scheduleRotorFailures();
  if (camera_on_) {
    const bool rendered = params_.perception.detector == PerceptionParams::Detector::kRendered;
    detector_ = makeDetector(params_.perception, rendered ? &renderer() : nullptr);
    detector_->setExposure(params_.perception.exposure);
    const RandomizeParams& rz = params_.randomize;
    if (rz.enabled && rz.camera_tilt_max_rad > 0.0 && !detector_->supportsMount()) {
      throw ParamError("randomize.camera_tilt_deg", std::string("must be 0 with detector.kind ") + detector_->kind() +
                                                        " (it cannot tilt its camera)");
    }
  }
  plan_.points.reserve(static_cast<std::size_t>(std::max(params_.planner.num_points, 1)));
}

// Failures on the flight's clock: applied on the first tick at or after at_s,
// detected rotor_failure_detect_delay_s later (delayTicks rounds both up). Each
// rotor set the controller will be told of is checked here, so that a failure
// the allocation cannot fly is a parameter error, not an exception mid-flight.
void Flight::scheduleRotorFailures() {
  rotor_failures_.clear();
  auto inRange = [](const char* key, const char* field, double value, const Range& range) {
    if (!range.contains(value)) {
      throw ParamError(key, std::string(field) + "must be in " + range.str() + ", got " + std::to_string(value));
    }
  };
  inRange("vehicle.rotor_failure_detect_delay_s", "", params_.rotor_failure_detect_delay_s,
          FlightParams::kRotorFailureDetectDelay);
  const std::uint64_t delay = delayTicks(params_.rotor_failure_detect_delay_s, dt_);
  for (const sim::RotorFailure& f : params_.rotor_failures) {
    inRange("vehicle.rotor_failures", "rotor ", f.rotor, sim::limits::kRotorIndex);
    inRange("vehicle.rotor_failures", "at_s ", f.at_s, sim::limits::kRotorFailureAt);
    inRange("vehicle.rotor_failures", "efficiency ", f.efficiency, sim::limits::kRotorEfficiency);
    ScheduledRotorFailure s;
    s.failure = f;
    s.tick = delayTicks(f.at_s, dt_);
    s.detected_tick = s.tick + delay;
    s.at_s = static_cast<double>(s.tick) * dt_;
    s.detected_s = static_cast<double>(s.detected_tick) * dt_;
    rotor_failures_.push_back(s);
  }
  // Same tick: the later entry wins (stable sort keeps the configured order).
  std::stable_sort(rotor_failures_.begin(), rotor_failures_.end(),
                   [](const ScheduledRotorFailure& a, const ScheduledRotorFailure& b) { return a.tick < b.tick; });
  control::RotorAllocator check(world_->vehicle());
  control::RotorVector e = control::RotorVector::Ones();
  for (const ScheduledRotorFailure& s : rotor_failures_) {
    e(s.failure.rotor) = s.failure.efficiency;
    try {
      check.setRotorEfficiency(e);
    } catch (const std::invalid_argument& err) {
      throw ParamError("vehicle.rotor_failures", std::string("must leave a rotor set the controller can fly (one rotor, "
                                                             "or two opposite ones): ") + err.what());
    }
  }
}

void Flight::rotorFailureTick(std::uint64_t k) {
  while (next_failure_applied_ < rotor_failures_.size() && rotor_failures_[next_failure_applied_].tick <= k) {
    const sim::RotorFailure& f = rotor_failures_[next_failure_applied_++].failure;
    world_->setRotorEfficiency(f.rotor, f.efficiency);
  }
  // Detection ticks are in the same order as the failure ticks (one delay for all).
  bool told = false;
  while (next_failure_detected_ < rotor_failures_.size() &&
         rotor_failures_[next_failure_detected_].detected_tick <= k) {
    const sim::RotorFailure& f = rotor_failures_[next_failure_detected_++].failure;
    known_efficiency_(f.rotor) = f.efficiency;
    told = true;
  }
  if (!told) return;
  controller_->setRotorEfficiency(known_efficiency_);
  envelope_ = control::envelopeOf(world_->vehicle(), controller_->thrustLimits());
  pilot_->onEnvelopeChange(envelope_);
}

Flight::~Flight() = default;

void Flight::attach(FlightObserver& observer) { observers_.push_back(&observer); }

void Flight::detach(FlightObserver& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
}

render::Renderer& Flight::renderer() {
  const mjModel* m = world_->renderModel();  // pictures come from the full model
  if (!res_->renderer) res_->renderer = std::make_unique<render::Renderer>(m);
  else if (res_->renderer->model() != m) res_->renderer->bind(m);
  return *res_->renderer;
}

estimation::TargetTrack Flight::estimate(double t_s, bool mean_only) const {
  if (!estimator_) {
    estimation::TargetTrack none;
    none.t_s = t_s;
    return none;
  }
  const estimation::TargetTrack tr = mean_only ? estimator_->trackMean(t_s) : estimator_->track(t_s);
  return !tr.valid() && designationFresh(t_s) ? designationTrack(t_s) : tr;
}

estimation::TargetTrack Flight::targetTrack(double t_s) const { return estimate(t_s, false); }

estimation::TargetTrack Flight::targetTrackMean(double t_s) const { return estimate(t_s, true); }

long Flight::cameraFrames() const { return camera_ ? camera_->frames : 0; }

const char* Flight::detectorName() const { return camera_on_ ? params_.perception.detectorName() : "none"; }

double Flight::timeToCatch_s() const {
  return outcome_ == Outcome::kCaught ? sim_time_s_ : std::numeric_limits<double>::quiet_NaN();
}

namespace {
RandomDraw drawRandomization(const RandomizeParams& r, std::uint64_t seed) {
  RandomDraw d;
  if (!r.enabled) return d;
  Rng rng(streamSeed(seed, SeedStream::kRandomize));
  auto around1 = [&](double f) { return rng.uniform(1.0 - f, 1.0 + f); };
  d.physics.mass_scale = around1(r.mass_fraction);
  for (int i = 0; i < 3; ++i) d.physics.inertia_scale[i] = around1(r.inertia_fraction);
  for (double& t : d.physics.thrust_scale) t = around1(r.thrust_coeff_fraction);
  d.physics.motor_tau_scale = around1(r.motor_tau_fraction);
  d.camera_tilt_rad = rng.uniform(0.0, r.camera_tilt_max_rad);
  d.camera_tilt_azimuth_rad = rng.uniform(0.0, 2.0 * M_PI);
  return d;
}
}  // namespace

void Flight::reset(std::uint64_t seed) {
  seed_ = seed;
  draw_ = drawRandomization(params_.randomize, seed);
  world_->setVariation(draw_.physics);
  if (detector_ && detector_->supportsMount()) detector_->setMount(draw_.cameraMount());
  const Vec3 target0 = targetStart(params_, seed);
  world_->reset(params_.carrier_start, params_.carrier_yaw_rad, target0);
  world_->setHoverThrust();  // the carrier starts hovering (SPEC)
  target_ = std::make_unique<sim::TargetPath>(params_.target_path, target0, streamSeed(seed, SeedStream::kTargetPath),
                                              [w = world_.get()](double x, double y) { return w->terrainHeight(x, y); });
  if (target_->hasAttitude()) world_->setTargetOrientation(target_->attitude());
  if (params_.wind.enabled()) {
    wind_ = std::make_unique<sim::WindField>(params_.wind, streamSeed(seed, SeedStream::kWind), dt_);
    drift_ = std::make_unique<sim::TargetDrift>(params_.target_wind);
  } else {
    wind_.reset();
    drift_.reset();
  }
  world_->setWind(wind());
  decoy_paths_.clear();
  decoy_frames_ = 0;
  if (params_.decoys.count > 0) {
    Rng rng(streamSeed(seed, SeedStream::kDecoys));
    for (int i = 0; i < params_.decoys.count; ++i) {
      sim::TargetPathParams dp = params_.target_path;
      dp.max_accel_mps2 = 0.0;  // decoys keep their kinematic paths
      switch (sim::decoyKind(i)) {
        case sim::DecoyKind::kBird: dp.kind = "random", dp.speed_mps = 5.0, dp.random_dphi_rad = 4.0 * M_PI / 180.0; break;
        case sim::DecoyKind::kDrone: dp.kind = "linear", dp.speed_mps = 2.0; break;
        case sim::DecoyKind::kBalloon: dp.kind = "stationary", dp.speed_mps = 0.0; break;
      }
      const double r = rng.uniform(params_.decoys.distance_min_m, params_.decoys.distance_max_m);
      const double az = rng.uniform(0.0, 2.0 * M_PI), el = rng.uniform(-0.5, 0.5);
      const Vec3 start = target0 + r * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      decoy_paths_.push_back(std::make_unique<sim::TargetPath>(
          dp, start, deriveSeed(streamSeed(seed, SeedStream::kDecoys), static_cast<std::uint64_t>(i) + 1),
          [w = world_.get()](double x, double y) { return w->terrainHeight(x, y); }));
      world_->setDecoyPosition(i, start);
    }
  }
  reacquisitions_ = 0;
  designation_rng_.reset();
  designation_.reset();
  if (params_.decoys.count > 0 && params_.decoys.designation_std_m > 0.0) {
    designation_rng_ = std::make_unique<Rng>(streamSeed(seed, SeedStream::kDesignation));
    estimation::DesignationTrackParams dp;
    dp.position_std_m = params_.decoys.designation_std_m;
    dp.initial_speed_std_mps = params_.decoys.designation_speed_std_mps;
    dp.accel_std_mps2 = params_.decoys.designation_accel_std_mps2;
    designation_ = std::make_unique<estimation::DesignationTrack>(dp);
    designation_period_ticks_ =
        params_.decoys.designation_period_s > 0.0
            ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(params_.decoys.designation_period_s / dt_)))
            : 0;
    designation_next_tick_ = 0;
  }
  capture_ = CaptureEvent{};
  have_prev_rel_ = false;
  controller_->reset();
  if (!rotor_failures_.empty()) {  // every rotor whole again (the world's reset did the same)
    known_efficiency_.setOnes();
    controller_->setRotorEfficiency(known_efficiency_);
    envelope_ = nominal_envelope_;
  }
  next_failure_applied_ = next_failure_detected_ = 0;
  // Until the pilot's first trajectory: hold the start.
  controller_->setTrajectory(holdTrajectory(params_.carrier_start, params_.carrier_yaw_rad));
  camera_ = camera_on_ ? std::make_unique<CameraPipeline>(params_.perception, dt_, seed) : nullptr;
  estimator_.reset();
  if (camera_on_ && (params_.estimator_always || pilot_->readsTargetEstimate() || params_.decoys.count > 0)) {
    // The estimator's noise model is the perception noise of this flight (derived
    // once, here); intrinsics are the nominal camera the detections are in.
    estimation::EstimatorParams ep = params_.estimator;
    // With the noise off the estimator keeps its SPEC model (conservative).
    const perception::NoiseParams& np = params_.perception.noise;
    if (np.enabled) {
      ep.noise.std_px = np.std_px;
      ep.noise.size_error_px = np.size_error_px;
      ep.noise.target_size_m = np.target_size_m;
      ep.noise.correlation_time_s = np.correlation_time_s;
    }
    if (params_.odometry.enabled) {  // the carrier's pose is known only as well as its odometry
      ep.noise.pose_position_std_m = params_.odometry.position_std_m;
      ep.noise.pose_attitude_std_rad = params_.odometry.attitude_std_rad;
    }
    estimator_ = std::make_unique<estimation::TargetEstimator>(ep, params_.perception.intrinsics);
  }
  pilot_track_ = estimation::TargetTrack{};
  // A rate pilot that gives no set point at its first call hovers level.
  rate_cmd_ = control::RateThrustCommand{};
  rate_cmd_.collective_thrust_n = world_->vehicle().mass_kg * world_->vehicle().gravity_mps2;

  PilotSetup setup;
  setup.t_s = 0.0;
  setup.start = world_->carrierState();
  setup.camera = params_.perception.intrinsics;
  setup.envelope = envelope_;
  setup.capture_height_m = net_rule_ ? world_->net().height_m : params_.outcome.catch_vertical_m;
  setup.terrain = [w = world_.get()](double x, double y) { return w->terrainHeight(x, y); };
  pilot_->reset(setup);
  feasibility_known_ = catch_rule_;
  if (catch_rule_) {
    planner::CaptureSet cap;
    if (net_rule_) {
      cap = {world_->net().radius_m, {world_->net().height_m, world_->net().height_m},
             params_.outcome.capture_speed_max_mps, true};
    } else {
      cap = {params_.outcome.catch_horizontal_m, {-params_.outcome.catch_vertical_m, params_.outcome.catch_vertical_m},
             std::numeric_limits<double>::infinity(), false};
    }
    const planner::PointMassLimits limits = planner::limitsOf(
        envelope_, boundTopSpeed_mps(params_, world_->vehicle(), envelope_), std::numeric_limits<double>::infinity());
    feasibility_ = flightFeasibility(params_, target0, seed, setup.terrain, limits, cap);
  }

  tick_ = 0;
  physics_steps_ = 0;
  sim_time_s_ = 0.0;
  outcome_ = Outcome::kRunning;
  error_.clear();
  odometry_ = params_.odometry.enabled
                  ? std::make_unique<perception::OdometryNoise>(params_.odometry, streamSeed(seed, SeedStream::kOdometry))
                  : nullptr;
  truth_ = world_->carrierState();
  state_ = odometry_ ? odometry_->measure(truth_, 0.0) : truth_;
  last_frame_ = Detection{};
  last_delivered_ = Detection{};
  have_fresh_ = false;
  last_valid_t_s_ = 0.0;
  started_ = true;
  for (FlightObserver* o : observers_) o->onStart(*this);
}

void Flight::cameraTick(std::uint64_t k, double t) {
  CameraPipeline& cam = *camera_;
  if (cam.clock.due(k)) {
    if (params_.perception.exposure.enabled()) {  // the blur needs the targets' motion
      decoy_velocities_.resize(decoy_paths_.size());
      for (std::size_t i = 0; i < decoy_paths_.size(); ++i) decoy_velocities_[i] = decoy_paths_[i]->velocity();
      detector_->setSceneMotion(targetVelocity(), decoy_velocities_);
    }
    const Detection raw = decoy_paths_.empty() ? detector_->detect(*world_, t) : associate(t);
    last_frame_ = cam.noise.apply(raw);
    if (cam.dropouts.drop()) last_frame_.valid = false;  // lost: as a frame without the target
    cam.queue.push_back({k + cam.latency_ticks, last_frame_, state_});
    ++cam.frames;
    cam.clock.fired(k);
    for (FlightObserver* o : observers_) o->onCameraFrame(*this, raw, last_frame_);
  }
  // Of everything delivered by now, the pilot sees the newest.
  while (!cam.queue.empty() && cam.queue.front().deliver_tick <= k) {
    fresh_ = cam.queue.front().det;
    last_delivered_ = fresh_;
    have_fresh_ = true;
    if (fresh_.valid) {
      last_valid_t_s_ = t;
      // Every delivered detection, at its frame time (the latency is in t - t_s).
      if (estimator_) estimator_->update(fresh_, cam.queue.front().pose);
    }
    cam.queue.pop_front();
  }
}

bool Flight::step() {
  if (!started_) reset();
  if (ended()) return false;
  const std::uint64_t k = tick_;
  if (k >= n_ticks_) {
    finish();
    return false;
  }
  const double t = static_cast<double>(k) * dt_;
  truth_ = world_->carrierState();
  state_ = odometry_ ? odometry_->measure(truth_, dt_) : truth_;
  if (next_failure_detected_ < rotor_failures_.size()) rotorFailureTick(k);

  if (camera_on_) {
    if (designation_) designationTick(k, t);
    cameraTick(k, t);
    if (t - last_valid_t_s_ >= params_.outcome.lost_after_s && !designationFresh(t)) {
      endWith(Outcome::kLost, t);
      return false;
    }
  }

  if (k % pilot_ticks_ == 0) {
    PilotInput in;
    in.t_s = t;
    in.carrier = &state_;
    in.detection = camera_on_ && have_fresh_ ? &fresh_ : nullptr;
    in.clearance_below_m = world_->groundClearance();
    if (estimator_) {
      pilot_track_ = targetTrack(t);
      in.target = pilot_track_.status != estimation::TrackStatus::kNone ? &pilot_track_ : nullptr;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bool planned = rates_ ? pilot_->command(in, rate_cmd_) : pilot_->plan(in, plan_);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    have_fresh_ = false;
    const bool new_trajectory = planned && !rates_;
    if (new_trajectory) controller_->setTrajectory(plan_);
    PilotCall call;
    call.t_s = t;
    call.new_trajectory = new_trajectory;
    call.trajectory = &controller_->trajectory();
    call.wall_us = us;
    for (FlightObserver* o : observers_) o->onPilotCall(*this, call);
  }

  if (k % ctrl_ticks_ == 0) {
    const control::ControlOutput& u = rates_ ? controller_->updateRates(state_, rate_cmd_) : controller_->update(state_, t);
    const bool motors_off = params_.motors_off_at_s >= 0.0 && t >= params_.motors_off_at_s;
    sim::RotorArray cmd;
    for (int i = 0; i < sim::kNumRotors; ++i) cmd[i] = motors_off ? 0.0 : u.rotor_thrust_n[i];
    world_->setRotorCommands(cmd);
    for (FlightObserver* o : observers_) o->onControl(*this, u);
  }

  for (FlightObserver* o : observers_) o->onTick(*this);

  try {
    world_->step();
  } catch (const sim::SimulationError& e) {
    // The world is unusable until reset: the flight ends in error, and the
    // caller gets the exception (campaigns record it as an error row).
    error_ = e.what();
    endWith(Outcome::kError, time_s());
    throw;
  }
  target_->advance(dt_);
  if (wind_) {
    drift_->advance(wind_->velocity(), dt_);  // the wind of the step just flown
    wind_->advance();
    world_->setWind(wind_->velocity());
    world_->setTargetPosition(target_->position() + drift_->offset());
  } else {
    world_->setTargetPosition(target_->position());
  }
  if (target_->hasAttitude()) world_->setTargetOrientation(target_->attitude());
  for (std::size_t i = 0; i < decoy_paths_.size(); ++i) {
    decoy_paths_[i]->advance(dt_);
    world_->setDecoyPosition(static_cast<int>(i), decoy_paths_[i]->position());
  }
  physics_steps_ = k + 1;
  sim_time_s_ = static_cast<double>(k + 1) * dt_;
  tick_ = k + 1;

  const CarrierState after = world_->carrierState();
  if (world_->diverged() || after.p_world.norm() > params_.outcome.max_distance_m ||
      after.v_world.norm() > params_.outcome.max_speed_mps) {
    endWith(Outcome::kDiverged, sim_time_s_);
  } else if (world_->carrierTouchesTerrain()) {
    endWith(Outcome::kCrashed, sim_time_s_);
  } else if (net_rule_) {
    netRule(after);
  } else if (catch_rule_) {
    const Vec3 d = world_->targetPosition() - after.p_world;
    if (d.head<2>().norm() < params_.outcome.catch_horizontal_m && std::fabs(d.z()) < params_.outcome.catch_vertical_m) {
      endWith(Outcome::kCaught, sim_time_s_);
    }
  }
  if (!ended() && target_->ended()) endWith(catch_rule_ ? Outcome::kEscaped : Outcome::kFollowed, sim_time_s_);
  if (!ended() && tick_ >= n_ticks_) finish();
  return !ended();
}

// A designation report at most outcome.lost_after_s old: the target is not
// lost (docs/DYNAMICS.md), and pilots fly on the designation track while the
// camera has no valid track.
bool Flight::designationFresh(double t) const {
  return designation_ && designation_->initialised() && t - designation_->lastReport_s() <= params_.outcome.lost_after_s;
}

// The designation track as a target estimate (no acceleration).
estimation::TargetTrack Flight::designationTrack(double t) const {
  estimation::TargetTrack out;
  out.t_s = t;
  out.status = estimation::TrackStatus::kTracking;
  out.p_world = designation_->position(t);
  out.v_world = designation_->velocity();
  double pp, pv, vv;
  designation_->covariance(t, pp, pv, vv);
  out.covariance.topLeftCorner<3, 3>() = pp * Mat3::Identity();
  out.covariance.block<3, 3>(0, 3) = out.covariance.block<3, 3>(3, 0) = pv * Mat3::Identity();
  out.covariance.block<3, 3>(3, 3) = vv * Mat3::Identity();
  out.time_since_update_s = t - designation_->lastReport_s();
  out.position_std_m = std::sqrt(pp);
  return out;
}

// A designation report due at tick k: the target's true position plus noise,
// into the designation track. A valid camera track that disagrees with the
// designation track (squared Mahalanobis distance, both position covariances,
// beyond the 99.9 % chi-square quantile of 3 dof) was taken from a decoy: it is
// dropped, and the next frames are matched to the designation track.
void Flight::designationTick(std::uint64_t k, double t) {
  if (!designation_ || k < designation_next_tick_) return;
  designation_next_tick_ =
      designation_period_ticks_ == 0 ? std::numeric_limits<std::uint64_t>::max() : k + designation_period_ticks_;
  const double sd = params_.decoys.designation_std_m;
  const bool first = !designation_->initialised();
  const double nx = designation_rng_->normal(), ny = designation_rng_->normal(), nz = designation_rng_->normal();
  designation_->update(t, world_->targetPosition() + sd * Vec3(nx, ny, nz));
  if (first || !estimator_) return;
  const estimation::TargetTrack tr = estimator_->track(t);
  if (!tr.valid()) return;
  static const double kGate = estimation::chiSquareQuantile(0.999, 3.0);
  if (designation_->distance2(t, tr.p_world, tr.covariance.topLeftCorner<3, 3>()) > kGate) {
    estimator_->reset();
    ++reacquisitions_;
  }
}

// Decoys in view: of the valid candidates, the one nearest the track's
// prediction (Mahalanobis, with the sensor noise at the candidate). Without a
// valid camera track: with a designation (decoys.designation_std_m), the one
// nearest the designation track's prediction, if inside its gate; without one,
// the one that looks closest (smallest size-based range). The target's own
// detection is candidates_[0].
Detection Flight::associate(double t) {
  detector_->detectCandidates(*world_, t, candidates_);
  const estimation::TargetTrack tr = estimator_ ? estimator_->track(t) : estimation::TargetTrack{};
  // The noise model the flight's estimator runs on (perception noise, pose noise).
  const estimation::SensorNoiseModel& noise = estimator_ ? estimator_->params().noise : params_.estimator.noise;
  const bool designated = designation_ != nullptr;
  Vec3 prior_p = tr.p_world;
  Mat3 prior_P = tr.covariance.topLeftCorner<3, 3>();
  if (designated && !tr.valid()) {
    prior_p = designation_->position(t);
    prior_P = designation_->positionCovariance(t);
  }
  const bool use_prior = tr.valid() || designated;
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Detection& c = candidates_[i];
    if (!c.valid) continue;
    const double score = use_prior ? estimation::associationDistance2(prior_p, prior_P, c, state_,
                                                                      params_.perception.intrinsics, noise)
                                   : c.d_m;
    if (score < best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  // Matched to the designation: only inside its gate (with a valid camera
  // track, the estimator's own gate decides).
  static const double kGate = estimation::chiSquareQuantile(0.999, 3.0);
  if (designated && !tr.valid() && best >= 0 && best_score > kGate) best = -1;
  if (best > 0) ++decoy_frames_;
  if (best >= 0) return candidates_[static_cast<std::size_t>(best)];
  Detection none = candidates_.front();
  none.valid = false;
  return none;
}

Vec3 Flight::targetVelocity() const {
  return drift_ ? Vec3(target_->velocity() + drift_->velocity()) : target_->velocity();
}

// The net rule, on the state after a physics step: a contact of the target with
// the carrier's body is a collision; the target's centre passing down through
// the ring plane inside the ring is a capture, if slow enough (else a collision).
void Flight::netRule(const CarrierState& after) {
  const Mat3 R = after.q_world_body.toRotationMatrix();
  const Vec3 rel = R.transpose() * (world_->targetPosition() - after.p_world);
  const Vec3 v_rel = targetVelocity() - after.v_world;
  const sim::NetRing& net = world_->net();
  auto record = [&](const Vec3& point, bool contact) {
    capture_.happened = true;
    capture_.t_s = sim_time_s_;
    capture_.point_body = point;
    capture_.miss_m = point.head<2>().norm();
    capture_.relative_velocity_world = v_rel;
    capture_.contact = contact;
  };
  if (world_->carrierTouchesTarget()) {
    record(rel, true);
    endWith(Outcome::kCollision, sim_time_s_);
    return;
  }
  if (catch_rule_ && have_prev_rel_ && prev_rel_body_.z() >= net.height_m && rel.z() < net.height_m) {
    const double s = (prev_rel_body_.z() - net.height_m) / (prev_rel_body_.z() - rel.z());
    const Vec3 cross = prev_rel_body_ + s * (rel - prev_rel_body_);
    if (cross.head<2>().norm() < net.radius_m) {
      record(cross, false);
      endWith(v_rel.norm() <= params_.outcome.capture_speed_max_mps ? Outcome::kCaught : Outcome::kCollision,
              sim_time_s_);
      return;
    }
  }
  prev_rel_body_ = rel;
  have_prev_rel_ = true;
}

void Flight::run() {
  if (!started_) reset();
  while (step()) {
  }
}

void Flight::finish() { endWith(catch_rule_ ? Outcome::kTimeout : Outcome::kFollowed, sim_time_s_); }

void Flight::endWith(Outcome o, double sim_time_s) {
  outcome_ = o;
  sim_time_s_ = sim_time_s;
  for (FlightObserver* obs : observers_) obs->onEnd(*this);
}

}  // namespace rmpcatch::flight
