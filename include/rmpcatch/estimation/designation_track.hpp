#pragma once
// The track of an external sensor's designations of the target (a ground
// radar's position reports, docs/DYNAMICS.md "Decoys and data association"):
// a constant-velocity Kalman filter per world axis over position reports with
// white noise of a known standard deviation, the target's acceleration as
// white noise of spectral density accel_std² x 1 s (so a second of it adds
// accel_std² to the velocity variance). The flight matches camera candidates
// to its prediction before a camera track exists, and drops a camera track
// that disagrees with it.
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::estimation {

struct DesignationTrackParams {
  double position_std_m = 1.0;       ///< σ of one report, per axis, m (> 0)
  double initial_speed_std_mps = 5.0;  ///< σ of the velocity before the second report, per axis, m/s
  double accel_std_mps2 = 2.0;       ///< white-acceleration intensity, m/s² (√(q x 1 s))
};

class DesignationTrack {
 public:
  explicit DesignationTrack(const DesignationTrackParams& params) : params_(params) {}

  /// A report of the target's position at t_s (reports in time order).
  void update(double t_s, const Vec3& z_world);
  bool initialised() const { return initialised_; }
  /// The predicted position at t_s ≥ the last report's time, and its covariance.
  Vec3 position(double t_s) const;
  Mat3 positionCovariance(double t_s) const;
  /// The velocity estimate at the last report.
  Vec3 velocity() const { return v_; }
  /// The per-axis (p, v) covariance predicted to t_s: [pp, pv; pv, vv] (the axes are alike).
  void covariance(double t_s, double& pp, double& pv, double& vv) const { predicted(t_s - t_s_, pp, pv, vv); }
  double lastReport_s() const { return t_s_; }
  /// Squared Mahalanobis distance of a position p (with its own covariance P)
  /// from the prediction at t_s.
  double distance2(double t_s, const Vec3& p, const Mat3& P) const;

 private:
  /// Per-axis (p, v) covariance predicted dt ahead: [pp, pv; pv, vv].
  void predicted(double dt, double& pp, double& pv, double& vv) const;

  DesignationTrackParams params_;
  bool initialised_ = false;
  double t_s_ = 0.0;
  Vec3 p_ = Vec3::Zero(), v_ = Vec3::Zero();
  // The three axes are alike and independent: one 2x2 covariance for all.
  double pp_ = 0.0, pv_ = 0.0, vv_ = 0.0;
};

}  // namespace rmpcatch::estimation
