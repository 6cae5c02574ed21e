#include "rmpcatch/rmp/policies.hpp"

#include <cmath>

namespace rmpcatch::rmp {

Rmp<1> DistancePolicy::evaluate(double d_m, double d_dot_mps) const {
  Rmp<1> r;
  r.f(0) = soft(d_goal_m - d_m) * f_max_mps2 - beta_d * d_dot_mps;  // eq. 3.13
  r.A(0, 0) = a_d;                                                    // eq. 3.14
  return r;
}

Rmp<2> ImagePolicy::evaluate(const Eigen::Vector2d& uv_px, const Eigen::Vector2d& uv_dot_pxps,
                             double height_m) const {
  Rmp<2> r;
  const Eigen::Vector2d dir = soft(Eigen::Vector2d(uv_goal_px - uv_px));
  const double f_max_per_m = f_max_mps2 / height_m;  // f_max mapped to pixels: f fx / |Δz|
  r.f(0) = dir(0) * fx_px * f_max_per_m - beta_uv * uv_dot_pxps(0);  // eq. 3.15
  r.f(1) = dir(1) * fy_px * f_max_per_m - beta_uv * uv_dot_pxps(1);
  const double su = height_m / fx_px;  // eq. 3.17
  const double sv = height_m / fy_px;
  r.A(0, 0) = su * su * a_u_set;
  r.A(1, 1) = sv * sv * a_v_set;
  return r;
}

Rmp<1> GroundPolicy::evaluate(double d_gnd_m, double d_gnd_dot_mps) const {
  Rmp<1> r;
  const double d = std::fmax(d_gnd_m, min_distance_m);
  r.f(0) = std::fmin(alpha / d - beta * d_gnd_dot_mps, f_max_mps2);  // eq. 3.18 with its cap
  r.A(0, 0) = a_d2g;                                                  // eq. 3.19
  return r;
}

}  // namespace rmpcatch::rmp
