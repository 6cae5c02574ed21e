#pragma once
// Carrier odometry as the carrier's own state estimator would report it (issue
// 10; docs/DYNAMICS.md "Imperfect sensing"): the true state plus white noise
// and a bias that random-walks, on position, velocity, attitude (a small
// rotation in the body frame) and body rates. Controller, pilot and target
// estimator see this; metrics keep the truth. Seeded; one sample per call.
#include <cstdint>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::perception {

struct OdometryNoiseParams {
  bool enabled = false;
  // White noise, std per sample (the samples come at the physics rate).
  double position_std_m = 0.02;
  double velocity_std_mps = 0.05;
  double attitude_std_rad = 0.5 * M_PI / 180.0;
  double rate_std_radps = 0.01;
  // Bias random walks: std of the bias after 1 s grows as walk * sqrt(t).
  double position_walk_m_per_sqrt_s = 0.01;
  double velocity_walk_mps_per_sqrt_s = 0.005;
  double attitude_walk_rad_per_sqrt_s = 0.05 * M_PI / 180.0;
  double rate_walk_radps_per_sqrt_s = 0.001;
};

class OdometryNoise {
 public:
  OdometryNoise(const OdometryNoiseParams& params, std::uint64_t seed);
  /// The measured state for `truth`, `dt_s` after the previous call (the bias
  /// walks over dt_s; the first call starts the biases at 0). Disabled: truth.
  CarrierState measure(const CarrierState& truth, double dt_s);
  const Vec3& positionBias() const { return b_p_; }
  const Vec3& velocityBias() const { return b_v_; }
  const Vec3& attitudeBias() const { return b_att_; }
  const Vec3& rateBias() const { return b_w_; }

 private:
  Vec3 normal3();
  OdometryNoiseParams p_;
  Rng rng_;
  Vec3 b_p_ = Vec3::Zero(), b_v_ = Vec3::Zero(), b_att_ = Vec3::Zero(), b_w_ = Vec3::Zero();
};

/// Random detection dropouts: a two-state (Gilbert–Elliott) chain over camera
/// frames, so that a fraction `rate` of the frames is lost on average, in
/// bursts of `mean_burst_frames` on average (1 = independent losses).
struct DropoutParams {
  double rate = 0.0;               ///< long-run fraction of frames lost, [0, 1)
  double mean_burst_frames = 1.0;  ///< mean length of a run of lost frames, >= 1
};

class Dropouts {
 public:
  Dropouts(const DropoutParams& params, std::uint64_t seed);
  /// Is this frame lost? Advances the chain by one frame.
  bool drop();

 private:
  DropoutParams p_;
  Rng rng_;
  bool bad_ = false;
  bool started_ = false;
};

}  // namespace rmpcatch::perception
