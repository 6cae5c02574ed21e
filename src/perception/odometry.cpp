#include "rmpcatch/perception/odometry.hpp"

#include <cmath>

namespace rmpcatch::perception {

OdometryNoise::OdometryNoise(const OdometryNoiseParams& params, std::uint64_t seed) : p_(params), rng_(seed) {}

Vec3 OdometryNoise::normal3() {
  const double x = rng_.normal(), y = rng_.normal(), z = rng_.normal();
  return Vec3(x, y, z);
}

CarrierState OdometryNoise::measure(const CarrierState& truth, double dt_s) {
  if (!p_.enabled) return truth;
  const double s = std::sqrt(std::max(dt_s, 0.0));
  b_p_ += p_.position_walk_m_per_sqrt_s * s * normal3();
  b_v_ += p_.velocity_walk_mps_per_sqrt_s * s * normal3();
  b_att_ += p_.attitude_walk_rad_per_sqrt_s * s * normal3();
  b_w_ += p_.rate_walk_radps_per_sqrt_s * s * normal3();
  CarrierState m = truth;
  m.p_world += b_p_ + p_.position_std_m * normal3();
  m.v_world += b_v_ + p_.velocity_std_mps * normal3();
  const Vec3 dtheta = b_att_ + p_.attitude_std_rad * normal3();  // body frame
  const double angle = dtheta.norm();
  if (angle > 0) m.q_world_body = (truth.q_world_body * Quat(Eigen::AngleAxisd(angle, dtheta / angle))).normalized();
  m.omega_body += b_w_ + p_.rate_std_radps * normal3();
  return m;
}

Dropouts::Dropouts(const DropoutParams& params, std::uint64_t seed) : p_(params), rng_(seed) {}

bool Dropouts::drop() {
  if (!(p_.rate > 0.0)) return false;
  // Leave the bad state with 1/burst per frame; enter it so that the stationary
  // share of bad frames is `rate`: p_gb = rate / (1 − rate) · p_bg.
  const double p_bg = 1.0 / std::max(p_.mean_burst_frames, 1.0);
  const double p_gb = std::min(1.0, p_.rate / (1.0 - p_.rate) * p_bg);
  if (!started_) {
    started_ = true;
    bad_ = rng_.uniform01() < p_.rate;  // stationary start
  } else {
    const double u = rng_.uniform01();
    bad_ = bad_ ? !(u < p_bg) : u < p_gb;
  }
  return bad_;
}

}  // namespace rmpcatch::perception
