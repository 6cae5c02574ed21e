#pragma once
// Parameters of the target estimator (docs/ESTIMATION.md). Plain structs with the
// defaults documented beside each field; validate() checks every field against
// the ranges stated once in `limits`.
#include <vector>

#include "rmpcatch/common/range.hpp"

namespace rmpcatch::estimation {

/// The motion models the IMM can run (per world axis, the state is p, v, a).
enum class MotionModelKind {
  /// Nearly constant velocity: white acceleration of PSD q (m²/s³) drives v;
  /// the acceleration state is reset to zero at every prediction.
  kConstantVelocity,
  /// Nearly constant acceleration (Wiener-process acceleration): white jerk of
  /// PSD q (m²/s⁵) drives a.
  kConstantAcceleration,
};

struct MotionModelParams {
  MotionModelKind kind = MotionModelKind::kConstantVelocity;
  /// Process-noise PSD per world axis: m²/s³ (constant velocity) or m²/s⁵
  /// (constant acceleration).
  double process_noise_psd = 0.5;
  /// Mean time the target stays in this model (continuous-time Markov chain):
  /// over dt it stays with probability exp(-dt / mean_sojourn_s) and otherwise
  /// switches to one of the other models, uniformly.
  double mean_sojourn_s = 5.0;
  /// Model probability at initialisation (normalised over the models).
  double initial_probability = 1.0;
};

/// The filter's model of the SPEC "Sensing noise" (thesis §4.1.1): a unit
/// Gauss–Markov state η per camera axis, scaled to z·std_px/f laterally and to
/// |D f / (e + f D / z) − z| in depth. The defaults equal perception::NoiseParams.
struct SensorNoiseModel {
  double std_px = 3.0;               ///< stationary std of u and v, px (0 allowed: white noise only)
  double size_error_px = 3.0;        ///< size error e behind the depth std, px
  double target_size_m = 0.4;        ///< D, m
  /// Correlation time τ of η, s. 0 treats the noise as white (the η states are
  /// then re-drawn every frame): a deliberately wrong model for comparison.
  double correlation_time_s = 0.5;
  /// White noise added to the coloured one, px (lateral) — covers what the SPEC
  /// model leaves out: rendering quantisation, the linearisation of the noise
  /// gain about the predicted depth.
  double white_std_px = 0.3;
  /// White depth noise as a fraction of the SPEC depth std.
  double white_depth_fraction = 0.05;
  /// The carrier's own pose error per frame (white parts of its odometry noise,
  /// docs/DYNAMICS.md): position std, m, and attitude std, rad (a small body-frame
  /// rotation moves the measured point by δθ × p). 0 = a perfectly known pose (SPEC).
  double pose_position_std_m = 0.0;
  double pose_attitude_std_rad = 0.0;
};

struct EstimatorParams {
  SensorNoiseModel noise;
  /// The IMM's models (1 to kMaxModels). Defaults, three constant-velocity
  /// models: quiet (q = 0.005 m²/s³: straight flight), random (q = 0.6 m²/s³:
  /// the SPEC random path, whose heading random walk is a white lateral
  /// acceleration of PSD ≈ 0.37 m²/s³ horizontally at 4 m/s) and manoeuvre
  /// (q = 15 m²/s³, short sojourn: a sudden turn is a velocity step). Chosen
  /// on exploration seeds of the test generator (100–129, 300–349); the tests'
  /// own seeds (7000–8299) were seen while writing them, so they are no blind
  /// hold-out (docs/ESTIMATION.md).
  std::vector<MotionModelParams> models = {
      {MotionModelKind::kConstantVelocity, 0.005, 2.0, 0.8},
      {MotionModelKind::kConstantVelocity, 0.6, 4.0, 0.1},
      {MotionModelKind::kConstantVelocity, 15.0, 0.5, 0.1},
  };
  /// Residual std of the acceleration state in constant-velocity models, m/s²
  /// (keeps the covariance positive definite when a is reset to zero).
  double cv_acceleration_std_m_s2 = 0.05;

  /// Prior std of each velocity component at initialisation (the first
  /// detection gives position only), m/s. 3 m/s covers targets up to ~5 m/s.
  double init_velocity_std_m_s = 3.0;
  /// Prior std of each acceleration component at initialisation, m/s².
  double init_acceleration_std_m_s2 = 1.0;

  /// Probability mass of the innovation gate (chi-square, 3 dof): a measurement
  /// whose combined innovation lies outside is counted and rejected.
  double gate_probability = 0.9999;
  /// Extra std added to each axis of the innovation covariance for the gate
  /// only, m: a sudden manoeuvre (a 90° turn at 4 m/s moves the target 0.19 m
  /// off the prediction per frame against ~3 cm of lateral noise) must not be
  /// mistaken for an outlier, while a 10 m jump still is. The NIS and the update
  /// use the model's own innovation covariance.
  double gate_extra_std_m = 0.5;
  /// This many consecutive gated measurements re-initialise the track from the
  /// latest one (the track has followed something that is not the target).
  int reinit_after_rejections = 15;

  /// Time span of the state history kept for delayed measurements, s: a
  /// measurement up to this much older than the newest one is inserted in time
  /// order and the later ones re-run; older ones are rejected as too old.
  double history_s = 0.5;

  /// The track is lost when no measurement was accepted for longer than this, s.
  double lost_after_s = 2.0;
  /// ... or when the largest position std (sqrt of the largest eigenvalue of the
  /// position covariance) exceeds this, m.
  double lost_position_std_m = 4.0;
};

/// The most models an IMM may run (fixed-size storage, no allocation per update).
inline constexpr int kMaxModels = 4;

namespace limits {
inline const Range kPositive = Range::above(0.0);
inline const Range kNonNegative = Range::atLeast(0.0);
inline const Range kProbability = Range::open(0.0, 1.0);
inline const Range kModelCount = Range::closed(1.0, static_cast<double>(kMaxModels));
inline const Range kRejections = Range::atLeast(1.0);
}  // namespace limits

/// Throws std::invalid_argument naming the first field out of range and the
/// allowed range, e.g. "estimator params: models[1].mean_sojourn_s must be in (0, inf)".
void validate(const EstimatorParams& params);

}  // namespace rmpcatch::estimation
