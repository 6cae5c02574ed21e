#pragma once
// The target estimator: an interacting-multiple-model (IMM) filter over the
// target's world-frame position, velocity and acceleration, fed by camera
// detections and the carrier pose at each frame time (docs/ESTIMATION.md).
//
// State (12): p (3), v (3), a (3), η (3) — η is the unit Gauss–Markov state of
// the SPEC camera noise on the camera's x, y, z axes, so that the noise's 0.5 s
// correlation is modelled instead of being mistaken for target motion.
//
// Time: the filter's time is that of its newest accepted measurement; track(t)
// predicts to any t without changing the filter. Measurements older than the
// newest one (camera latency, reordering) are put in time order within a short
// history and the later ones re-run.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/estimation/measurement.hpp"
#include "rmpcatch/estimation/params.hpp"

namespace rmpcatch::estimation {

inline constexpr int kStateDim = 12;
using StateVec = Eigen::Matrix<double, kStateDim, 1>;
using StateCov = Eigen::Matrix<double, kStateDim, kStateDim>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

enum class TrackStatus {
  kNone,      ///< never initialised, or reset()
  kTracking,  ///< a track exists and is fresh
  kLost,      ///< no accepted update for lost_after_s, or the position std is too large
};

/// The estimate at one time.
struct TargetTrack {
  double t_s = 0.0;
  TrackStatus status = TrackStatus::kNone;
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  Vec3 a_world = Vec3::Zero();
  /// Covariance of (p, v, a), world frame.
  Mat9 covariance = Mat9::Zero();
  std::array<double, kMaxModels> model_probability{};
  int n_models = 0;
  double time_since_update_s = 0.0;  ///< since the newest accepted measurement
  /// sqrt of the largest eigenvalue of the position covariance, m.
  double position_std_m = 0.0;

  bool valid() const { return status == TrackStatus::kTracking; }
};

/// What update() did with a measurement.
enum class UpdateResult {
  kInitialised,  ///< started (or restarted) the track
  kAccepted,     ///< used
  kGated,        ///< rejected by the innovation gate (counted)
  kTooOld,       ///< older than the history: dropped (counted)
  kInvalid,      ///< Detection::valid was false or the point not in front of the camera
};

/// Running counts since construction (or reset()).
struct EstimatorCounters {
  std::uint64_t accepted = 0;
  std::uint64_t gated = 0;
  std::uint64_t initialisations = 0;  ///< the first one included
  std::uint64_t too_old = 0;
  std::uint64_t invalid = 0;
  std::uint64_t replays = 0;  ///< measurements re-run after a delayed one
};

class TargetEstimator {
 public:
  /// Throws std::invalid_argument (validate()) on bad parameters and
  /// rmpcatch::CameraError on bad intrinsics.
  TargetEstimator(const EstimatorParams& params, const CameraIntrinsics& intrinsics);

  /// Feeds one detection; `camera_pose` is the carrier pose at det.t_s.
  UpdateResult update(const Detection& det, const CarrierState& camera_pose);

  /// The estimate at t_s (predicted from the newest state at or before t_s;
  /// within the history, also for a t_s before the newest measurement). Does
  /// not change the filter. status kNone when there is no track.
  TargetTrack track(double t_s) const;
  /// track(t_s) without the full covariance propagation, for samplers that need
  /// the estimate and its status only (the flight's metrics at 100 Hz): p, v, a,
  /// the model probabilities and time_since_update_s are bit-identical to
  /// track(t_s); position_std_m comes from the position block alone (equal to
  /// track's to rounding; status follows it); covariance is left zero. About a
  /// fifth of track()'s cost.
  TargetTrack trackMean(double t_s) const;

  /// Forgets the track (the next detection initialises a new one); counters kept.
  void reset();

  EstimatorCounters counters() const;
  /// Normalised innovation squared of the newest accepted update (3 dof), and its
  /// time; NaN before the first.
  double lastNis() const { return state_.last_nis; }
  double lastUpdateTime() const { return state_.t_last_accept_s; }
  const EstimatorParams& params() const { return params_; }

  /// The full 12-dimensional combined estimate at the filter time (tests).
  void combinedState(StateVec& x, StateCov& P) const;

 private:
  struct ModelFilter {
    StateVec x = StateVec::Zero();
    StateCov P = StateCov::Identity();
  };
  /// Everything the filter carries from one measurement to the next.
  struct FilterState {
    bool initialised = false;
    double t_s = 0.0;
    std::array<ModelFilter, kMaxModels> models{};
    std::array<double, kMaxModels> mu{};
    double t_last_accept_s = 0.0;
    int consecutive_rejections = 0;
    double last_nis = 0.0;
    // Counts that a re-run recomputes (they depend on the measurement order).
    std::uint64_t accepted = 0, gated = 0, initialisations = 0;
  };
  struct HistoryEntry {
    Detection det;
    CarrierState pose;
    FilterState after;  ///< the filter right after this measurement
  };
  /// Mixed and predicted models at t_s, and the predicted model probabilities.
  struct Prediction {
    std::array<ModelFilter, kMaxModels> models{};
    std::array<double, kMaxModels> c{};
    StateVec x = StateVec::Zero();
    StateCov P = StateCov::Zero();
  };

  /// The IMM mixing over dt: predicted model probabilities c, mixing weights
  /// w[j][i] and each model's mixed mean x0[j] (shared by both predictions).
  struct Mixing {
    std::array<double, kMaxModels> c{};
    double w[kMaxModels][kMaxModels] = {};
    std::array<StateVec, kMaxModels> x0{};
  };
  void mix(const FilterState& s, double dt, Mixing& m) const;
  void predict(const FilterState& s, double t_s, Prediction& out) const;
  const FilterState& stateFor(double t_s) const;
  TargetTrack trackMeanFrom(const FilterState& s, double t_s) const;
  TargetTrack noTrack(double t_s) const;  ///< status kNone at t_s
  TargetTrack finishTrack(const FilterState& s, double t_s, const StateVec& x, const Mat3& P_pos,
                          const std::array<double, kMaxModels>& c) const;
  UpdateResult process(FilterState& s, const Detection& det, const CarrierState& pose) const;
  void initialise(FilterState& s, const PositionMeasurement& z) const;
  TargetTrack trackFrom(const FilterState& s, double t_s) const;
  /// sqrt of the largest eigenvalue of a position covariance block.
  static double largestPositionStd(const Mat3& P_pos);

  EstimatorParams params_;
  CameraIntrinsics intrinsics_;
  int n_models_ = 0;
  std::array<double, kMaxModels> mean_sojourn_s_{};
  double gate_threshold_ = 0.0;

  FilterState state_;
  FilterState base_;  ///< the filter before the oldest history entry
  double base_newest_t_s_;  ///< the newest measurement time folded into base_
  std::deque<HistoryEntry> history_;
  std::uint64_t too_old_ = 0, invalid_ = 0, replays_ = 0;
};

}  // namespace rmpcatch::estimation
