#include "rmpcatch/control/tracking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace rmpcatch::control {

namespace {
double yawOf(const Mat3& r) { return std::atan2(r(1, 0), r(0, 0)); }
}  // namespace

TrackingController::TrackingController(const ControllerParams& params, const VehicleParams& vehicle)
    : params_(params), vehicle_(vehicle), allocator_(vehicle) {
  validate(params_);
  if (!(vehicle_.mass_kg > 0.0) || !(vehicle_.gravity_mps2 > 0.0)) {
    throw std::invalid_argument("controller: vehicle mass and gravity must be > 0");
  }
  const double capacity_n = kRotorCount * vehicle_.rotor_thrust_max_n;
  limits_.max_tilt_rad = params_.max_tilt_deg * M_PI / 180.0;
  limits_.collective_min_n = params_.thrust_min_fraction * capacity_n;
  limits_.collective_max_n = params_.thrust_max_fraction * capacity_n;
  const double weight_n = vehicle_.mass_kg * vehicle_.gravity_mps2;
  if (!(weight_n < limits_.collective_max_n) || !(weight_n > limits_.collective_min_n)) {
    throw std::invalid_argument("controller: weight " + std::to_string(weight_n) +
                                " N is outside the collective thrust limits [" +
                                std::to_string(limits_.collective_min_n) + ", " +
                                std::to_string(limits_.collective_max_n) + "] N");
  }
  trajectory_.points.reserve(256);
  allocator_.setCollectiveRaise(params_.collective_raise != ControllerParams::CollectiveRaise::kForbid);
}

void TrackingController::setTrajectory(const Trajectory& trajectory) {
  trajectory_.t_start_s = trajectory.t_start_s;
  trajectory_.dt_s = trajectory.dt_s;
  // assign() reuses the capacity already held.
  trajectory_.points.assign(trajectory.points.begin(), trajectory.points.end());
  hold_valid_ = false;
}

void TrackingController::reset() {
  integral_m_s_.setZero();
  hold_valid_ = false;
  out_ = ControlOutput{};
}

void TrackingController::setRotorEfficiency(const RotorVector& efficiency) {
  allocator_.setRotorEfficiency(efficiency);
  // With too few rotors left to hover the controller still flies at its limit.
  limits_.collective_max_n = std::max(limits_.collective_min_n,
                                      params_.thrust_max_fraction * allocator_.collectiveCapacity());
}

double TrackingController::hoverRotorThrust() const {
  return vehicle_.mass_kg * vehicle_.gravity_mps2 / kRotorCount;
}

TrajectoryPoint TrackingController::reference(const CarrierState& state, double t_s) {
  if (!trajectory_.empty()) return trajectory_.sample(t_s);
  if (!hold_valid_) {
    hold_ = TrajectoryPoint{};
    hold_.p_world = state.p_world;
    hold_.yaw_rad = yawOf(state.q_world_body.toRotationMatrix());
    hold_valid_ = true;
  }
  return hold_;
}

void TrackingController::rateLoopAndAllocation(const Vec3& omega_body, ControlOutput& o) {
  o.angular_accel_cmd_body = angularAccelerationCommand(o.rate_cmd_body, omega_body, params_.rate_gain_per_s);
  o.torque_cmd_body = torqueCommand(o.angular_accel_cmd_body, omega_body, vehicle_.inertia_body);
  Wrench demand;
  demand << o.collective_thrust_n, o.torque_cmd_body;
  o.allocation = allocator_.allocate(demand);
  o.rotor_thrust_n = o.allocation.thrust_n;
  o.wrench_achieved = o.allocation.wrench;
}

const ControlOutput& TrackingController::update(const CarrierState& state, double t_s) {
  ControlOutput& o = out_;
  o.reference = reference(state, t_s);
  const Mat3 r = state.q_world_body.normalized().toRotationMatrix();

  // Position loop; the integral is stored as ∫e dt and bounded in m/s².
  const Vec3 ki(params_.ki_xy_per_s3, params_.ki_xy_per_s3, params_.ki_z_per_s3);
  const Vec3 a_limit = Vec3::Constant(params_.integral_limit_mps2);
  o.accel_integral_world = (-ki.cwiseProduct(integral_m_s_)).cwiseMax(-a_limit).cwiseMin(a_limit);
  o.accel_cmd_world = accelerationCommand(o.reference, state.p_world, state.v_world,
                                          o.accel_integral_world, params_);

  // Thrust vector and attitude.
  const LimitedThrust thrust = limitThrustVector(
      thrustVectorFromAcceleration(o.accel_cmd_world, vehicle_.mass_kg, vehicle_.gravity_mps2),
      limits_);
  o.thrust_world_n = thrust.thrust_world_n;
  o.thrust_limited = thrust.limited;
  // After a rotor failure the heading is given up (yaw is best effort): keep the current one.
  const double yaw_des_rad = allocator_.degraded() ? yawOf(r) : o.reference.yaw_rad;
  const Mat3 r_des = desiredAttitude(o.thrust_world_n, yaw_des_rad);
  o.q_world_body_des = Quat(r_des);
  o.attitude_error = attitudeError(r, r_des);

  // Rate loop, torque and allocation.
  o.rate_cmd_body = rateCommand(o.attitude_error, params_.attitude_gain_per_s, params_.rate_limit_radps);
  o.collective_thrust_n = collectiveThrust(o.thrust_world_n, r, limits_);
  rateLoopAndAllocation(state.omega_body, o);

  // Integrate only while the command is met (anti-windup), and never past the
  // point where the integral term reaches its bound.
  if (!o.saturated()) {
    integral_m_s_ += (state.p_world - o.reference.p_world) * params_.dt_s();
    for (int i = 0; i < 3; ++i) {
      if (ki(i) > 0.0) {
        const double bound = params_.integral_limit_mps2 / ki(i);
        integral_m_s_(i) = std::clamp(integral_m_s_(i), -bound, bound);
      } else {
        integral_m_s_(i) = 0.0;
      }
    }
  }
  return o;
}

RateThrustCommand TrackingController::clampRates(const RateThrustCommand& command) const {
  RateThrustCommand c;
  const Vec3& limit = params_.rate_limit_radps;
  c.rate_body_radps = command.rate_body_radps.cwiseMax(-limit).cwiseMin(limit);
  c.collective_thrust_n = std::clamp(command.collective_thrust_n, 0.0, limits_.collective_max_n);
  return c;
}

const ControlOutput& TrackingController::updateRates(const CarrierState& state, const RateThrustCommand& command) {
  ControlOutput& o = out_;
  const RateThrustCommand c = clampRates(command);
  const Quat q = state.q_world_body.normalized();
  const Mat3 r = q.toRotationMatrix();
  // No reference to track: the carrier's own state stands in, so that the
  // tracking errors observers compute from it read zero, not a stale trajectory.
  o.reference = TrajectoryPoint{};
  o.reference.p_world = state.p_world;
  o.reference.v_world = state.v_world;
  o.reference.yaw_rad = yawOf(r);
  o.thrust_world_n = r.col(2) * c.collective_thrust_n;
  o.accel_cmd_world = o.thrust_world_n / vehicle_.mass_kg - Vec3(0.0, 0.0, vehicle_.gravity_mps2);
  o.accel_integral_world.setZero();
  o.thrust_limited = c.collective_thrust_n != command.collective_thrust_n;
  o.q_world_body_des = q;
  o.attitude_error.setZero();
  o.rate_cmd_body = c.rate_body_radps;
  o.collective_thrust_n = c.collective_thrust_n;
  rateLoopAndAllocation(state.omega_body, o);
  return o;
}

}  // namespace rmpcatch::control
