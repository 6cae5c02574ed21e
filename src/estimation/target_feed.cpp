#include "rmpcatch/estimation/target_feed.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "rmpcatch/estimation/chi_square.hpp"
#include "rmpcatch/estimation/measurement.hpp"

namespace rmpcatch::estimation {

namespace {
double gate999() {
  static const double kGate = chiSquareQuantile(0.999, 3.0);
  return kGate;
}
}  // namespace

TargetFeed::TargetFeed(const TargetFeedParams& params) : params_(params) {
  if (params_.run_estimator) estimator_ = std::make_unique<TargetEstimator>(params_.estimator, params_.intrinsics);
  if (params_.designation) designation_ = std::make_unique<DesignationTrack>(params_.designation_track);
  if (params_.cue) cue_ = std::make_unique<CueTracker>(params_.cue_tracker);
}

void TargetFeed::onDetection(const Detection& det, const CarrierState& frame_pose) {
  if (det.valid && estimator_) estimator_->update(det, frame_pose);
}

void TargetFeed::onDesignation(double t, const Vec3& p_world) {
  if (!designation_) return;
  const bool first = !designation_->initialised();
  designation_->update(t, p_world);
  if (first || !estimator_) return;
  const TargetTrack tr = estimator_->track(t);
  if (!tr.valid()) return;
  if (designation_->distance2(t, tr.p_world, tr.covariance.topLeftCorner<3, 3>()) > gate999()) {
    estimator_->reset();
    ++reacquisitions_;
  }
}

void TargetFeed::onCueScan(const CueScan& scan) {
  if (!cue_) return;
  const CueTrack* before = cue_->designated();
  const int before_id = before ? before->id : 0;
  cue_->onScan(scan);
  const CueTrack* d = cue_->designated();
  // As with the designation: a camera track that leaves the designated track
  // is dropped at the track's reports (not at the report that designated it).
  if (!d || d->id != before_id || !cue_->designatedUpdated() || !estimator_) return;
  const TargetTrack tr = estimator_->track(scan.t_s);
  if (!tr.valid()) return;
  Vec3 p, v;
  Mat6 P;
  cue_->predict(*d, scan.t_s, p, v, P);
  const Mat3 S = P.topLeftCorner<3, 3>() + tr.covariance.topLeftCorner<3, 3>();
  const Vec3 nu = tr.p_world - p;
  if (nu.dot(S.ldlt().solve(nu)) > gate999()) {
    estimator_->reset();
    ++reacquisitions_;
  }
}

// Of the valid candidates, the one nearest the track's prediction (Mahalanobis,
// with the sensor noise at the candidate). Without a valid camera track: with a
// designation, the one nearest the designation track's prediction, if inside
// its gate; without one, the one that looks closest (smallest size-based range).
Detection TargetFeed::associate(const std::vector<Detection>& candidates, const CarrierState& pose, double t) {
  const TargetTrack tr = estimator_ ? estimator_->track(t) : TargetTrack{};
  const CueTrack* cue_track = cue_ ? cue_->designated() : nullptr;
  const bool designated = designation_ != nullptr || cue_track != nullptr;
  Vec3 prior_p = tr.p_world;
  Mat3 prior_P = tr.covariance.topLeftCorner<3, 3>();
  if (designated && !tr.valid()) {
    if (designation_) {
      prior_p = designation_->position(t);
      prior_P = designation_->positionCovariance(t);
    } else {
      Vec3 v;
      Mat6 P;
      cue_->predict(*cue_track, t, prior_p, v, P);
      prior_P = P.topLeftCorner<3, 3>();
    }
  }
  const bool use_prior = tr.valid() || designated;
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Detection& c = candidates[i];
    if (!c.valid) continue;
    const double score =
        use_prior ? associationDistance2(prior_p, prior_P, c, pose, params_.intrinsics, params_.estimator.noise) : c.d_m;
    if (score < best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  // Matched to the designation: only inside its gate (with a valid camera
  // track, the estimator's own gate decides).
  if (designated && !tr.valid() && best >= 0 && best_score > gate999()) best = -1;
  if (best > 0) ++decoy_frames_;
  if (best >= 0) return candidates[static_cast<std::size_t>(best)];
  Detection none = candidates.front();
  none.valid = false;
  return none;
}

bool TargetFeed::designationFresh(double t) const {
  if (cue_) {
    // The track manager decides when a track is stale: it deletes it after
    // delete_after_misses scans without a report (with 2 Hz scans and 0.2 s of
    // latency one missed report already ages it 1.2 s).
    if (cue_->designated()) return true;
    return cue_->designations() == 0 && t <= params_.cue_acquire_s;
  }
  return designation_ && designation_->initialised() && t - designation_->lastReport_s() <= params_.designation_fresh_s;
}

TargetTrack TargetFeed::estimate(double t_s, bool mean_only) const {
  if (!estimator_) {
    TargetTrack none;
    none.t_s = t_s;
    return none;
  }
  const TargetTrack tr = mean_only ? estimator_->trackMean(t_s) : estimator_->track(t_s);
  if (tr.valid() || !designationFresh(t_s)) return tr;
  if (cue_) return cue_->designated() ? cueTrack(t_s) : tr;  // fresh before its first designation: nothing yet
  return designationTrack(t_s);
}

// The cue's designated track as a target estimate (no acceleration).
TargetTrack TargetFeed::cueTrack(double t) const {
  const CueTrack& d = *cue_->designated();
  TargetTrack out;
  out.t_s = t;
  out.status = TrackStatus::kTracking;
  Mat6 P;
  cue_->predict(d, t, out.p_world, out.v_world, P);
  out.covariance.topLeftCorner<6, 6>() = P;
  out.time_since_update_s = t - d.t_s;
  out.position_std_m = std::sqrt(
      Eigen::SelfAdjointEigenSolver<Mat3>(P.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
  return out;
}

// The designation track as a target estimate (no acceleration).
TargetTrack TargetFeed::designationTrack(double t) const {
  TargetTrack out;
  out.t_s = t;
  out.status = TrackStatus::kTracking;
  out.p_world = designation_->position(t);
  out.v_world = designation_->velocity();
  double pp, pv, vv;
  designation_->covariance(t, pp, pv, vv);
  out.covariance.topLeftCorner<3, 3>() = pp * Mat3::Identity();
  out.covariance.block<3, 3>(0, 3) = out.covariance.block<3, 3>(3, 0) = pv * Mat3::Identity();
  out.covariance.block<3, 3>(3, 3) = vv * Mat3::Identity();
  out.time_since_update_s = t - designation_->lastReport_s();
  out.position_std_m = std::sqrt(pp);
  return out;
}

}  // namespace rmpcatch::estimation
