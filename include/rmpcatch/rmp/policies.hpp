#pragma once
// Policies of the planner (thesis §3.3): each maps a task-space state (x, ẋ)
// to an RMP (f, A). Velocities are true task-space rates (ẋ = J ṗ with the
// unscaled Jacobian, the target held still). Plain value types, const evaluate.
#include <Eigen/Core>

#include "rmpcatch/rmp/rmp.hpp"
#include "rmpcatch/rmp/soft_normalization.hpp"

namespace rmpcatch::rmp {

/// Eq. 3.13/3.14: f_d = s(d_goal − d) f_max − β_d ḋ, A = [a_d].
struct DistancePolicy {
  double d_goal_m = 5.0;
  double f_max_mps2 = 8.0;
  double beta_d = 5.0;   ///< 1/s; 0 switches the damper off
  double a_d = 1.0;      ///< metric
  SoftNormalization soft{1.0, 0.5};

  Rmp<1> evaluate(double d_m, double d_dot_mps) const {
    Rmp<1> r;
    r.f(0) = soft(d_goal_m - d_m) * f_max_mps2 - beta_d * d_dot_mps;  // eq. 3.13
    r.A(0, 0) = a_d;                                                    // eq. 3.14
    return r;
  }
};

/// Eq. 3.15–3.17: f_uv = s(uv_goal − uv) ∘ f_max,uv − β_uv uv̇ with the
/// maximum acceleration mapped to pixels, f_max,uv = f_max (fx, fy) / |Δz|, and
/// A = diag(a_u,set (Δz/fx)², a_v,set (Δz/fy)²).
struct ImagePolicy {
  Eigen::Vector2d uv_goal_px = Eigen::Vector2d::Zero();
  double f_max_mps2 = 8.0;
  double beta_uv = 5.0;   ///< 1/s; 0 switches the damper off
  double a_u_set = 1.0;   ///< metric as set (eq. 3.17)
  double a_v_set = 1.0;
  double fx_px = 1140.0;
  double fy_px = 1140.0;
  SoftNormalization soft{640.0, 0.05};

  /// `height_m` is |Δz| (> 0; the image map's clamped depth).
  Rmp<2> evaluate(const Eigen::Vector2d& uv_px, const Eigen::Vector2d& uv_dot_pxps,
                  double height_m) const {
    Rmp<2> r;
    const Eigen::Vector2d dir = soft(Eigen::Vector2d(uv_goal_px - uv_px));
    const double f_max_per_m = f_max_mps2 / height_m;  // f_max in pixels: f_max fx / |Δz|
    r.f(0) = dir(0) * fx_px * f_max_per_m - beta_uv * uv_dot_pxps(0);  // eq. 3.15
    r.f(1) = dir(1) * fy_px * f_max_per_m - beta_uv * uv_dot_pxps(1);
    const double su = height_m / fx_px;  // eq. 3.17
    const double sv = height_m / fy_px;
    r.A(0, 0) = su * su * a_u_set;
    r.A(1, 1) = sv * sv * a_v_set;
    return r;
  }
  /// Eq. 3.22 weight from the metric as set.
  double weight() const { return 0.5 * (a_u_set + a_v_set); }
};

/// Eq. 3.18/3.19: f_d2g = min(α/d_gnd − β ḋ_gnd, f_max), A = [a_d2g].
/// d_gnd is clamped to ≥ min_distance_m so that touching or being below the
/// ground gives the capped f_max (up) rather than ∞ or a push downwards.
struct GroundPolicy {
  double alpha = 3.0;       ///< m²/s²
  double beta = 0.5;        ///< 1/s
  double f_max_mps2 = 8.0;
  double a_d2g = 1.0;
  double min_distance_m = 1e-3;

  Rmp<1> evaluate(double d_gnd_m, double d_gnd_dot_mps) const {
    Rmp<1> r;
    const double d = d_gnd_m > min_distance_m ? d_gnd_m : min_distance_m;  // NaN → clamp
    const double f = alpha / d - beta * d_gnd_dot_mps;
    r.f(0) = f < f_max_mps2 ? f : f_max_mps2;  // eq. 3.18 with its cap
    r.A(0, 0) = a_d2g;                         // eq. 3.19
    return r;
  }
};

}  // namespace rmpcatch::rmp
