#pragma once
// What the carrier knows of the target, fed by its sensors and read by pilots
// and metrics: the camera's target estimator (every delivered detection, at
// the carrier pose of its frame), the designation track of an external cue
// (decoys.designation_std_m; docs/DYNAMICS.md) or the designated track of the
// ground cue sensor's track manager (cue.*, CueTracker), and the association that picks
// the target among a frame's candidates when decoys are in view. It knows no
// flight, world or sensor: detections, poses and reports come in, tracks go out.
#include <memory>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/estimation/cue_tracker.hpp"
#include "rmpcatch/estimation/designation_track.hpp"
#include "rmpcatch/estimation/params.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"

namespace rmpcatch::estimation {

struct TargetFeedParams {
  bool run_estimator = true;  ///< false: no camera estimator (tracks have status kNone)
  EstimatorParams estimator;  ///< its sensor-noise model already that of the flight's camera
  CameraIntrinsics intrinsics;  ///< the nominal camera the detections are in
  bool designation = false;   ///< an external cue reports the target's position
  DesignationTrackParams designation_track;
  /// The ground cue sensor's scans go to a track manager whose designated
  /// track is the designation (exclusive with `designation`).
  bool cue = false;
  CueTrackerParams cue_tracker;
  /// Until the cue's first designation, and at most until this time, the
  /// target counts as found (designationFresh): the cue needs a few scans to
  /// confirm a track, s.
  double cue_acquire_s = 5.0;
  /// A designation report at most this old keeps the target found (outcome.lost_after_s), s.
  double designation_fresh_s = 1.0;
};

class TargetFeed {
 public:
  explicit TargetFeed(const TargetFeedParams& params);

  /// A delivered camera detection with the carrier's pose at its frame time
  /// (the latency is in t - det.t_s); invalid ones change nothing.
  void onDetection(const Detection& det, const CarrierState& frame_pose);
  /// A designation report at t_s: into the designation track. A valid camera
  /// track that disagrees with it (squared Mahalanobis distance, both position
  /// covariances, beyond the 99.9 % chi-square quantile of 3 dof) was taken
  /// from a decoy: it is dropped (reacquisitions()).
  void onDesignation(double t_s, const Vec3& p_world);
  /// A cue scan: into the track manager. When its designated track got a
  /// report, a valid camera track that disagrees with it is dropped as above.
  void onCueScan(const CueScan& scan);
  /// Of a frame's candidates (the target's own detection first, then the
  /// decoys'), the one taken for the target; an invalid detection when none is.
  Detection associate(const std::vector<Detection>& candidates, const CarrierState& camera_pose, double t_s);

  /// The estimate predicted to t_s, what pilots get: the camera track or, while
  /// it has none, the designation track when fresh; status kNone without either.
  TargetTrack track(double t_s) const { return estimate(t_s, false); }
  /// The same without the full covariance (TargetEstimator::trackMean).
  TargetTrack trackMean(double t_s) const { return estimate(t_s, true); }
  /// A designation report at most designation_fresh_s old; with the cue: a
  /// designated track (the track manager deletes stale ones), or no
  /// designation yet before cue_acquire_s.
  bool designationFresh(double t_s) const;
  /// The cue's track manager; null without the cue.
  const CueTracker* cue() const { return cue_.get(); }

  const TargetEstimator* estimator() const { return estimator_.get(); }
  long decoyFrames() const { return decoy_frames_; }      ///< frames associated to a decoy
  long reacquisitions() const { return reacquisitions_; }  ///< camera tracks dropped by the designation

 private:
  TargetTrack estimate(double t_s, bool mean_only) const;
  TargetTrack designationTrack(double t_s) const;
  TargetTrack cueTrack(double t_s) const;
  /// The camera track disagrees with a designation at (p, P) at t: drop it.
  void dropIfDisagreeing(double t_s, const Vec3& p, const Mat3& P);
  TargetFeedParams params_;
  std::unique_ptr<TargetEstimator> estimator_;
  std::unique_ptr<DesignationTrack> designation_;
  std::unique_ptr<CueTracker> cue_;
  long decoy_frames_ = 0;
  long reacquisitions_ = 0;
};

}  // namespace rmpcatch::estimation
