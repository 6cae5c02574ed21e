#include "rmpcatch/flight/flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rmpcatch/common/seed_streams.hpp"
#include "rmpcatch/flight/feasibility.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

void CallbackObserver::onTick(const Flight& flight) {
  if (flight.tick() % period_ == 0) on_tick_(flight);
}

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
  net_physics_ = params_.world.net_physics.enabled;
  if (net_physics_ && !net_rule_) {
    throw ParamError("net.physics", "needs the net catch rule (outcome.catch_rule: net) and a pilot that uses the camera");
  }
  if (net_physics_ && !(params_.world.net_physics.target_thrust_max_n >
                        params_.world.net_physics.target_mass_kg * 9.81)) {
    throw ParamError("target.thrust_max_n", "must exceed the target's weight (target.mass_kg x 9.81 N)");
  }
  if (params_.perception.gimbal.enabled && camera_on_ && !pilot_->readsTargetEstimate()) {
    throw ParamError("camera.gimbal.enabled", "must be false with pilot.kind " + pilot_->kind() +
                                                  " (it flies on the camera's pixels in the body frame)");
  }
  // Contacts decide `collision`: the mocap target's disc, or under net physics the target body's box.
  params_.world.target_collision = net_rule_ && !net_physics_;
  const sim::TargetSceneParams scene = targetSceneParams(params_);
  params_.world.decoys = scene.decoyLooks();
  prepareEngagement();  // flight_engagement.cpp: the pad in the world
  world_ = std::make_unique<sim::World>(params_.world, res_->scenes);
  if (net_rule_ && !world_->net().present) {
    throw ParamError("outcome.catch_rule", "net needs a carrier model with a net ring (geoms named net_rim*); use box");
  }
  scene_ = std::make_unique<sim::TargetScene>(scene, terrain());
  rules_ = std::make_unique<EndRules>(params_.outcome, params_.catch_enabled && camera_on_, net_rule_, net_physics_);
  // The designation of decoys.designation_* is the old cue, used only among
  // decoys; the cue sensor (cue.*) replaces it and designates without decoys.
  if (params_.decoys.designation_std_m > 0.0 && params_.decoys.count == 0) {
    throw ParamError("decoys.designation_std_m",
                     "is used only among decoys (decoys.count > 0); for a ground sensor's designation without decoys "
                     "set cue.enabled: true instead (docs/CONFIG.md \"cue\")");
  }
  if (params_.cue.enabled && params_.decoys.designation_std_m > 0.0) {
    throw ParamError("cue.enabled", "cannot be combined with decoys.designation_std_m > 0 (two designations); set "
                                    "decoys.designation_std_m: 0, the cue designates the target (docs/CONFIG.md \"cue\")");
  }
  feed_ = std::make_unique<estimation::TargetFeed>(targetFeedParams(params_, false, false));
  checkThrustLimits(params_.controller, world_->vehicle());
  controller_ = std::make_unique<control::TrackingController>(params_.controller, world_->vehicle());
  using Raise = control::ControllerParams::CollectiveRaise;
  const Raise raise = params_.controller.collective_raise;
  controller_->setCollectiveRaise(raise == Raise::kAuto ? !pilot_->forbidsCollectiveRaise() : raise == Raise::kAllow);
  envelope_ = control::envelopeOf(world_->vehicle(), controller_->thrustLimits());
  nominal_envelope_ = envelope_;
  initEngagement();  // the carrier's start on the pad, the top speed
  failures_ = RotorFailureSchedule(params_.rotor_failures, params_.rotor_failure_detect_delay_s, dt_, world_->vehicle());
  if (camera_on_) {
    const bool rendered = params_.perception.detector == PerceptionParams::Detector::kRendered;
    detector_ = makeDetector(params_.perception, params_.randomize, rendered ? &renderer() : nullptr);
  }
  plan_.points.reserve(static_cast<std::size_t>(std::max(params_.planner.num_points, 1)));
}

Flight::~Flight() = default;

void Flight::detach(FlightObserver& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
}

void Flight::reset(std::uint64_t seed) {
  seed_ = seed;
  draw_ = drawRandomization(params_.randomize, seed);
  world_->setVariation(draw_.physics);
  if (detector_ && detector_->supportsMount()) detector_->setMount(draw_.cameraMount());
  const Vec3 target0 = targetStart(params_, seed);
  world_->reset(params_.carrier_start, params_.carrier_yaw_rad, target0);
  if (engagement_) engagement_->reset(params_.carrier_yaw_rad);  // on the pad, motors idle
  else world_->setHoverThrust();  // the carrier starts hovering (SPEC)
  scene_->reset(target0, seed);
  scene_->place(*world_);
  if (net_physics_) world_->placeTargetBody(scene_->targetPosition(), scene_->targetVelocity());
  after_capture_ = false;
  wind_ = params_.wind.enabled() ? std::make_unique<sim::WindField>(params_.wind, streamSeed(seed, SeedStream::kWind), dt_)
                                 : nullptr;
  world_->setWind(wind());
  rules_->reset();
  controller_->reset();
  if (!failures_.failures().empty()) {  // every rotor whole again (the world's reset did the same)
    failures_.reset();
    controller_->setRotorEfficiency(failures_.knownEfficiency());
    envelope_ = nominal_envelope_;
  }
  // Until the pilot's first trajectory: hold the start.
  controller_->setTrajectory(holdTrajectory(params_.carrier_start, params_.carrier_yaw_rad));
  resetSensors(seed, target0);
  resetPilot(target0, seed);
  tick_ = physics_steps_ = 0;
  sim_time_s_ = 0.0;
  outcome_ = Outcome::kRunning;
  error_.clear();
  truth_ = world_->carrierState();
  odometry_->measure({0, 0.0, truth_, *world_, *scene_}, state_);
  last_frame_ = last_delivered_ = Detection{};
  have_fresh_ = false;
  fresh_mount_ = Quat::Identity();
  last_valid_t_s_ = 0.0;
  started_ = true;
  for (FlightObserver* o : observers_) o->onStart(*this);
}

// Each sensor from its own seed stream; the estimator runs when the pilot reads
// it, decoys need it (association, the designation's gate) or estimator.run says so.
void Flight::resetSensors(std::uint64_t seed, const Vec3& target0) {
  const bool decoys = params_.decoys.count > 0;
  const bool designation = camera_on_ && decoys && params_.decoys.designation_std_m > 0.0;
  const bool estimator = camera_on_ && (params_.estimator_always || pilot_->readsTargetEstimate() || decoys ||
                                        params_.perception.gimbal.enabled);  // a gimbal aims at the estimate
  estimation::TargetFeedParams fp = targetFeedParams(params_, estimator, designation);
  cue_ = camera_on_ && params_.cue.enabled ? std::make_unique<CueSensor>(params_.cue, dt_, seed, target0) : nullptr;
  if (cue_) {
    fp.cue = true;
    fp.cue_tracker = cueTrackerParams(params_.cue, cue_->handover());
    fp.cue_acquire_s = params_.cue.acquire_timeout_s;
  }
  feed_ = std::make_unique<estimation::TargetFeed>(fp);
  odometry_ = std::make_unique<OdometrySensor>(params_.odometry, dt_, seed);
  designation_ = designation ? std::make_unique<DesignationSensor>(params_.decoys, dt_, seed) : nullptr;
  camera_ = camera_on_ ? std::make_unique<CameraSensor>(params_.perception, dt_, seed, *detector_,
                                                        decoys ? feed_.get() : nullptr, draw_.cameraMount())
                       : nullptr;
}

void Flight::resetPilot(const Vec3& target0, std::uint64_t seed) {
  pilot_track_ = estimation::TargetTrack{};
  // A rate pilot that gives no set point at its first call hovers level.
  rate_cmd_ = control::RateThrustCommand{};
  rate_cmd_.collective_thrust_n = world_->vehicle().mass_kg * world_->vehicle().gravity_mps2;
  const PilotSetup setup = pilotSetup(0.0);
  pilot_->reset(setup);
  // The bound needs the target's future: none for a target that reacts to the carrier.
  feasibility_known_ = rules_->catching() && !scene_->reactive();
  if (!feasibility_known_) return;
  const planner::CaptureSet cap = captureSetOf(params_.outcome, net_rule_ ? &world_->net() : nullptr);
  const planner::PointMassLimits limits = planner::limitsOf(
      envelope_, boundTopSpeed_mps(params_, world_->vehicle(), envelope_), std::numeric_limits<double>::infinity());
  feasibility_ = flightFeasibility(params_, target0, seed, setup.terrain, limits, cap);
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
  SensorInput in{k, t, truth_, *world_, *scene_};
  odometry_->measure(in, state_);  // 0.
  in.odometry = &state_;
  Vec3 aim;
  if (params_.perception.gimbal.enabled && camera_on_ && gimbalAim(*feed_, t, aim)) in.aim_world = &aim;
  if (failures_.pending()) rotorFailureTick(k);
  if (camera_on_ && !sense(in)) return false;  // 1.
  if (k % pilot_ticks_ == 0 && !engagementSteers(t) && !after_capture_) pilotCall(t);  // 2. (none after the capture)
  if (k % ctrl_ticks_ == 0) controlCall(t);     // 3.
  for (FlightObserver* o : observers_) o->onTick(*this);  // 4.
  return physicsStep(k);                        // 5.
}

void Flight::rotorFailureTick(std::uint64_t k) {
  if (!failures_.tick(k, *world_)) return;
  controller_->setRotorEfficiency(failures_.knownEfficiency());
  envelope_ = control::envelopeOf(world_->vehicle(), controller_->thrustLimits());
  pilot_->onEnvelopeChange(envelope_);
}

// Step 1: designation or cue, camera frame, deliveries; false when the target is lost.
bool Flight::sense(const SensorInput& in) {
  DesignationReport report;
  if (designation_ && designation_->measure(in, report)) feed_->onDesignation(report.t_s, report.p_world);
  if (cue_ && cue_->measure(in, cue_scan_)) feed_->onCueScan(cue_scan_);
  CameraFrame frame;
  if (camera_->measure(in, frame)) {
    last_frame_ = frame.measured;
    for (FlightObserver* o : observers_) o->onCameraFrame(*this, frame.raw, frame.measured);
  }
  // Of everything delivered by now, the pilot sees the newest; the feed gets
  // every one at its frame time (the latency is in t - t_s).
  CameraSensor::Delivery d;
  while (camera_->deliver(in.tick, d)) {
    fresh_ = last_delivered_ = d.det;
    fresh_mount_ = d.mount;
    have_fresh_ = true;
    if (d.det.valid) last_valid_t_s_ = in.t_s;
    feed_->onDetection(d.det, d.pose);
  }
  if (in.t_s - last_valid_t_s_ >= params_.outcome.lost_after_s && !feed_->designationFresh(in.t_s) && !after_capture_ &&
      !(engagement_ && engagement_->onPad())) {
    endWith(Outcome::kLost, in.t_s);
    return false;
  }
  return true;
}

void Flight::pilotCall(double t) {
  PilotInput in;
  in.t_s = t;
  in.carrier = &state_;
  in.detection = camera_on_ && have_fresh_ ? &fresh_ : nullptr;
  in.camera_mount = fresh_mount_;
  in.clearance_below_m = world_->groundClearance();
  if (feed_->estimator()) {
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

void Flight::controlCall(double t) {
  const control::ControlOutput& u = rates_ ? controller_->updateRates(state_, rate_cmd_) : controller_->update(state_, t);
  const bool motors_off =
      (params_.motors_off_at_s >= 0.0 && t >= params_.motors_off_at_s) || (engagement_ && engagement_->onPad());
  sim::RotorArray cmd;
  for (int i = 0; i < sim::kNumRotors; ++i) cmd[i] = motors_off ? 0.0 : u.rotor_thrust_n[i];
  world_->setRotorCommands(cmd);
  for (FlightObserver* o : observers_) o->onControl(*this, u);
}

// Step 5: physics, the target scene in the wind of the step just flown, the
// wind's step, then the end rules on the new state.
bool Flight::physicsStep(std::uint64_t k) {
  try {
    world_->step();
  } catch (const sim::SimulationError& e) {
    // The world is unusable until reset: the flight ends in error, and the
    // caller gets the exception (campaigns record it as an error row).
    error_ = e.what();
    endWith(Outcome::kError, time_s());
    throw;
  }
  sim::SceneInput scene_in;
  scene_in.carrier = &truth_;
  if (wind_) scene_in.wind_world = &wind_->velocity();
  scene_->step(dt_, scene_in);
  if (wind_) {
    wind_->advance();
    world_->setWind(wind_->velocity());
  }
  scene_->place(*world_);
  physics_steps_ = k + 1;
  sim_time_s_ = static_cast<double>(k + 1) * dt_;
  tick_ = k + 1;
  const Outcome o = engagementJudge(rules_->judge(*world_, *scene_, sim_time_s_));
  if (o != Outcome::kRunning) endWith(o, sim_time_s_);
  if (net_physics_ && !after_capture_ && rules_->netCapture().entered) onNetEntry();
  if (!ended() && scene_->ended()) endWith(rules_->atRecordingEnd(), sim_time_s_);
  if (!ended() && tick_ >= n_ticks_) finish();
  return !ended();
}

// Net physics: the target has met the net. It switches to its behaviour after
// capture (target.after_capture), and the carrier stops pursuing: the pilot is
// no longer called, and the controller brakes from the carrier's velocity at
// the entry at kPostCaptureDecel to rest, then holds there with the entry's
// heading (with mission.return the engagement then flies it home).
void Flight::onNetEntry() {
  constexpr double kPostCaptureDecel = 2.0;  // m/s²
  after_capture_ = true;
  if (engagement_) engagement_->onNetEntry();
  world_->setTargetBehaviour(params_.target_after_capture);
  const CarrierState c = world_->carrierState();
  controller_->setTrajectory(
      brakingTrajectory(c.p_world, c.v_world, planner::yawOf(c.q_world_body), sim_time_s_, kPostCaptureDecel));
}

void Flight::endWith(Outcome o, double sim_time_s) {
  outcome_ = o;
  sim_time_s_ = sim_time_s;
  for (FlightObserver* obs : observers_) obs->onEnd(*this);
}

}  // namespace rmpcatch::flight
