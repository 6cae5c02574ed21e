#pragma once
// A recorded flight as a smooth curve (issue 23, target.path: recorded): a
// cubic smoothing spline per axis through the samples (Reinsch's penalised
// least squares: minimise sum_i |p_i - g(t_i)|^2 + lambda * int |g''(t)|^2 dt,
// natural end conditions), so that the position is C2: continuous velocity
// and a piecewise-linear, bounded acceleration, evaluated analytically. The
// smoothing is given as a frequency f_c: lambda = 1 / (h (2 pi f_c)^4) with h
// the mean sample interval, for which the fit's gain on a sine of frequency f
// sampled every h is about 1 / (1 + (f / f_c)^4) (half at f_c). The attitude,
// when the recording has one, is the samples' quaternions interpolated by
// slerp (it is only drawn). No files here: the experiments layer reads them.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::sim {

/// A natural cubic smoothing spline of one coordinate through (t_i, y_i).
class SmoothingSpline {
 public:
  /// t strictly increasing, at least 2 samples, all finite; lambda >= 0 (0 =
  /// the interpolating natural spline). Throws std::invalid_argument otherwise.
  SmoothingSpline(std::vector<double> t, const std::vector<double>& y, double lambda);
  /// Value, first and second derivative at t (clamped to [t_0, t_n-1]).
  double value(double t) const;
  double derivative(double t) const;
  double secondDerivative(double t) const;
  /// The fitted values g(t_i) and second derivatives g''(t_i) at the knots.
  const std::vector<double>& knotValues() const { return g_; }
  const std::vector<double>& knotSecondDerivatives() const { return m_; }
  const std::vector<double>& knots() const { return t_; }

 private:
  std::size_t interval(double t) const;
  std::vector<double> t_, g_, m_;
};

/// One recorded flight: times (s, any origin), positions (m) and optionally
/// attitudes (one per sample, or none).
struct Recording {
  std::vector<double> t_s;
  std::vector<Vec3> p;
  std::vector<Quat> q;  ///< empty, or one per sample (rotates the recorded frame into the recording's)
  std::string source;   ///< for messages: the file it came from
};

/// How the recorded attitude's frame maps to the target's body (x forward, y left, z up).
enum class RecordedFrame {
  kFlu,  ///< the recorded frame is the body's own (x forward, y left, z up)
  kRdf,  ///< x right, y down, z forward (an optical frame, e.g. the UZH-FPV ground truth)
};

class RecordedTrack {
 public:
  /// Fits the splines; smoothing_hz > 0 (see above). Throws std::invalid_argument
  /// for fewer than 2 samples, non-increasing or non-finite times or positions,
  /// a quaternion count that is neither 0 nor the sample count, or a zero quaternion.
  RecordedTrack(const Recording& rec, double smoothing_hz, RecordedFrame frame = RecordedFrame::kFlu);

  double startTime() const { return t0_; }
  double endTime() const { return t1_; }
  double duration() const { return t1_ - t0_; }
  std::size_t samples() const { return n_; }
  double lambda() const { return lambda_; }
  bool hasAttitude() const { return !q_.empty(); }

  /// The smoothed curve at recording time t (s, the recording's own clock; clamped).
  Vec3 position(double t) const;
  Vec3 velocity(double t) const;
  Vec3 acceleration(double t) const;
  /// The target body's attitude in the recording's frame at t (slerp between samples).
  Quat attitude(double t) const;
  /// The largest |acceleration| of the curve: its acceleration is linear between
  /// knots, so the largest norm is at a knot.
  double maxAcceleration() const;
  /// Distances |p_i - g(t_i)| of the samples from the curve: RMS and largest, m.
  double residualRms() const;
  double residualMax() const;

 private:
  std::size_t n_;
  double t0_, t1_, lambda_;
  std::vector<SmoothingSpline> axes_;
  std::vector<double> t_;
  std::vector<Vec3> p_;
  std::vector<Quat> q_;  // body attitude per sample, sign-continuous
};

}  // namespace rmpcatch::sim
