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
  /// max(t, 0) + log1p(e^-|t|), so exp never sees a positive argument.
  /// h(0) = σ c ln 2 > 0, so s(0) = 0 and s is finite everywhere.
  double h(double z) const {
    const double t = -2.0 * c * z / sigma;
    const double softplus = std::fmax(t, 0.0) + std::log1p(std::exp(-std::fabs(t)));
    return z + sigma * c * softplus;
  }

  /// Scalar s(x).
  double operator()(double x) const { return x / h(std::fabs(x)); }

  /// Vector s(x) = x / h(‖x‖). A norm that overflows (|x| ~ 1e154 and up) is
  /// recomputed with Eigen's scaled norm.
  template <int N>
  Eigen::Matrix<double, N, 1> operator()(const Eigen::Matrix<double, N, 1>& x) const {
    double z = x.norm();
    if (!std::isfinite(z)) z = x.stableNorm();
    return x / h(z);
  }
};

}  // namespace rmpcatch::rmp
