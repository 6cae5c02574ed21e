#pragma once
// The wind field of a flight (issue 10; docs/DYNAMICS.md): a mean wind, discrete
// "1 − cosine" gusts and Dryden turbulence (MIL-F-8785C forms), seeded, uniform
// in space (carrier and target feel the same wind at the same time). Advanced
// once per physics step. No MuJoCo: tested on its own (variance, spectrum).
//
// Turbulence, in the mean wind's axes (u along the mean wind's horizontal
// direction, v lateral, w up), frozen and carried past at V = max(|mean|, 1 m/s):
//   Φ_u(ω) = σ_u² (2 L_u / (π V)) / (1 + (L_u ω / V)²)
//   Φ_v(ω) = σ_v² (L_v / (π V)) (1 + 3 (L_v ω / V)²) / (1 + (L_v ω / V)²)²   (and w alike)
// one-sided in ω (rad/s), each integrating to σ². u is an Ornstein–Uhlenbeck
// process (time constant L_u/V); v and w are two cascaded first-order filters
// y = c (√3 x₁ + (1 − √3) x₂). Both are discretised exactly and start in their
// stationary distribution.
#include <array>
#include <cstdint>
#include <vector>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::sim {

/// w(t) = peak/2 (1 − cos(2π (t − start)/duration)) for start ≤ t ≤ start + duration.
struct GustParams {
  double start_s = 0.0;
  double duration_s = 2.0;
  Vec3 peak_mps = Vec3::Zero();
};

struct TurbulenceParams {
  bool enabled = false;
  /// Intensities σ (u, v, w), m/s. Default: "light" at 10 m (W20 = 7.7 m/s): σ_w = 0.1 W20, σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4.
  Vec3 sigma_mps = Vec3(1.46, 1.46, 0.77);
  /// Scale lengths L (u, v, w), m, at 10 m: L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (h in ft).
  Vec3 length_m = Vec3(67.6, 67.6, 10.0);
};

struct WindParams {
  Vec3 mean_mps = Vec3::Zero();
  std::vector<GustParams> gusts;
  TurbulenceParams turbulence;
  /// Any wind at all (false: the world's air is still, nothing is computed).
  bool enabled() const { return mean_mps != Vec3::Zero() || !gusts.empty() || turbulence.enabled; }
};

class WindField {
 public:
  WindField(const WindParams& params, std::uint64_t seed, double dt_s);
  /// The wind at the current time.
  const Vec3& velocity() const { return w_; }
  /// The turbulence part alone, in the wind axes (u, v, w).
  const Vec3& turbulenceWindAxes() const { return turb_; }
  double time_s() const { return static_cast<double>(k_) * dt_; }
  /// Advances one step of dt_s.
  void advance();
  /// The frozen-turbulence convection speed V.
  double convectionSpeed() const { return v_conv_; }

 private:
  void compose();
  WindParams p_;
  Rng rng_;
  double dt_;
  std::uint64_t k_ = 0;
  double v_conv_ = 1.0;
  Mat3 wind_axes_ = Mat3::Identity();  // columns: u, v, w directions in the world
  // u: OU; v, w: two states each.
  double a_u_ = 0.0, s_u_ = 0.0, x_u_ = 0.0;
  struct TwoState {
    double e = 0.0, T = 1.0, c = 0.0;  // e^{-dt/T}, T, output scale
    double l11 = 0.0, l21 = 0.0, l22 = 0.0;  // Cholesky of the step's noise covariance
    double x1 = 0.0, x2 = 0.0;
  };
  std::array<TwoState, 2> vw_{};
  Vec3 turb_ = Vec3::Zero();
  Vec3 w_ = Vec3::Zero();
};

/// How the wind displaces the target from its path (the target is a multicopter
/// holding its path): e'' = κ (w − e') − ω_n² e − 2 ζ ω_n e', e the offset from the path.
struct TargetWindResponse {
  double drag_per_s = 0.3;     ///< κ = drag / mass of the target, 1/s
  double hold_omega_rad_s = 1.0;  ///< ω_n of its position hold, rad/s
  double hold_damping = 1.0;      ///< ζ
};

class TargetDrift {
 public:
  explicit TargetDrift(const TargetWindResponse& r) : r_(r) {}
  /// Semi-implicit Euler step with the wind at the step's start.
  void advance(const Vec3& wind_world, double dt_s);
  const Vec3& offset() const { return e_; }
  const Vec3& velocity() const { return de_; }

 private:
  TargetWindResponse r_;
  Vec3 e_ = Vec3::Zero();
  Vec3 de_ = Vec3::Zero();
};

}  // namespace rmpcatch::sim
