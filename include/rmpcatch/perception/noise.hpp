#pragma once
// SPEC "Sensing noise" (thesis §4.1.1): a Gauss–Markov process on the target's
// camera-frame position, applied after either detector. x_C, y_C have the
// stationary std z_C·σ_px/f (σ_px = 3 px in the image); z_C has the std of a
// size-based range with a 3 px size error on a D = 0.4 m target:
// |D f / (3 + f D / z_C) - z_C|. Correlation time 0.5 s.
#include <cstdint>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::perception {

struct NoiseParams {
  bool enabled = true;
  double std_px = 3.0;               ///< stationary std of u and v
  double size_error_px = 3.0;        ///< size error behind the distance std
  double target_size_m = 0.4;        ///< D
  double correlation_time_s = 0.5;   ///< 0 → white noise
};

/// Stationary std of x_C and y_C at depth z_cam.
double lateralNoiseStdM(const NoiseParams& p, double f_px, double z_cam);
/// Stationary std of z_C at depth z_cam: |D f / (e + f D / z) - z|.
double depthNoiseStdM(const NoiseParams& p, double f_px, double z_cam);

class GaussMarkovNoise {
 public:
  /// `seed`: the flight's noise stream, e.g. deriveSeed(flight_seed, stream).
  GaussMarkovNoise(const NoiseParams& params, const CameraModel& camera, std::uint64_t seed);

  /// The noisy version of `raw` (a detection at raw.t_s). The process advances
  /// from the previous call's time on every call, valid or not, so the sequence
  /// depends only on the seed and the frame times. Invalid detections and
  /// disabled noise pass through unchanged.
  Detection apply(const Detection& raw);
  /// The process state (unit-variance, x/y/z), for tests.
  const Vec3& state() const { return eta_; }

 private:
  void advance(double t_s);
  NoiseParams p_;
  CameraModel camera_;
  Rng rng_;
  Vec3 eta_ = Vec3::Zero();
  double t_prev_s_ = 0.0;
  bool started_ = false;
};

}  // namespace rmpcatch::perception
