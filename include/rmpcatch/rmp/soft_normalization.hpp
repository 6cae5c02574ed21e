#pragma once
// Soft normalisation (thesis eq. 3.20): s(x) = x / h(|x|),
// h(z) = z + σ c log(1 + exp(-2 c z / σ)). |s| rises smoothly from 0 and
// flattens to 1 once |x| is well past σ.
#include <Eigen/Core>

#include <cmath>

namespace rmpcatch::rmp {

struct SoftNormalization {
  double sigma = 1.0;  ///< where the function flattens (units of x); > 0
  double c = 0.5;      ///< steepness; > 0

  /// h(z), overflow-safe for every finite z: log(1 + e^t) is written as
  /// max(t, 0) + softplusNeg(|t|), so exp never sees a positive argument.
  /// h(0) = σ c ln 2 > 0, so s(0) = 0 and s is finite everywhere.
  double h(double z) const {
    const double t = -(2.0 * c / sigma) * z;  // the division does not wait for z
    const double pos = t > 0.0 ? t : 0.0;
    return z + sigma * c * (pos + softplusNeg(std::fabs(t)));
  }

  /// log(1 + e^-a) for a ≥ 0. Below a = 1/4 (the image policy's usual range:
  /// errors under 1600 px) its Taylor series about 0 through a¹⁰, whose
  /// truncation error is below 2e-14; elsewhere log(1 + exp(-a)), whose
  /// absolute error (~1e-16) is far below h's own scale σ c ln 2. Both are
  /// faster than log1p in the planner's loop.
  static double softplusNeg(double a) {
    if (a < 0.25) {
      const double a2 = a * a;
      const double a4 = a2 * a2;
      // ln2 − a/2 + a²/8 − a⁴/192 + a⁶/2880 − 17a⁸/645120 + 31a¹⁰/14515200
      const double lo = 0.69314718055994530942 - 0.5 * a + 0.125 * a2;
      const double hi = (-1.0 / 192.0 + a2 * (1.0 / 2880.0)) +
                        a4 * (-17.0 / 645120.0 + a2 * (31.0 / 14515200.0));
      return lo + a4 * hi;
    }
    return std::log(1.0 + std::exp(-a));
  }

  /// Scalar s(x).
  double operator()(double x) const { return x / h(std::fabs(x)); }

  /// Vector s(x) = x / h(‖x‖). A norm that overflows (|x| ~ 1e154 and up) is
  /// recomputed with Eigen's scaled norm.
  template <int N>
  Eigen::Matrix<double, N, 1> operator()(const Eigen::Matrix<double, N, 1>& x) const {
    double z = x.norm();
    if (!std::isfinite(z)) z = x.stableNorm();
    return x * (1.0 / h(z));
  }
};

}  // namespace rmpcatch::rmp
