#include "rmpcatch/control/cascade.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::control {

Vec3 accelerationCommand(const TrajectoryPoint& ref, const Vec3& p_world, const Vec3& v_world,
                         const Vec3& a_integral_world, const ControllerParams& params) {
  const Vec3 e_p = p_world - ref.p_world;
  const Vec3 e_v = v_world - ref.v_world;
  const Vec3 kp(params.kp_xy_per_s2, params.kp_xy_per_s2, params.kp_z_per_s2);
  const Vec3 kv(params.kv_xy_per_s, params.kv_xy_per_s, params.kv_z_per_s);
  Vec3 a = -kp.cwiseProduct(e_p) - kv.cwiseProduct(e_v) + a_integral_world;
  if (params.acceleration_feedforward) a += ref.a_world;
  return a;
}

Vec3 thrustVectorFromAcceleration(const Vec3& a_world, double mass_kg, double gravity_mps2) {
  return mass_kg * (a_world + Vec3(0.0, 0.0, gravity_mps2));
}

LimitedThrust limitThrustVector(const Vec3& thrust_world_n, const ThrustLimits& limits) {
  const double fz = std::clamp(thrust_world_n.z(), limits.collective_min_n, limits.collective_max_n);
  Eigen::Vector2d f_xy = thrust_world_n.head<2>();
  // Tilt first, then what the collective limit leaves for the horizontal part
  // once the vertical part (which keeps the altitude) is served.
  const double xy_max_tilt = fz * std::tan(limits.max_tilt_rad);
  const double xy_max_collective =
      std::sqrt(std::max(0.0, limits.collective_max_n * limits.collective_max_n - fz * fz));
  const double xy_max = std::min(xy_max_tilt, xy_max_collective);
  const double xy_norm = f_xy.norm();
  if (xy_norm > xy_max) f_xy *= xy_max / xy_norm;

  LimitedThrust out;
  out.thrust_world_n = Vec3(f_xy.x(), f_xy.y(), fz);
  out.limited = fz != thrust_world_n.z() || xy_norm > xy_max;
  return out;
}

Mat3 desiredAttitude(const Vec3& thrust_dir_world, double yaw_rad) {
  // Lee's construction with the heading's normal as the reference (as in
  // PX4), so that body x stays in the heading's vertical plane and the yaw
  // angle of the result is exactly yaw_rad at any tilt.
  const Vec3 b3 = thrust_dir_world.normalized();
  const Vec3 side(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  const Vec3 b1 = side.cross(b3).normalized();
  const Vec3 b2 = b3.cross(b1);
  Mat3 r;
  r.col(0) = b1;
  r.col(1) = b2;
  r.col(2) = b3;
  return r;
}

Vec3 attitudeError(const Mat3& r_world_body, const Mat3& r_world_body_des) {
  const Mat3 m = r_world_body_des.transpose() * r_world_body - r_world_body.transpose() * r_world_body_des;
  // vee of a skew-symmetric matrix
  return 0.5 * Vec3(m(2, 1), m(0, 2), m(1, 0));
}

Vec3 rateCommand(const Vec3& attitude_error, const Vec3& attitude_gain_per_s,
                 const Vec3& rate_limit_radps) {
  const Vec3 w = -attitude_gain_per_s.cwiseProduct(attitude_error);
  return w.cwiseMax(-rate_limit_radps).cwiseMin(rate_limit_radps);
}

Vec3 angularAccelerationCommand(const Vec3& rate_cmd_body, const Vec3& omega_body,
                                const Vec3& rate_gain_per_s) {
  return rate_gain_per_s.cwiseProduct(rate_cmd_body - omega_body);
}

Vec3 torqueCommand(const Vec3& angular_accel_body, const Vec3& omega_body, const Mat3& inertia_body) {
  return inertia_body * angular_accel_body + omega_body.cross(inertia_body * omega_body);
}

double collectiveThrust(const Vec3& thrust_world_n, const Mat3& r_world_body,
                        const ThrustLimits& limits) {
  return std::clamp(thrust_world_n.dot(r_world_body.col(2)), limits.collective_min_n,
                    limits.collective_max_n);
}

}  // namespace rmpcatch::control
