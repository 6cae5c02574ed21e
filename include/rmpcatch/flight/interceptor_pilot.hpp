#pragma once
// The interceptor profile's pilot (planner.profile: interceptor, pilot.kind: rmp):
// the interceptor planner (planner/interceptor.hpp) fed with a target
// prediction. The prediction comes from the pilot's own constant-velocity
// Kalman filter on the back-projected detections (TrackFilter below).
#include <memory>

#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/planner/interceptor.hpp"

namespace rmpcatch::flight {

/// A constant-velocity Kalman filter per world axis (state p, v; white
/// acceleration noise of spectral density q) on target positions. Predicts
/// through missing detections; a position farther than `gate_sigma` standard
/// deviations from the prediction is rejected; the track is dropped after
/// `drop_after_s` without an accepted measurement.
class TrackFilter {
 public:
  struct Params {
    double accel_psd = 2.0;       ///< q, (m/s²)²/Hz
    double noise_base_m = 0.05;   ///< measurement std = base + per_m · distance
    double noise_per_m = 0.03;
    double gate_sigma = 5.0;
    double drop_after_s = 3.0;
    double init_velocity_std_mps = 3.0;
  };
  explicit TrackFilter(const Params& p) : cfg_(p) {}
  void reset() { valid_ = false; }
  /// A measured target position at frame time t_s from distance d_m.
  void update(double t_s, const Vec3& z_world, double d_m);
  /// The track at time t (predicted, not stored); invalid without a track.
  planner::TargetPrediction predict(double t_s) const;
  bool valid() const { return valid_; }

 private:
  Params cfg_;
  bool valid_ = false;
  double t_s_ = 0.0;
  double t_last_update_s_ = 0.0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  // Per axis covariance [[Ppp, Ppv], [Ppv, Pvv]].
  Eigen::Vector3d Ppp_ = Eigen::Vector3d::Zero(), Ppv_ = Eigen::Vector3d::Zero(), Pvv_ = Eigen::Vector3d::Zero();
};

class InterceptorPilot : public Pilot {
 public:
  explicit InterceptorPilot(const FlightParams& params);
  explicit InterceptorPilot(const FlightParams& params, std::string kind);
  std::string kind() const override { return kind_; }
  bool usesCamera() const override { return true; }
  void reset(const PilotSetup& setup) override;
  bool plan(const PilotInput& input, Trajectory& out) override;
  int mode() const override;
  std::string modeName() const override;
  std::vector<std::string> logColumns() const override;
  void logValues(std::vector<double>& out) const override;

  const planner::InterceptorPlanner& planner() const { return *planner_; }
  const planner::TargetPrediction& lastPrediction() const { return prediction_; }

 private:
  std::string kind_;
  planner::InterceptorParams params_;
  bool catching_;
  CameraIntrinsics camera_;
  std::unique_ptr<planner::InterceptorPlanner> planner_;
  TrackFilter filter_;
  planner::TargetPrediction prediction_;
};

}  // namespace rmpcatch::flight
