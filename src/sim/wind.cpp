#include "rmpcatch/sim/wind.hpp"

#include <cmath>

namespace rmpcatch::sim {

WindField::WindField(const WindParams& params, std::uint64_t seed, double dt_s) : p_(params), rng_(seed), dt_(dt_s) {
  const Vec3 horiz(p_.mean_mps.x(), p_.mean_mps.y(), 0.0);
  v_conv_ = std::max(p_.mean_mps.norm(), 1.0);
  const Vec3 u = horiz.norm() > 1e-9 ? Vec3(horiz.normalized()) : Vec3::UnitX();
  const Vec3 w = Vec3::UnitZ();
  wind_axes_.col(0) = u;
  wind_axes_.col(1) = w.cross(u);
  wind_axes_.col(2) = w;
  if (p_.turbulence.enabled) {
    const TurbulenceParams& t = p_.turbulence;
    // u: exact OU step, stationary start.
    const double Tu = t.length_m.x() / v_conv_;
    a_u_ = std::exp(-dt_ / Tu);
    s_u_ = t.sigma_mps.x() * std::sqrt(1.0 - a_u_ * a_u_);
    x_u_ = t.sigma_mps.x() * rng_.normal();
    for (int i = 0; i < 2; ++i) {
      TwoState& s = vw_[static_cast<std::size_t>(i)];
      s.T = t.length_m[i + 1] / v_conv_;
      s.e = std::exp(-dt_ / s.T);
      // x1' = (−x1 + ξ)/T, x2' = (−x2 + x1)/T, ξ white of unit intensity. Stationary
      // covariance P = (1/T) [[1/2, 1/4], [1/4, 1/4]]; var(√3 x1 + (1−√3) x2) = 1/T.
      s.c = t.sigma_mps[i + 1] * std::sqrt(s.T);
      const double h = dt_ / s.T;
      const double e2 = std::exp(-2.0 * h);
      // Q = (1/T²) ∫0^dt e^{−2s/T} [[1, s/T], [s/T, s²/T²]] ds.
      const double q11 = (1.0 - e2) / (2.0 * s.T);
      const double q12 = (1.0 - e2 * (1.0 + 2.0 * h)) / (4.0 * s.T);
      const double q22 = (1.0 - e2 * (1.0 + 2.0 * h + 2.0 * h * h)) / (4.0 * s.T);
      s.l11 = std::sqrt(q11);
      s.l21 = q12 / s.l11;
      s.l22 = std::sqrt(std::max(q22 - s.l21 * s.l21, 0.0));
      // Stationary start: Cholesky of P.
      const double p11 = 0.5 / s.T, p12 = 0.25 / s.T, p22 = 0.25 / s.T;
      const double c11 = std::sqrt(p11), c21 = p12 / c11, c22 = std::sqrt(p22 - c21 * c21);
      const double n1 = rng_.normal(), n2 = rng_.normal();
      s.x1 = c11 * n1;
      s.x2 = c21 * n1 + c22 * n2;
    }
  }
  compose();
}

void WindField::advance() {
  if (p_.turbulence.enabled) {
    x_u_ = a_u_ * x_u_ + s_u_ * rng_.normal();
    for (TwoState& s : vw_) {
      // Φ = e^{−dt/T} [[1, 0], [dt/T, 1]].
      const double x1 = s.e * s.x1;
      const double x2 = s.e * (s.x2 + (dt_ / s.T) * s.x1);
      const double n1 = rng_.normal(), n2 = rng_.normal();
      s.x1 = x1 + s.l11 * n1;
      s.x2 = x2 + s.l21 * n1 + s.l22 * n2;
    }
  }
  ++k_;
  compose();
}

void WindField::compose() {
  static const double kSqrt3 = std::sqrt(3.0);
  if (p_.turbulence.enabled) {
    turb_.x() = x_u_;
    for (int i = 0; i < 2; ++i) {
      const TwoState& s = vw_[static_cast<std::size_t>(i)];
      turb_[i + 1] = s.c * (kSqrt3 * s.x1 + (1.0 - kSqrt3) * s.x2);
    }
  }
  w_ = p_.mean_mps + wind_axes_ * turb_;
  const double t = time_s();
  for (const GustParams& g : p_.gusts) {
    if (t >= g.start_s && t <= g.start_s + g.duration_s && g.duration_s > 0) {
      w_ += 0.5 * (1.0 - std::cos(2.0 * M_PI * (t - g.start_s) / g.duration_s)) * g.peak_mps;
    }
  }
}

void TargetDrift::advance(const Vec3& wind, double dt) {
  const double w = r_.hold_omega_rad_s;
  const Vec3 acc = r_.drag_per_s * (wind - de_) - w * w * e_ - 2.0 * r_.hold_damping * w * de_;
  de_ += dt * acc;
  e_ += dt * de_;
}

}  // namespace rmpcatch::sim
