#include "rmpcatch/perception/exposure.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::perception {

CarrierState backExtrapolate(const CarrierState& s, double tau_s) {
  CarrierState out = s;
  out.p_world = s.p_world - tau_s * s.v_world;
  const double angle = s.omega_body.norm() * tau_s;
  if (angle > 0.0) {
    const Quat back(Eigen::AngleAxisd(-angle, s.omega_body.normalized()));
    out.q_world_body = (s.q_world_body * back).normalized();
  }
  return out;
}

double sweptDiscAreaPx(double area_px, double smear_px, double lit_fraction) {
  if (!(area_px > 0.0)) return 0.0;
  if (!(smear_px > 0.0)) return area_px;
  const double r2 = area_px / M_PI, r = std::sqrt(r2);
  const double half = 0.5 * lit_fraction * smear_px;
  if (half >= r) return 0.0;
  const double a = std::sqrt(r2 - half * half);
  const double disc = 2.0 * (a * std::sqrt(std::max(0.0, r2 - a * a)) + r2 * std::asin(std::min(1.0, a / r)));
  return std::max(0.0, disc + 2.0 * a * smear_px * (1.0 - 2.0 * lit_fraction));
}

}  // namespace rmpcatch::perception
