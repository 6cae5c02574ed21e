#include "rmpcatch/estimation/cue_tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <string>
#include <tuple>

#include "rmpcatch/estimation/chi_square.hpp"

namespace rmpcatch::estimation {

Vec3 cuePoint(const Vec3& site, const CueReport& r) {
  const double ce = std::cos(r.elevation_rad), se = std::sin(r.elevation_rad);
  const double ca = std::cos(r.azimuth_rad), sa = std::sin(r.azimuth_rad);
  return site + r.range_m * Vec3(ce * ca, ce * sa, se);
}

// J diag(σr², σa², σe²) Jᵀ with J = ∂p/∂(r, az, el) at the report.
Mat3 cueCovariance(const CueReport& r) {
  const double ce = std::cos(r.elevation_rad), se = std::sin(r.elevation_rad);
  const double ca = std::cos(r.azimuth_rad), sa = std::sin(r.azimuth_rad);
  Mat3 J;
  J.col(0) = Vec3(ce * ca, ce * sa, se);
  J.col(1) = r.range_m * Vec3(-ce * sa, ce * ca, 0.0);
  J.col(2) = r.range_m * Vec3(-se * ca, -se * sa, ce);
  const Vec3 var(r.range_std_m * r.range_std_m, r.azimuth_std_rad * r.azimuth_std_rad,
                 r.elevation_std_rad * r.elevation_std_rad);
  Mat3 R = J * var.asDiagonal() * J.transpose();
  // A report at the site itself (range 0) has no angular spread: keep R positive definite.
  R += 1e-9 * Mat3::Identity();
  return R;
}

void validate(const CueTrackerParams& p) {
  auto bad = [](const std::string& field, const std::string& range) {
    throw std::invalid_argument("cue tracker params: " + field + " must be in " + range);
  };
  if (!(p.gate_probability > 0.0 && p.gate_probability < 1.0)) bad("gate_probability", "(0, 1)");
  if (p.confirm_window < 1 || p.confirm_window > 32) bad("confirm_window", "[1, 32]");
  if (p.confirm_hits < 1 || p.confirm_hits > p.confirm_window) bad("confirm_hits", "[1, confirm_window]");
  if (p.delete_after_misses < 1) bad("delete_after_misses", "[1, inf)");
  if (!(p.delete_position_std_m > 0.0)) bad("delete_position_std_m", "(0, inf)");
  if (!(p.accel_std_mps2 >= 0.0)) bad("accel_std_mps2", "[0, inf)");
  if (!(p.initial_speed_std_mps > 0.0)) bad("initial_speed_std_mps", "(0, inf)");
  if (!(p.handover_radius_m >= 0.0)) bad("handover_radius_m", "[0, inf)");
  if (!(p.handover_speed_mps >= 0.0)) bad("handover_speed_mps", "[0, inf)");
  if (!(p.handover_ambiguity_ratio >= 0.0 && p.handover_ambiguity_ratio <= 1.0)) bad("handover_ambiguity_ratio", "[0, 1]");
}

CueTracker::CueTracker(const CueTrackerParams& params) : params_(params) {
  validate(params_);
  gate_ = chiSquareQuantile(params_.gate_probability, 3.0);
}

void CueTracker::predict(const CueTrack& tr, double t, Vec3& p, Vec3& v, Mat6& P) const {
  const double dt = std::max(0.0, t - tr.t_s);
  p = tr.p + dt * tr.v;
  v = tr.v;
  Mat6 F = Mat6::Identity();
  F.topRightCorner<3, 3>() = dt * Mat3::Identity();
  const double q = params_.accel_std_mps2 * params_.accel_std_mps2;
  Mat6 Q = Mat6::Zero();
  Q.topLeftCorner<3, 3>() = q * dt * dt * dt / 3.0 * Mat3::Identity();
  Q.topRightCorner<3, 3>() = Q.bottomLeftCorner<3, 3>() = q * dt * dt / 2.0 * Mat3::Identity();
  Q.bottomRightCorner<3, 3>() = q * dt * Mat3::Identity();
  P = F * tr.P * F.transpose() + Q;
}

const CueTrack* CueTracker::designated() const {
  for (const CueTrack& tr : tracks_) {
    if (tr.id == designated_id_) return &tr;
  }
  return nullptr;
}

// The assignment of reports to tracks of least total squared Mahalanobis
// distance, each track and report at most once, a track left without a report
// or a report left to a new track costing the gate each (so a pair is taken
// only inside its gate): the Hungarian method on the square (tracks + reports)
// matrix with those dummy rows and columns. Only the clusters of tracks and
// reports linked by gated pairs can interact, but for the few tracks of a cue
// the whole matrix is cheap.
void CueTracker::assign(std::size_t nt, std::size_t nr,
                        const std::vector<std::tuple<double, std::size_t, std::size_t>>& pairs,
                        std::vector<int>& report_of, std::vector<bool>& used) const {
  if (pairs.empty()) return;
  const std::size_t n = nt + nr;
  const double kNo = 1e12;  // not allowed
  // cost(r, c): rows 0..nt-1 tracks, nt.. dummies for reports; columns 0..nr-1 reports, nr.. dummies for tracks.
  std::vector<double> cost(n * n, 0.0);
  auto at = [&](std::size_t r, std::size_t c) -> double& { return cost[r * n + c]; };
  for (std::size_t i = 0; i < nt; ++i) {
    for (std::size_t j = 0; j < nr; ++j) at(i, j) = kNo;
    for (std::size_t c = nr; c < n; ++c) at(i, c) = c - nr == i ? gate_ : kNo;  // track i unassigned
  }
  for (std::size_t r = nt; r < n; ++r) {
    for (std::size_t j = 0; j < nr; ++j) at(r, j) = r - nt == j ? gate_ : kNo;  // report j to a new track
    for (std::size_t c = nr; c < n; ++c) at(r, c) = 0.0;
  }
  for (const auto& [d2, i, j] : pairs) at(i, j) = d2;
  // Hungarian method (potentials, O(n^3)); 1-based as in its usual statement.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), minv(n + 1);
  std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
  std::vector<char> done(n + 1);
  for (std::size_t r = 1; r <= n; ++r) {
    p[0] = r;
    std::size_t c0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(done.begin(), done.end(), 0);
    do {
      done[c0] = 1;
      const std::size_t r0 = p[c0];
      double delta = inf;
      std::size_t c1 = 0;
      for (std::size_t c = 1; c <= n; ++c) {
        if (done[c]) continue;
        const double cur = at(r0 - 1, c - 1) - u[r0] - v[c];
        if (cur < minv[c]) {
          minv[c] = cur;
          way[c] = c0;
        }
        if (minv[c] < delta) {
          delta = minv[c];
          c1 = c;
        }
      }
      for (std::size_t c = 0; c <= n; ++c) {
        if (done[c]) {
          u[p[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      c0 = c1;
    } while (p[c0] != 0);
    do {
      const std::size_t c1 = way[c0];
      p[c0] = p[c1];
      c0 = c1;
    } while (c0 != 0);
  }
  for (std::size_t c = 1; c <= nr; ++c) {
    const std::size_t r = p[c] - 1;
    if (r < nt && at(r, c - 1) < kNo) {
      report_of[r] = static_cast<int>(c - 1);
      used[c - 1] = true;
    }
  }
}

void CueTracker::onScan(const CueScan& scan) {
  const double t = scan.t_s;
  ++scans_;
  reports_ += static_cast<long>(scan.reports.size());
  const std::size_t nt = tracks_.size(), nr = scan.reports.size();
  std::vector<Vec3> z(nr);
  std::vector<Mat3> R(nr);
  for (std::size_t j = 0; j < nr; ++j) {
    z[j] = cuePoint(params_.site, scan.reports[j]);
    R[j] = cueCovariance(scan.reports[j]);
  }
  // Predictions and gated pairs (d², track, report).
  std::vector<Vec3> pp(nt), pv(nt);
  std::vector<Mat6> pP(nt);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < nt; ++i) {
    predict(tracks_[i], t, pp[i], pv[i], pP[i]);
    for (std::size_t j = 0; j < nr; ++j) {
      const Mat3 S = pP[i].topLeftCorner<3, 3>() + R[j];
      const Vec3 nu = z[j] - pp[i];
      const double d2 = nu.dot(S.ldlt().solve(nu));
      if (d2 <= gate_) pairs.emplace_back(d2, i, j);
    }
  }
  std::vector<int> report_of(nt, -1);
  std::vector<bool> used(nr, false);
  assign(nt, nr, pairs, report_of, used);
  // Updates, misses, confirmation and deletion.
  std::vector<CueTrack> kept;
  kept.reserve(nt + nr);
  for (std::size_t i = 0; i < nt; ++i) {
    CueTrack tr = tracks_[i];
    ++tr.scans;
    if (report_of[i] >= 0) {
      const std::size_t j = static_cast<std::size_t>(report_of[i]);
      update(tr, pp[i], pv[i], pP[i], z[j], R[j], t);
      tr.truth_id = scan.reports[j].truth_id;
    } else {
      ++tr.misses;
    }
    if (!dropAfterScan(tr, t)) kept.push_back(tr);
  }
  for (std::size_t j = 0; j < nr; ++j) {
    if (!used[j]) kept.push_back(birth(z[j], R[j], scan.reports[j].truth_id, t));
  }
  tracks_ = std::move(kept);
  designate(t);
}

// The Kalman update of `tr` with the report (z, R) from its prediction (p, v, P) at t.
void CueTracker::update(CueTrack& tr, const Vec3& p, const Vec3& v, const Mat6& P, const Vec3& z, const Mat3& R,
                        double t) {
  const Mat3 S = P.topLeftCorner<3, 3>() + R;
  const Eigen::Matrix<double, 6, 3> K = P.leftCols<3>() * S.inverse();
  Eigen::Matrix<double, 6, 1> x;
  x << p, v;
  x += K * (z - p);
  Mat6 IKH = Mat6::Identity();
  IKH.leftCols<3>() -= K;
  tr.P = IKH * P * IKH.transpose() + K * R * K.transpose();  // Joseph form
  tr.p = x.head<3>();
  tr.v = x.tail<3>();
  tr.t_s = t;
  ++tr.hits;
  tr.misses = 0;
}

// Confirmation (M hits) and deletion after a scan; true when `tr` is deleted
// (the designated track's last estimate then hands over to the next designation).
bool CueTracker::dropAfterScan(CueTrack& tr, double t) {
  if (!tr.confirmed && tr.hits >= params_.confirm_hits) {
    tr.confirmed = true;
    ++confirmed_;
  }
  bool drop = false;
  if (!tr.confirmed) {
    // Tentative: deleted once it can no longer reach M hits within N scans.
    drop = tr.hits + (params_.confirm_window - tr.scans) < params_.confirm_hits;
  } else {
    Vec3 p, v;
    Mat6 P;
    predict(tr, t, p, v, P);
    const double var = Eigen::SelfAdjointEigenSolver<Mat3>(P.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .maxCoeff();
    drop = tr.misses >= params_.delete_after_misses ||
           var > params_.delete_position_std_m * params_.delete_position_std_m;
  }
  if (drop && tr.id == designated_id_) {
    params_.handover = true;
    params_.handover_p = tr.position(t);
    params_.handover_t_s = t;
    designated_id_ = 0;
  }
  return drop;
}

// A new track from a report no track took: at the report, still, tentative
// (confirmed at once when confirm_hits is 1).
CueTrack CueTracker::birth(const Vec3& z, const Mat3& R, int truth_id, double t) {
  CueTrack tr;
  tr.id = next_id_++;
  tr.t_s = tr.born_s = t;
  tr.p = tr.born_p = z;
  tr.v.setZero();
  tr.P.setZero();
  tr.P.topLeftCorner<3, 3>() = R;
  tr.P.bottomRightCorner<3, 3>() = params_.initial_speed_std_mps * params_.initial_speed_std_mps * Mat3::Identity();
  tr.scans = tr.hits = 1;
  tr.truth_id = truth_id;
  tr.confirmed = params_.confirm_hits <= 1;
  if (tr.confirmed) ++confirmed_;
  ++born_;
  return tr;
}

void CueTracker::designate(double t) {
  designated_updated_ = false;
  if (const CueTrack* d = designated()) {
    designated_updated_ = d->t_s == t;
    return;
  }
  designated_id_ = 0;
  // The rule runs over every track, tentative ones too: when the best is still
  // tentative (the target's track may confirm a scan later than a bird's near
  // it), or a second one is nearly as good, nothing is designated yet.
  const CueTrack* best = nullptr;
  double best_score = 0.0, second_score = std::numeric_limits<double>::infinity();
  for (const CueTrack& tr : tracks_) {
    double score;
    if (params_.handover) {
      // Where the track was at the hand-over time t0: its estimate flown back
      // at its velocity (robust to an early swap of reports between two tracks,
      // unlike its first report), from p0; born after t0, the allowance grows
      // with the time since.
      const double t0 = params_.handover_t_s;
      const Vec3 q = tr.p + (t0 - tr.t_s) * tr.v;
      const double allowance = params_.handover_radius_m + params_.handover_speed_mps * std::max(0.0, tr.born_s - t0);
      const double d = (q - params_.handover_p).norm();
      if (d > allowance) continue;
      score = d;
    } else {
      score = tr.born_s;
    }
    if (!best || score < best_score || (score == best_score && tr.id < best->id)) {
      if (best) second_score = best_score;
      best = &tr;
      best_score = score;
    } else {
      second_score = std::min(second_score, score);
    }
  }
  if (!best || !best->confirmed) return;
  if (params_.handover && !(best_score <= params_.handover_ambiguity_ratio * second_score)) return;
  designated_id_ = best->id;
  ++designations_;
  designated_updated_ = best->t_s == t;
}

}  // namespace rmpcatch::estimation
