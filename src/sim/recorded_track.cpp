#include "rmpcatch/sim/recorded_track.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

namespace rmpcatch::sim {

namespace {

void checkTimes(const std::vector<double>& t, const std::string& what) {
  if (t.size() < 2) throw std::invalid_argument(what + ": needs at least 2 samples, got " + std::to_string(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw std::invalid_argument(what + ": sample " + std::to_string(i) + ": time is not finite");
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw std::invalid_argument(what + ": sample " + std::to_string(i) + ": time does not increase");
    }
  }
}

}  // namespace

// Reinsch's algorithm (Green & Silverman, "Nonparametric Regression and
// Generalized Linear Models", §2.3), unit weights: with h_i = t_{i+1} - t_i,
// Q (n x n-2) and R (n-2 x n-2, tridiagonal) such that the natural cubic spline
// with knot values g and second derivatives gamma (zero at both ends) satisfies
// Q^T g = R gamma, the minimiser of |y - g|^2 + lambda int g''^2 solves
// (R + lambda Q^T Q) gamma = Q^T y, g = y - lambda Q gamma.
SmoothingSpline::SmoothingSpline(std::vector<double> t, const std::vector<double>& y, double lambda)
    : t_(std::move(t)), g_(y), m_(y.size(), 0.0) {
  checkTimes(t_, "smoothing spline");
  if (y.size() != t_.size()) throw std::invalid_argument("smoothing spline: as many values as times needed");
  for (double v : y) {
    if (!std::isfinite(v)) throw std::invalid_argument("smoothing spline: a value is not finite");
  }
  if (!(lambda >= 0.0) || !std::isfinite(lambda)) throw std::invalid_argument("smoothing spline: lambda must be >= 0");
  const std::size_t n = t_.size();
  if (n < 3) return;  // a straight line through both samples
  const int m = static_cast<int>(n - 2);
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t_[i + 1] - t_[i];
  // Column c of Q belongs to interior knot j = c + 1.
  Eigen::SparseMatrix<double> Q(static_cast<int>(n), m), R(m, m);
  std::vector<Eigen::Triplet<double>> qt, rt;
  for (int c = 0; c < m; ++c) {
    const std::size_t j = static_cast<std::size_t>(c) + 1;
    qt.emplace_back(c, c, 1.0 / h[j - 1]);
    qt.emplace_back(c + 1, c, -1.0 / h[j - 1] - 1.0 / h[j]);
    qt.emplace_back(c + 2, c, 1.0 / h[j]);
    rt.emplace_back(c, c, (h[j - 1] + h[j]) / 3.0);
    if (c + 1 < m) {
      rt.emplace_back(c, c + 1, h[j] / 6.0);
      rt.emplace_back(c + 1, c, h[j] / 6.0);
    }
  }
  Q.setFromTriplets(qt.begin(), qt.end());
  R.setFromTriplets(rt.begin(), rt.end());
  const Eigen::SparseMatrix<double> A = Eigen::SparseMatrix<double>(R + lambda * Eigen::SparseMatrix<double>(Q.transpose() * Q));
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success) throw std::invalid_argument("smoothing spline: the system is singular");
  const Eigen::Map<const Eigen::VectorXd> yv(y.data(), static_cast<int>(n));
  const Eigen::VectorXd gamma = ldlt.solve(Eigen::VectorXd(Q.transpose() * yv));
  const Eigen::VectorXd g = yv - lambda * (Q * gamma);
  for (std::size_t i = 0; i < n; ++i) g_[i] = g[static_cast<int>(i)];
  for (int c = 0; c < m; ++c) m_[static_cast<std::size_t>(c) + 1] = gamma[c];
}

std::size_t SmoothingSpline::interval(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  return std::min(i, t_.size() - 2);
}

// On [t_i, t_i+1] with a = t - t_i, b = t_i+1 - t: S = M_i b^3/6h + M_i+1 a^3/6h
// + (g_i/h - M_i h/6) b + (g_i+1/h - M_i+1 h/6) a.
double SmoothingSpline::value(double t) const {
  t = std::clamp(t, t_.front(), t_.back());
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = t - t_[i], b = t_[i + 1] - t;
  return m_[i] * b * b * b / (6 * h) + m_[i + 1] * a * a * a / (6 * h) + (g_[i] / h - m_[i] * h / 6) * b +
         (g_[i + 1] / h - m_[i + 1] * h / 6) * a;
}

double SmoothingSpline::derivative(double t) const {
  t = std::clamp(t, t_.front(), t_.back());
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = t - t_[i], b = t_[i + 1] - t;
  return -m_[i] * b * b / (2 * h) + m_[i + 1] * a * a / (2 * h) - (g_[i] / h - m_[i] * h / 6) +
         (g_[i + 1] / h - m_[i + 1] * h / 6);
}

double SmoothingSpline::secondDerivative(double t) const {
  t = std::clamp(t, t_.front(), t_.back());
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = t - t_[i], b = t_[i + 1] - t;
  return (m_[i] * b + m_[i + 1] * a) / h;
}

namespace {

// The body's attitude from the recorded frame's: R_world_body = R_world_rec R_rec_body.
Quat bodyFromRecorded(RecordedFrame f) {
  if (f == RecordedFrame::kFlu) return Quat::Identity();
  // rdf: body x (forward) = rec z, body y (left) = -rec x, body z (up) = -rec y.
  Mat3 r;
  r.col(0) = Vec3(0, 0, 1);
  r.col(1) = Vec3(-1, 0, 0);
  r.col(2) = Vec3(0, -1, 0);
  return Quat(r);
}

}  // namespace

RecordedTrack::RecordedTrack(const Recording& rec, double smoothing_hz, RecordedFrame frame)
    : n_(rec.t_s.size()), t_(rec.t_s), p_(rec.p) {
  const std::string what = rec.source.empty() ? std::string("recording") : rec.source;
  checkTimes(rec.t_s, what);
  if (rec.p.size() != n_) throw std::invalid_argument(what + ": as many positions as times needed");
  if (!rec.q.empty() && rec.q.size() != n_) throw std::invalid_argument(what + ": as many attitudes as times needed");
  if (!(smoothing_hz > 0.0) || !std::isfinite(smoothing_hz)) throw std::invalid_argument(what + ": smoothing_hz must be > 0");
  t0_ = rec.t_s.front();
  t1_ = rec.t_s.back();
  const double h = (t1_ - t0_) / static_cast<double>(n_ - 1);
  const double w = 2.0 * M_PI * smoothing_hz;
  lambda_ = 1.0 / (h * w * w * w * w);
  for (int k = 0; k < 3; ++k) {
    std::vector<double> y(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      y[i] = rec.p[i][k];
      if (!std::isfinite(y[i])) throw std::invalid_argument(what + ": sample " + std::to_string(i) + ": position is not finite");
    }
    axes_.emplace_back(rec.t_s, y, lambda_);
  }
  const Quat to_body = bodyFromRecorded(frame);
  for (std::size_t i = 0; i < rec.q.size(); ++i) {
    const Quat& q = rec.q[i];
    const double norm = q.coeffs().norm();
    if (!std::isfinite(norm) || norm < 1e-9) {
      throw std::invalid_argument(what + ": sample " + std::to_string(i) + ": quaternion is zero or not finite");
    }
    Quat b = Quat(q.coeffs() / norm) * to_body;
    if (!q_.empty() && q_.back().coeffs().dot(b.coeffs()) < 0.0) b.coeffs() = -b.coeffs();
    q_.push_back(b);
  }
}

Vec3 RecordedTrack::position(double t) const { return {axes_[0].value(t), axes_[1].value(t), axes_[2].value(t)}; }

Vec3 RecordedTrack::velocity(double t) const {
  return {axes_[0].derivative(t), axes_[1].derivative(t), axes_[2].derivative(t)};
}

Vec3 RecordedTrack::acceleration(double t) const {
  return {axes_[0].secondDerivative(t), axes_[1].secondDerivative(t), axes_[2].secondDerivative(t)};
}

Quat RecordedTrack::attitude(double t) const {
  if (q_.empty()) return Quat::Identity();
  t = std::clamp(t, t0_, t1_);
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  i = std::min(i, n_ - 2);
  const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return q_[i].slerp(s, q_[i + 1]).normalized();
}

double RecordedTrack::maxAcceleration() const {
  double most = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const Vec3 a(axes_[0].knotSecondDerivatives()[i], axes_[1].knotSecondDerivatives()[i],
                 axes_[2].knotSecondDerivatives()[i]);
    most = std::max(most, a.norm());
  }
  return most;
}

double RecordedTrack::residualRms() const {
  double s = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const Vec3 g(axes_[0].knotValues()[i], axes_[1].knotValues()[i], axes_[2].knotValues()[i]);
    s += (p_[i] - g).squaredNorm();
  }
  return std::sqrt(s / static_cast<double>(n_));
}

double RecordedTrack::residualMax() const {
  double most = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const Vec3 g(axes_[0].knotValues()[i], axes_[1].knotValues()[i], axes_[2].knotValues()[i]);
    most = std::max(most, (p_[i] - g).norm());
  }
  return most;
}

}  // namespace rmpcatch::sim
