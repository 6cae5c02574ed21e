// Flight's part of step 2 (flight.hpp, "One tick"): what the pilot is given at
// its reset and at each call, and the engagement's turn before it (pad_mission.hpp).
#include <chrono>
#include <limits>
#include <stdexcept>

#include "rmpcatch/flight/feasibility.hpp"
#include "rmpcatch/flight/flight.hpp"

namespace rmpcatch::flight {

PilotSetup Flight::pilotSetup(double t_s) const {
  PilotSetup setup;
  setup.t_s = t_s;
  setup.start = world_->carrierState();
  setup.camera = params_.perception.intrinsics;
  setup.camera_pointed = params_.perception.gimbal.enabled;
  setup.envelope = envelope_;
  setup.capture_height_m = net_rule_ ? world_->net().height_m : params_.outcome.catch_vertical_m;
  setup.terrain = terrain();
  if (!target_future_.empty()) setup.target_future = &target_future_;
  return setup;
}

void Flight::resetPilot(const Vec3& target0, std::uint64_t seed) {
  pilot_track_ = estimation::TargetTrack{};
  // A rate pilot that gives no set point at its first call hovers level.
  rate_cmd_ = control::RateThrustCommand{};
  rate_cmd_.collective_thrust_n = world_->vehicle().mass_kg * world_->vehicle().gravity_mps2;
  target_future_.clear();
  if (pilot_->readsTargetFuture()) {
    if (scene_->reactive())
      throw std::invalid_argument(pilot_->kind() +
                                  " pilot: a prediction from the truth needs a target whose future does not depend "
                                  "on the carrier (not target.path: evader)");
    target_future_ = targetFuture(params_, target0, seed, terrain(), kFeasibilityPeriod_s);
  }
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

// Step 2: the engagement's turn (from the pad), else the pilot's (none after the capture).
void Flight::pilotPeriod(double t) {
  if (mission_.active()) {
    const PadMission::Turn turn = mission_.steer(t, state_, *feed_, controller_->trajectory(), plan_);
    if (turn.launched) last_valid_t_s_ = t;  // the launch counts as a detection, as the start does
    if (turn.handed_over) pilot_->reset(pilotSetup(t));
    if (turn.steers) {
      if (!plan_.empty()) {
        controller_->setTrajectory(plan_);
        notifyPilotCall(t, true, 0.0);
      }
      return;
    }
  }
  if (!after_capture_) pilotCall(t);
}

void Flight::pilotCall(double t) {
  PilotInput in;
  in.t_s = t;
  in.carrier = &state_;
  in.detection = camera_on_ && have_fresh_ ? &fresh_ : nullptr;
  in.camera_mount = fresh_mount_;
  in.clearance_below_m = world_->groundClearance();
  in.observation = policy_obs_on_ ? &policy_obs_ : nullptr;
  if (feed_->estimator()) {
    pilot_track_ = targetTrack(t);
    if (params_.estimator_oracle && pilot_track_.status != estimation::TrackStatus::kNone) {
      pilot_track_.t_s = t;  // the truth now, in place of the estimate (an ablation)
      pilot_track_.p_world = targetPosition();
      pilot_track_.v_world = targetVelocity();
      pilot_track_.a_world = oracle_a_;
      pilot_track_.time_since_update_s = 0.0;
    }
    in.target = pilot_track_.status != estimation::TrackStatus::kNone ? &pilot_track_ : nullptr;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const bool planned = rates_ ? pilot_->command(in, rate_cmd_) : pilot_->plan(in, plan_);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  have_fresh_ = false;
  const bool new_trajectory = planned && !rates_;
  if (new_trajectory) controller_->setTrajectory(plan_);
  notifyPilotCall(t, new_trajectory, us);
}

void Flight::notifyPilotCall(double t, bool new_trajectory, double wall_us) {
  PilotCall call;
  call.t_s = t;
  call.new_trajectory = new_trajectory;
  call.trajectory = &controller_->trajectory();
  call.wall_us = wall_us;
  for (FlightObserver* o : observers_) o->onPilotCall(*this, call);
}

}  // namespace rmpcatch::flight
