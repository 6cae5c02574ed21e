#pragma once
// The trajectory-tracking controller that replaces the thesis's NMPC: a plain
// class in the style of PX4's PositionControl, no I/O. It holds the current
// reference trajectory and, once per physics step, turns the carrier state into
// six rotor thrust commands through the cascade of cascade.hpp and the
// allocation of allocation.hpp (docs/CONTROLLER.md).
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/control/allocation.hpp"
#include "rmpcatch/control/cascade.hpp"
#include "rmpcatch/control/controller_params.hpp"

namespace rmpcatch::control {

/// One update's command and what went into it (for logs and tests).
struct ControlOutput {
  RotorVector rotor_thrust_n = RotorVector::Zero();  ///< the command, N, within rotor limits
  TrajectoryPoint reference;               ///< reference sampled at this update's time
  Vec3 accel_cmd_world = Vec3::Zero();     ///< commanded acceleration (no gravity), m/s²
  Vec3 accel_integral_world = Vec3::Zero();  ///< its integral part, m/s²
  Vec3 thrust_world_n = Vec3::Zero();      ///< desired thrust vector after limits, N
  double collective_thrust_n = 0.0;        ///< demanded collective thrust, N
  Quat q_world_body_des = Quat::Identity();  ///< desired attitude
  Vec3 attitude_error = Vec3::Zero();      ///< e_R (body), dimensionless, |e_R| = sin(angle)
  Vec3 rate_cmd_body = Vec3::Zero();       ///< rad/s
  Vec3 angular_accel_cmd_body = Vec3::Zero();  ///< rad/s²
  Vec3 torque_cmd_body = Vec3::Zero();     ///< demanded torque, N m
  Wrench wrench_achieved = Wrench::Zero(); ///< (thrust, torque) that rotor_thrust_n produces
  bool thrust_limited = false;             ///< tilt or collective limit changed the thrust vector
  AllocationResult allocation;             ///< rotor saturation details
  bool saturated() const { return thrust_limited || allocation.saturated(); }
};

/// A set point for the body-rate loop alone (docs/CONTROLLER.md "Direct rate
/// path"): what a pilot that flies rates instead of trajectories asks for.
struct RateThrustCommand {
  Vec3 rate_body_radps = Vec3::Zero();  ///< ω_cmd, body frame (x forward, y left, z up), rad/s
  double collective_thrust_n = 0.0;     ///< along body +z, N
};

class TrackingController {
 public:
  /// Throws std::invalid_argument for out-of-range params or an airframe the
  /// allocation cannot handle (see RotorAllocator).
  TrackingController(const ControllerParams& params, const VehicleParams& vehicle);

  /// Replaces the reference. Copies into a buffer kept between calls, so no
  /// allocation happens once it has held a trajectory at least this long. An
  /// empty trajectory means "hold the position and yaw of the next update".
  void setTrajectory(const Trajectory& trajectory);

  /// One control step at simulation time t_s (the trajectory's time base).
  const ControlOutput& update(const CarrierState& state, double t_s);

  /// One control step of the rate loop and the allocation only (cascade stages
  /// 5, 6 and 8): the position/velocity and attitude loops are bypassed, the
  /// integral is left as it is. `command` is clamped first (clampRates). The
  /// output's reference is the carrier's own state (there is none to track),
  /// accel_cmd_world the acceleration the commanded thrust gives along the
  /// current body z, q_world_body_des the current attitude.
  const ControlOutput& updateRates(const CarrierState& state, const RateThrustCommand& command);
  /// `command` as updateRates flies it: each rate into ±rate_limit_radps, the
  /// thrust into [0, collective max] (the agent owns the thrust: the collective
  /// minimum, an altitude safety limit of the position loop, does not apply).
  RateThrustCommand clampRates(const RateThrustCommand& command) const;

  /// Clears the integral and the hold point (e.g. at the start of a flight).
  /// Rotor efficiencies are kept: a new flight sets them again.
  void reset();

  /// The controller is told of a rotor failure (rotor i delivers at most
  /// efficiency(i) x nominal; all ones = nominal). The allocation re-solves over
  /// the remaining rotors, the collective limit becomes max_fraction x what the
  /// remaining rotors can lift (RotorAllocator::collectiveCapacity), and while
  /// any rotor is degraded the heading is given up: the desired attitude keeps
  /// the current yaw, so the attitude error is tilt only, and the rate loop
  /// still damps the yaw rate as far as the rotors allow (docs/CONTROLLER.md).
  /// Throws std::invalid_argument as RotorAllocator::setRotorEfficiency.
  void setRotorEfficiency(const RotorVector& efficiency);

  const ControlOutput& output() const { return out_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const ControllerParams& params() const { return params_; }
  const VehicleParams& vehicle() const { return vehicle_; }
  const RotorAllocator& allocator() const { return allocator_; }
  /// Allow or forbid the allocator's collective raise (ControllerParams::collective_raise).
  void setCollectiveRaise(bool allowed) { allocator_.setCollectiveRaise(allowed); }
  const ThrustLimits& thrustLimits() const { return limits_; }
  /// Per-rotor thrust at hover, m g / n, N.
  double hoverRotorThrust() const;

 private:
  TrajectoryPoint reference(const CarrierState& state, double t_s);
  /// Stages 5, 6 and 8 from o.rate_cmd_body and o.collective_thrust_n.
  void rateLoopAndAllocation(const Vec3& omega_body, ControlOutput& o);

  ControllerParams params_;
  VehicleParams vehicle_;
  RotorAllocator allocator_;
  ThrustLimits limits_;
  Trajectory trajectory_;
  bool hold_valid_ = false;
  TrajectoryPoint hold_;
  Vec3 integral_m_s_ = Vec3::Zero();  ///< ∫ position error dt, m s
  ControlOutput out_;
};

}  // namespace rmpcatch::control
