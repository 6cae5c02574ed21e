#include "rmpcatch/perception/noise.hpp"

#include <cmath>

namespace rmpcatch::perception {

double lateralNoiseStdM(const NoiseParams& p, double f, double z) { return std::fabs(z) * p.std_px / f; }

double depthNoiseStdM(const NoiseParams& p, double f, double z) {
  const double D = p.target_size_m;
  if (!(std::fabs(z) > 0.0)) return 0.0;
  return std::fabs(D * f / (p.size_error_px + f * D / std::fabs(z)) - std::fabs(z));
}

GaussMarkovNoise::GaussMarkovNoise(const NoiseParams& params, const CameraModel& camera, std::uint64_t seed)
    : p_(params), camera_(camera), rng_(seed) {}

void GaussMarkovNoise::advance(double t) {
  if (!started_) {
    // Start in the stationary distribution so the std holds from the first frame.
    eta_ = Vec3(rng_.normal(), rng_.normal(), rng_.normal());
    started_ = true;
    t_prev_s_ = t;
    return;
  }
  const double dt = std::max(0.0, t - t_prev_s_);
  t_prev_s_ = t;
  // Exact discretisation of dη = -η/τ dt + sqrt(2/τ) dW (unit stationary variance).
  const double a = p_.correlation_time_s > 0.0 ? std::exp(-dt / p_.correlation_time_s) : 0.0;
  const double b = std::sqrt(std::max(0.0, 1.0 - a * a));
  const double n0 = rng_.normal(), n1 = rng_.normal(), n2 = rng_.normal();
  eta_ = Vec3(a * eta_.x() + b * n0, a * eta_.y() + b * n1, a * eta_.z() + b * n2);
}

Detection GaussMarkovNoise::apply(const Detection& raw) {
  if (!p_.enabled) return raw;
  advance(raw.t_s);
  if (!raw.valid) return raw;
  const Vec3 p = camera_.backProjectDistance(Eigen::Vector2d(raw.u_px, raw.v_px), raw.d_m);
  const double f = camera_.f();
  const double s_xy = lateralNoiseStdM(p_, f, p.z());
  // Lateral noise at the target's depth, then the depth noise along the new ray:
  // u and v get exactly std_px whatever the depth noise (SPEC: 3 px in u/v), z_C the
  // size-based std.
  const Vec3 lateral = p + Vec3(s_xy * eta_.x(), s_xy * eta_.y(), 0.0);
  const double z_noisy = p.z() + depthNoiseStdM(p_, f, p.z()) * eta_.z();
  Detection out = raw;
  if (!(z_noisy > 0.0)) {
    out.valid = false;
    return out;
  }
  const Vec3 noisy = lateral * (z_noisy / p.z());
  const Eigen::Vector2d uv = camera_.project(noisy);
  out.u_px = uv.x();
  out.v_px = uv.y();
  out.d_m = noisy.norm();
  return out;
}

}  // namespace rmpcatch::perception
