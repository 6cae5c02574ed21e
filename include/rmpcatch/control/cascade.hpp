#pragma once
// The stages of the tracking cascade, each a pure function (docs/CONTROLLER.md):
//   position/velocity error + a_ref → acceleration command (world)
//   → thrust vector (world, tilt and collective limits)
//   → desired attitude from thrust direction and yaw (Lee et al. 2010)
//   → SO(3) attitude error → body-rate command
//   → angular-acceleration command → body torque (with ω × Jω)
// Frames: world ENU z up, body x forward / y left / z up; thrust along body +z.
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/control/controller_params.hpp"

namespace rmpcatch::control {

/// Commanded acceleration of the centre of mass (world, m/s², without gravity):
/// a = -kp e_p - kv e_v + a_int + a_ref, e = state - reference.
Vec3 accelerationCommand(const TrajectoryPoint& ref, const Vec3& p_world, const Vec3& v_world,
                         const Vec3& a_integral_world, const ControllerParams& params);

/// Thrust vector that produces acceleration a_world against gravity: m (a + g e_z).
Vec3 thrustVectorFromAcceleration(const Vec3& a_world, double mass_kg, double gravity_mps2);

struct ThrustLimits {
  double max_tilt_rad = 0.0;
  double collective_min_n = 0.0;
  double collective_max_n = 0.0;
};

struct LimitedThrust {
  Vec3 thrust_world_n = Vec3::Zero();
  bool limited = false;  ///< any of the limits below changed the vector
};

/// Limits a thrust vector, vertical first (altitude safety), then horizontal:
///   1. vertical component into [collective_min, collective_max];
///   2. horizontal component shortened to the tilt limit (|f_xy| ≤ f_z tan(tilt));
///   3. horizontal component shortened so that |f| ≤ collective_max;
///   4. |f| < collective_min: scaled up along its direction.
LimitedThrust limitThrustVector(const Vec3& thrust_world_n, const ThrustLimits& limits);

/// Desired attitude: body z along the thrust direction, body x in the vertical
/// plane of heading ψ (b1 = (-sin ψ, cos ψ, 0) × b3 normalised, b2 = b3 × b1),
/// so the yaw angle atan2(R10, R00) of the result is ψ at any tilt.
/// `thrust_dir_world` need not be normalised; it must not be horizontal
/// (excluded by any tilt limit below 90°).
Mat3 desiredAttitude(const Vec3& thrust_dir_world, double yaw_rad);

/// Lee's SO(3) attitude error in body frame: e_R = ½ vee(R_dᵀ R - Rᵀ R_d).
/// |e_R| = sin(angle between R and R_d); rotating by -e_R reduces it.
Vec3 attitudeError(const Mat3& r_world_body, const Mat3& r_world_body_des);

/// Body-rate command ω_cmd = -k_att ∘ e_R, each axis clamped to ±rate_limit.
Vec3 rateCommand(const Vec3& attitude_error, const Vec3& attitude_gain_per_s,
                 const Vec3& rate_limit_radps);

/// Angular-acceleration command α = k_rate ∘ (ω_cmd - ω), body frame, rad/s².
Vec3 angularAccelerationCommand(const Vec3& rate_cmd_body, const Vec3& omega_body,
                                const Vec3& rate_gain_per_s);

/// Body torque that gives angular acceleration α (Euler): τ = J α + ω × J ω.
Vec3 torqueCommand(const Vec3& angular_accel_body, const Vec3& omega_body, const Mat3& inertia_body);

/// Collective thrust: the thrust vector projected on the current body z axis
/// (Lee), clamped into [collective_min, collective_max].
double collectiveThrust(const Vec3& thrust_world_n, const Mat3& r_world_body,
                        const ThrustLimits& limits);

}  // namespace rmpcatch::control
