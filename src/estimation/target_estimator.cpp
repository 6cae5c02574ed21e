#include "rmpcatch/estimation/target_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/estimation/chi_square.hpp"
#include "rmpcatch/estimation/motion_model.hpp"

namespace rmpcatch::estimation {

namespace {

using Mat3x12 = Eigen::Matrix<double, 3, kStateDim>;
using Mat12x3 = Eigen::Matrix<double, kStateDim, 3>;

constexpr int kP = 0, kV = 3, kA = 6, kEta = 9;  // state offsets

/// Measurement Jacobian z = p + G η (+ white): H = [I 0 0 G].
Mat3x12 measurementJacobian(const Mat3& G) {
  Mat3x12 H = Mat3x12::Zero();
  H.block<3, 3>(0, kP).setIdentity();
  H.block<3, 3>(0, kEta) = G;
  return H;
}

void symmetrise(StateCov& P) { P = 0.5 * (P + P.transpose()).eval(); }

/// One model's Kalman update of (x, P) with z = H x + white noise of covariance
/// W (Joseph form: stays symmetric positive definite in floating point); returns
/// the measurement's log-likelihood under that model.
double kalmanUpdate(StateVec& x, StateCov& P, const Vec3& z, const Mat3x12& H, const Mat3& W) {
  const Vec3 nu = z - H * x;
  const Mat3 S = H * P * H.transpose() + W;
  const Eigen::LLT<Mat3> llt(S);
  const Mat12x3 PHt = P * H.transpose();
  const Mat12x3 K = llt.solve(PHt.transpose()).transpose();
  x += K * nu;
  const StateCov IKH = StateCov::Identity() - K * H;
  P = IKH * P * IKH.transpose() + K * W * K.transpose();
  symmetrise(P);
  const Mat3 L = llt.matrixL();
  const double log_det = 2.0 * L.diagonal().array().log().sum();
  return -0.5 * (nu.dot(llt.solve(nu)) + log_det + 3.0 * std::log(2.0 * M_PI));
}

/// The M model probabilities after an update: mu_j ∝ Λ_j c_j (shifted by the
/// largest log-likelihood), each floored at 1e-12 (a floor keeps every model
/// reachable after a long quiet stretch), normalised.
void modelProbabilities(const double* c, const double* log_like, int M, double* mu) {
  double max_ll = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < M; ++j) max_ll = std::max(max_ll, log_like[j]);
  double sum = 0.0;
  for (int j = 0; j < M; ++j) {
    mu[j] = c[j] * std::exp(log_like[j] - max_ll);
    sum += mu[j];
  }
  for (int j = 0; j < M; ++j) mu[j] = std::max(sum > 0.0 ? mu[j] / sum : 1.0 / M, 1e-12);
  sum = 0.0;
  for (int j = 0; j < M; ++j) sum += mu[j];
  for (int j = 0; j < M; ++j) mu[j] /= sum;
}

}  // namespace

TargetEstimator::TargetEstimator(const EstimatorParams& params, const CameraIntrinsics& intrinsics)
    : params_(params), intrinsics_(intrinsics), base_newest_t_s_(-std::numeric_limits<double>::infinity()) {
  validate(params_);
  validateIntrinsics(intrinsics_);
  n_models_ = static_cast<int>(params_.models.size());
  for (int j = 0; j < n_models_; ++j) mean_sojourn_s_[j] = params_.models[j].mean_sojourn_s;
  gate_threshold_ = chiSquareQuantile(params_.gate_probability, 3.0);
}

EstimatorCounters TargetEstimator::counters() const {
  EstimatorCounters c;
  c.accepted = state_.accepted;
  c.gated = state_.gated;
  c.initialisations = state_.initialisations;
  c.too_old = too_old_;
  c.invalid = invalid_;
  c.replays = replays_;
  return c;
}

void TargetEstimator::mix(const FilterState& s, double dt, Mixing& m) const {
  const int M = n_models_;
  // Model transition over dt (continuous-time Markov chain): stay with
  // exp(-dt/T_i), else move to one of the others uniformly.
  double pi[kMaxModels][kMaxModels];
  for (int i = 0; i < M; ++i) {
    const double stay = M == 1 ? 1.0 : std::exp(-dt / mean_sojourn_s_[i]);
    for (int j = 0; j < M; ++j) pi[i][j] = i == j ? stay : (1.0 - stay) / (M - 1);
  }
  // IMM mixing (Blom & Bar-Shalom 1988): each model starts from the mixture of all
  // models weighted by the probability that the target was in model i given it
  // is now in model j.
  for (int j = 0; j < M; ++j) {
    double c = 0.0;
    for (int i = 0; i < M; ++i) c += pi[i][j] * s.mu[i];
    m.c[j] = c;
    StateVec x0 = StateVec::Zero();
    for (int i = 0; i < M; ++i) {
      m.w[j][i] = c > 0.0 ? pi[i][j] * s.mu[i] / c : (i == j ? 1.0 : 0.0);
      x0 += m.w[j][i] * s.models[i].x;
    }
    m.x0[j] = x0;
  }
}

void TargetEstimator::predict(const FilterState& s, double t_s, Prediction& out) const {
  const double dt = std::max(0.0, t_s - s.t_s);
  const int M = n_models_;
  Mixing m;
  mix(s, dt, m);
  for (int j = 0; j < M; ++j) {
    out.c[j] = m.c[j];
    const StateVec& x0 = m.x0[j];
    StateCov P0 = StateCov::Zero();
    for (int i = 0; i < M; ++i) {
      const StateVec dx = s.models[i].x - x0;
      P0 += m.w[j][i] * (s.models[i].P + dx * dx.transpose());
    }
    StateCov F, Q;
    stateTransition(params_.models[j], dt, params_.cv_acceleration_std_m_s2 * params_.cv_acceleration_std_m_s2,
                    params_.noise.correlation_time_s, F, Q);
    out.models[j].x = F * x0;
    out.models[j].P = F * P0 * F.transpose() + Q;
    symmetrise(out.models[j].P);
  }
  // The combined (moment-matched) prediction.
  out.x.setZero();
  for (int j = 0; j < M; ++j) out.x += out.c[j] * out.models[j].x;
  out.P.setZero();
  for (int j = 0; j < M; ++j) {
    const StateVec dx = out.models[j].x - out.x;
    out.P += out.c[j] * (out.models[j].P + dx * dx.transpose());
  }
}

void TargetEstimator::initialise(FilterState& s, const PositionMeasurement& z) const {
  // One detection gives the position only: p = z − G η − w with the noise state η
  // at its stationary prior N(0, I), so p and η start correlated (P_pη = −G).
  const double f = intrinsics_.fx_px;
  const Mat3 G = z.R_world_cam * noiseGainCamera(params_.noise, f, z.p_cam);
  const Mat3 W = z.R_world_cam * whiteNoiseCovCamera(params_.noise, f, z.p_cam) * z.R_world_cam.transpose();
  ModelFilter m;
  m.x.setZero();
  m.x.segment<3>(kP) = z.z_world;
  m.P.setZero();
  m.P.block<3, 3>(kP, kP) = G * G.transpose() + W;
  m.P.block<3, 3>(kP, kEta) = -G;
  m.P.block<3, 3>(kEta, kP) = -G.transpose();
  m.P.block<3, 3>(kEta, kEta).setIdentity();
  const double sv = params_.init_velocity_std_m_s, sa = params_.init_acceleration_std_m_s2;
  m.P.block<3, 3>(kV, kV) = sv * sv * Mat3::Identity();
  m.P.block<3, 3>(kA, kA) = sa * sa * Mat3::Identity();
  double sum = 0.0;
  for (int j = 0; j < n_models_; ++j) sum += params_.models[j].initial_probability;
  for (int j = 0; j < n_models_; ++j) {
    s.models[j] = m;
    s.mu[j] = params_.models[j].initial_probability / sum;
  }
  s.initialised = true;
  s.t_s = z.t_s;
  s.t_last_accept_s = z.t_s;
  s.consecutive_rejections = 0;
  ++s.initialisations;
}

double TargetEstimator::largestPositionStd(const Mat3& P_pos) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(P_pos, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

UpdateResult TargetEstimator::process(FilterState& s, const Detection& det, const CarrierState& pose) const {
  const PositionMeasurement z = positionMeasurement(det, pose, intrinsics_);
  if (!(z.p_cam.z() > 0.0) || !z.z_world.allFinite()) return UpdateResult::kInvalid;
  if (!s.initialised) {
    initialise(s, z);
    return UpdateResult::kInitialised;
  }
  Prediction pred;
  predict(s, z.t_s, pred);
  const bool stale = z.t_s - s.t_last_accept_s > params_.lost_after_s ||
                     largestPositionStd(pred.P.block<3, 3>(kP, kP)) > params_.lost_position_std_m;
  if (stale) {  // the track was lost before this detection: start again from it
    initialise(s, z);
    return UpdateResult::kInitialised;
  }
  // The noise gain at the predicted target position (the noise was drawn at the
  // true depth; the prediction is the better guess of it than the noisy point).
  const double f = intrinsics_.fx_px;
  Vec3 p_cam = z.R_world_cam.transpose() * (pred.x.segment<3>(kP) - z.camera_p_world);
  if (!(p_cam.z() > 0.0)) p_cam = z.p_cam;
  const Mat3 G = z.R_world_cam * noiseGainCamera(params_.noise, f, p_cam);
  const Mat3 W = z.R_world_cam * whiteNoiseCovCamera(params_.noise, f, p_cam) * z.R_world_cam.transpose();
  const Mat3x12 H = measurementJacobian(G);

  // Gate on the combined prediction.
  const Vec3 nu_c = z.z_world - H * pred.x;
  const Mat3 S_c = H * pred.P * H.transpose() + W;
  const Eigen::LDLT<Mat3> S_c_ldlt(S_c);
  const double d2 = nu_c.dot(S_c_ldlt.solve(nu_c));
  const double g2 = params_.gate_extra_std_m * params_.gate_extra_std_m;
  const double d2_gate = nu_c.dot((S_c + g2 * Mat3::Identity()).ldlt().solve(nu_c));
  if (!(d2_gate <= gate_threshold_)) {
    ++s.gated;
    if (++s.consecutive_rejections >= params_.reinit_after_rejections) {
      initialise(s, z);
      return UpdateResult::kInitialised;
    }
    return UpdateResult::kGated;
  }

  // Model-conditioned Kalman updates and likelihoods, then the model probabilities.
  const int M = n_models_;
  double log_like[kMaxModels];
  for (int j = 0; j < M; ++j) log_like[j] = kalmanUpdate(pred.models[j].x, pred.models[j].P, z.z_world, H, W);
  modelProbabilities(pred.c.data(), log_like, M, s.mu.data());
  for (int j = 0; j < M; ++j) s.models[j] = pred.models[j];
  s.t_s = z.t_s;
  s.t_last_accept_s = z.t_s;
  s.consecutive_rejections = 0;
  s.last_nis = d2;
  ++s.accepted;
  return UpdateResult::kAccepted;
}

UpdateResult TargetEstimator::update(const Detection& det, const CarrierState& pose) {
  if (!det.valid || !std::isfinite(det.t_s)) {
    ++invalid_;
    return UpdateResult::kInvalid;
  }
  const double newest = history_.empty() ? base_newest_t_s_ : history_.back().det.t_s;
  UpdateResult r;
  if (det.t_s >= newest) {
    r = process(state_, det, pose);
    if (r == UpdateResult::kInvalid) {
      ++invalid_;
      return r;
    }
    history_.push_back({det, pose, state_});
  } else {
    if (det.t_s < base_newest_t_s_) {
      ++too_old_;
      return UpdateResult::kTooOld;
    }
    // Delayed measurement: restart from the state before it and re-run the later
    // ones in time order (gives exactly what in-order processing gives).
    auto it = std::upper_bound(history_.begin(), history_.end(), det.t_s,
                               [](double t, const HistoryEntry& e) { return t < e.det.t_s; });
    FilterState s = it == history_.begin() ? base_ : std::prev(it)->after;
    r = process(s, det, pose);
    if (r == UpdateResult::kInvalid) {
      ++invalid_;
      return r;
    }
    it = history_.insert(it, HistoryEntry{det, pose, s});
    for (++it; it != history_.end(); ++it) {
      process(s, it->det, it->pose);
      it->after = s;
      ++replays_;
    }
    state_ = s;
  }
  // Keep history_s of measurements behind the newest one.
  const double t_newest = history_.back().det.t_s;
  while (history_.size() > 1 && history_.front().det.t_s < t_newest - params_.history_s) {
    base_ = history_.front().after;
    base_newest_t_s_ = history_.front().det.t_s;
    history_.pop_front();
  }
  return r;
}

TargetTrack TargetEstimator::finishTrack(const FilterState& s, double t_s, const StateVec& x, const Mat3& P_pos,
                                         const std::array<double, kMaxModels>& c) const {
  TargetTrack out;
  out.t_s = t_s;
  out.n_models = n_models_;
  out.p_world = x.segment<3>(kP);
  out.v_world = x.segment<3>(kV);
  out.a_world = x.segment<3>(kA);
  for (int j = 0; j < n_models_; ++j) out.model_probability[j] = c[j];
  out.time_since_update_s = t_s - s.t_last_accept_s;
  out.position_std_m = largestPositionStd(P_pos);
  const bool lost = out.time_since_update_s > params_.lost_after_s || out.position_std_m > params_.lost_position_std_m;
  out.status = lost ? TrackStatus::kLost : TrackStatus::kTracking;
  return out;
}

TargetTrack TargetEstimator::noTrack(double t_s) const {
  TargetTrack none;
  none.t_s = t_s;
  none.n_models = n_models_;
  return none;
}

TargetTrack TargetEstimator::trackFrom(const FilterState& s, double t_s) const {
  if (!s.initialised) return noTrack(t_s);
  Prediction pred;
  predict(s, t_s, pred);
  TargetTrack out = finishTrack(s, t_s, pred.x, pred.P.block<3, 3>(kP, kP), pred.c);
  out.covariance = pred.P.topLeftCorner<9, 9>();
  return out;
}

// The mean exactly as predict() forms it; of the covariance only the position
// block: F's position rows touch p, v and a only, so the mixed covariance is
// needed in its top-left 9x9 alone.
TargetTrack TargetEstimator::trackMeanFrom(const FilterState& s, double t_s) const {
  if (!s.initialised) return noTrack(t_s);
  using Vec9 = Eigen::Matrix<double, 9, 1>;
  using Mat9 = Eigen::Matrix<double, 9, 9>;
  const double dt = std::max(0.0, t_s - s.t_s);
  const int M = n_models_;
  Mixing m;
  mix(s, dt, m);
  std::array<StateVec, kMaxModels> xj{};
  std::array<Mat3, kMaxModels> Pj{};
  for (int j = 0; j < M; ++j) {
    StateCov F, Q;
    stateTransition(params_.models[j], dt, params_.cv_acceleration_std_m_s2 * params_.cv_acceleration_std_m_s2,
                    params_.noise.correlation_time_s, F, Q);
    xj[j] = F * m.x0[j];
    Mat9 P0 = Mat9::Zero();
    for (int i = 0; i < M; ++i) {
      const Vec9 dx = (s.models[i].x - m.x0[j]).head<9>();
      P0 += m.w[j][i] * (s.models[i].P.topLeftCorner<9, 9>() + dx * dx.transpose());
    }
    const Eigen::Matrix<double, 3, 9> Fp = F.topLeftCorner<3, 9>();
    const Mat3 P = Fp * P0 * Fp.transpose() + Q.topLeftCorner<3, 3>();
    Pj[j] = 0.5 * (P + P.transpose());
  }
  StateVec x = StateVec::Zero();
  for (int j = 0; j < M; ++j) x += m.c[j] * xj[j];
  Mat3 Pp = Mat3::Zero();
  for (int j = 0; j < M; ++j) {
    const Vec3 dx = (xj[j] - x).segment<3>(kP);
    Pp += m.c[j] * (Pj[j] + dx * dx.transpose());
  }
  return finishTrack(s, t_s, x, Pp, m.c);
}

const TargetEstimator::FilterState& TargetEstimator::stateFor(double t_s) const {
  if (t_s >= state_.t_s || history_.empty()) return state_;
  // Before the filter time: the newest kept state at or before t_s.
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->after.initialised && it->after.t_s <= t_s) return it->after;
  }
  return base_.initialised ? base_ : history_.front().after;
}

TargetTrack TargetEstimator::track(double t_s) const { return trackFrom(stateFor(t_s), t_s); }

TargetTrack TargetEstimator::trackMean(double t_s) const { return trackMeanFrom(stateFor(t_s), t_s); }

void TargetEstimator::reset() {
  FilterState fresh;
  fresh.accepted = state_.accepted;
  fresh.gated = state_.gated;
  fresh.initialisations = state_.initialisations;
  if (!history_.empty()) base_newest_t_s_ = history_.back().det.t_s;
  history_.clear();
  state_ = fresh;
  base_ = fresh;
}

void TargetEstimator::combinedState(StateVec& x, StateCov& P) const {
  Prediction pred;
  predict(state_, state_.t_s, pred);
  x = pred.x;
  P = pred.P;
}

}  // namespace rmpcatch::estimation
