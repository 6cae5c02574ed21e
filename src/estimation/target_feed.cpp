#include "rmpcatch/estimation/target_feed.hpp"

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

// Of the valid candidates, the one nearest the track's prediction (Mahalanobis,
// with the sensor noise at the candidate). Without a valid camera track: with a
// designation, the one nearest the designation track's prediction, if inside
// its gate; without one, the one that looks closest (smallest size-based range).
Detection TargetFeed::associate(const std::vector<Detection>& candidates, const CarrierState& pose, double t) {
  const TargetTrack tr = estimator_ ? estimator_->track(t) : TargetTrack{};
  const bool designated = designation_ != nullptr;
  Vec3 prior_p = tr.p_world;
  Mat3 prior_P = tr.covariance.topLeftCorner<3, 3>();
  if (designated && !tr.valid()) {
    prior_p = designation_->position(t);
    prior_P = designation_->positionCovariance(t);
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
  return designation_ && designation_->initialised() && t - designation_->lastReport_s() <= params_.designation_fresh_s;
}

TargetTrack TargetFeed::estimate(double t_s, bool mean_only) const {
  if (!estimator_) {
    TargetTrack none;
    none.t_s = t_s;
    return none;
  }
  const TargetTrack tr = mean_only ? estimator_->trackMean(t_s) : estimator_->track(t_s);
  return !tr.valid() && designationFresh(t_s) ? designationTrack(t_s) : tr;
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
