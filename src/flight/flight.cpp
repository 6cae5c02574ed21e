#include "rmpcatch/flight/flight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rmpcatch/common/seed_streams.hpp"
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
  policy_obs_on_ = pilot_->readsPolicyObservation();
  // The net rule is an interception rule: pilots without the camera (hover,
  // waypoints) fly past an intangible target, as under the box rule.
  net_rule_ = params_.outcome.catch_rule == OutcomeParams::CatchRule::kNet && camera_on_;
  net_physics_ = params_.world.net_physics.enabled;
  checkAcrossKeys(params_, net_rule_);  // params.cpp: the keys that need the pilot
  if (params_.perception.gimbal.enabled && camera_on_ && !pilot_->readsTargetEstimate()) {
    throw ParamError("camera.gimbal.enabled", "must be false with pilot.kind " + pilot_->kind() +
                                                  " (it flies on the camera's pixels in the body frame)");
  }
  // Contacts decide `collision`: the mocap target's disc, or under net physics the target body's box.
  params_.world.target_collision = net_rule_ && !net_physics_;
  const sim::TargetSceneParams scene = targetSceneParams(params_);
  params_.world.decoys = scene.decoyLooks();
  PadMission::prepare(params_, camera_on_, net_physics_);  // the pad in the world
  world_ = std::make_unique<sim::World>(params_.world, res_->scenes);
  if (net_rule_ && !world_->net().present) {
    throw ParamError("outcome.catch_rule", "net needs a carrier model with a net ring (geoms named net_rim*); use box");
  }
  scene_ = std::make_unique<sim::TargetScene>(scene, terrain());
  rules_ = std::make_unique<EndRules>(params_.outcome, params_.catch_enabled && camera_on_, net_rule_, net_physics_);
  feed_ = std::make_unique<estimation::TargetFeed>(targetFeedParams(params_, false, false));
  checkThrustLimits(params_.controller, world_->vehicle());
  controller_ = std::make_unique<control::TrackingController>(params_.controller, world_->vehicle());
  using Raise = control::ControllerParams::CollectiveRaise;
  const Raise raise = params_.controller.collective_raise;
  controller_->setCollectiveRaise(raise == Raise::kAuto ? !pilot_->forbidsCollectiveRaise() : raise == Raise::kAllow);
  envelope_ = control::envelopeOf(world_->vehicle(), controller_->thrustLimits());
  nominal_envelope_ = envelope_;
  mission_.init(params_, *world_, envelope_);  // the carrier's start on the pad, the top speed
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
  if (mission_.active()) mission_.reset(params_.carrier_yaw_rad);  // on the pad, motors idle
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
  oracle_v_prev_ = targetVelocity();
  oracle_a_ = Vec3::Zero();
  started_ = true;
  for (FlightObserver* o : observers_) o->onStart(*this);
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
  if (policy_obs_on_ && k % pilot_ticks_ == 0) policy_obs_ = policyObservation(*this);  // what rmpcatch.env observes
  if (camera_on_ && !sense(in)) return false;  // 1.
  if (k % pilot_ticks_ == 0) pilotPeriod(t);     // 2.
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

void Flight::controlCall(double t) {
  const control::ControlOutput& u = rates_ ? controller_->updateRates(state_, rate_cmd_) : controller_->update(state_, t);
  const bool motors_off =
      (params_.motors_off_at_s >= 0.0 && t >= params_.motors_off_at_s) || mission_.onPad();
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
  if (params_.estimator_oracle) {
    const Vec3 v = targetVelocity();
    oracle_a_ = (v - oracle_v_prev_) / dt_;
    oracle_v_prev_ = v;
  }
  physics_steps_ = k + 1;
  sim_time_s_ = static_cast<double>(k + 1) * dt_;
  tick_ = k + 1;
  const Outcome o = mission_.judge(rules_->judge(*world_, *scene_, sim_time_s_), sim_time_s_, *world_);
  if (o != Outcome::kRunning) endWith(o, sim_time_s_);
  if (net_physics_ && !after_capture_ && rules_->netCapture().entered) onNetEntry();
  if (!ended() && mission_.cannotCarry(sim_time_s_, *world_, state_, controller_->output().saturated())) {  // the release (FLIGHT.md "Release")
    world_->releaseTarget();
    rules_->onRelease();
  }
  // The recording's end is the target's escape only before it has met the net:
  // after that it is a body in the pocket (or let go), carried home or not.
  if (!ended() && !after_capture_ && scene_->ended()) endWith(rules_->atRecordingEnd(), sim_time_s_);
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
  mission_.onNetEntry();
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
