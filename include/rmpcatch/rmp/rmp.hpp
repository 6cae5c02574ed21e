#pragma once
// The RMP value type and its operations (thesis §3.1, §3.4): pullback (eq. 3.1),
// metric-weighted sum (eq. 3.2) resolved once at the root, and the thesis's
// summation (eq. 3.21–3.24). Dimensions are template parameters; everything is
// fixed-size Eigen, so nothing here allocates.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <initializer_list>

namespace rmpcatch::rmp {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;
/// Jacobian of a task map from an N-dimensional configuration space to an
/// M-dimensional task space.
template <int M, int N>
using Jac = Eigen::Matrix<double, M, N>;

/// A Riemannian motion policy (f, A) on an N-dimensional manifold: an
/// acceleration f and a (symmetric positive semi-definite) metric A.
template <int N>
struct Rmp {
  Vec<N> f = Vec<N>::Zero();
  Mat<N> A = Mat<N>::Zero();
};

/// Moore–Penrose pseudo-inverse of a symmetric positive semi-definite matrix.
/// Eigenvalues below `rel_tol` times the largest are treated as zero. This is
/// the general (reference) path; the planner's hot loop never calls it.
template <int N>
Mat<N> pinvSymmetric(const Mat<N>& S, double rel_tol = 1e-12) {
  Eigen::SelfAdjointEigenSolver<Mat<N>> es(S);
  const Vec<N>& lambda = es.eigenvalues();
  const double lmax = lambda.cwiseAbs().maxCoeff();
  Vec<N> inv = Vec<N>::Zero();
  if (lmax > 0.0 && std::isfinite(lmax)) {
    for (int i = 0; i < N; ++i) {
      if (lambda(i) > rel_tol * lmax) inv(i) = 1.0 / lambda(i);
    }
  }
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

/// Pullback through a task map with Jacobian J (eq. 3.1):
/// pull((f, A)) = ((JᵀAJ)⁺ JᵀA f, JᵀAJ).
template <int M, int N>
Rmp<N> pull(const Rmp<M>& x, const Jac<M, N>& J) {
  const Jac<N, M> JtA = J.transpose() * x.A;
  Rmp<N> q;
  q.A = JtA * J;
  q.f = pinvSymmetric<N>(q.A) * (JtA * x.f);
  return q;
}

/// Metric-weighted sum of RMPs on one manifold (eq. 3.2):
/// Σ (fᵢ, Aᵢ) = ((Σ Aᵢ)⁺ Σ Aᵢ fᵢ, Σ Aᵢ).
template <int N>
Rmp<N> sum(std::initializer_list<Rmp<N>> rmps) {
  Rmp<N> s;
  Vec<N> b = Vec<N>::Zero();
  for (const Rmp<N>& r : rmps) {
    s.A += r.A;
    b += r.A * r.f;
  }
  s.f = pinvSymmetric<N>(s.A) * b;
  return s;
}

/// The acceleration a leaf asks for in configuration space, the f part of
/// eq. 3.1, (JᵀAJ)⁺ JᵀA f, in closed form for the small maps of this planner.
/// For a non-singular A this is the minimum-norm solution J⁺ f =
/// Jᵀ(JJᵀ)⁻¹ f, independent of A; for a diagonal A only the rows with a
/// positive weight count (zero weight ⇒ that row drops out, all zero ⇒ 0).
/// M = 1 and M = 2 use closed forms; larger M fall back to pull().
template <int M, int N>
Vec<N> pulledAcceleration(const Rmp<M>& x, const Jac<M, N>& J) {
  if constexpr (M == 1) {
    const double jj = J.squaredNorm();
    if (!(x.A(0, 0) > 0.0) || !(jj > 0.0)) return Vec<N>::Zero();
    return J.transpose() * (x.f(0) / jj);
  } else if constexpr (M == 2) {
    const bool diagonal = x.A(0, 1) == 0.0 && x.A(1, 0) == 0.0;
    const bool w0 = x.A(0, 0) > 0.0;
    const bool w1 = x.A(1, 1) > 0.0;
    if (diagonal && !(w0 && w1)) {
      if (!w0 && !w1) return Vec<N>::Zero();
      const int r = w0 ? 0 : 1;  // the only row that carries weight
      const double jj = J.row(r).squaredNorm();
      if (!(jj > 0.0)) return Vec<N>::Zero();
      return J.row(r).transpose() * (x.f(r) / jj);
    }
    if (!diagonal && !(x.A.determinant() > 0.0)) return pull<M, N>(x, J).f;
    // G = JJᵀ (2x2, symmetric); J⁺ f = Jᵀ G⁻¹ f with the closed-form inverse.
    const double g00 = J.row(0).squaredNorm();
    const double g11 = J.row(1).squaredNorm();
    const double g01 = J.row(0).dot(J.row(1));
    const double det = g00 * g11 - g01 * g01;
    if (!(det > 1e-14 * g00 * g11)) return pull<M, N>(x, J).f;  // rank-deficient J
    const double y0 = (g11 * x.f(0) - g01 * x.f(1)) / det;
    const double y1 = (g00 * x.f(1) - g01 * x.f(0)) / det;
    return J.row(0).transpose() * y0 + J.row(1).transpose() * y1;
  } else {
    return pull<M, N>(x, J).f;
  }
}

namespace detail {
// The rare cases (rank-deficient J, partly zero metric) kept out of line so
// that the common closed form inlines into the planner's loop.
template <int M, int N>
[[gnu::noinline]] double pulledAccelerationNormSlow(const Rmp<M>& x, const Jac<M, N>& J) {
  return pulledAcceleration<M, N>(x, J).norm();
}
}  // namespace detail

/// ‖J⁺ f‖ = sqrt(fᵀ (JJᵀ)⁻¹ f) for a 2×N Jacobian of full row rank, or −1
/// when J is numerically rank-deficient (the caller then takes the general path).
template <int N>
inline double minimumNormSolutionNorm(const Jac<2, N>& J, const Vec<2>& f) {
  const double g00 = J.row(0).squaredNorm();
  const double g11 = J.row(1).squaredNorm();
  const double g01 = J.row(0).dot(J.row(1));
  const double det = g00 * g11 - g01 * g01;
  if (!(det > 1e-14 * g00 * g11)) return -1.0;
  const double q = g11 * f(0) * f(0) - 2.0 * g01 * f(0) * f(1) + g00 * f(1) * f(1);
  return std::sqrt((q > 0.0 ? q : 0.0) * (1.0 / det));
}

/// ‖(JᵀAJ)⁺ JᵀA f‖ without forming the vector, for eq. 3.23: for M = 1,
/// |f| / ‖J‖; for M = 2 with a non-singular (or fully weighted diagonal) A,
/// sqrt(fᵀ (JJᵀ)⁻¹ f). Other cases use pulledAcceleration().
template <int M, int N>
double pulledAccelerationNorm(const Rmp<M>& x, const Jac<M, N>& J) {
  if constexpr (M == 1) {
    const double jj = J.squaredNorm();
    if (!(x.A(0, 0) > 0.0) || !(jj > 0.0)) return 0.0;
    return std::fabs(x.f(0)) / std::sqrt(jj);
  } else if constexpr (M == 2) {
    const bool diagonal = x.A(0, 1) == 0.0 && x.A(1, 0) == 0.0;
    const bool full = diagonal ? (x.A(0, 0) > 0.0 && x.A(1, 1) > 0.0) : (x.A.determinant() > 0.0);
    if (full) {
      const double n = minimumNormSolutionNorm<N>(J, x.f);
      if (n >= 0.0) return n;
    }
    return detail::pulledAccelerationNormSlow<M, N>(x, J);
  } else {
    return pulledAcceleration<M, N>(x, J).norm();
  }
}

/// Eq. 3.22: the weight of a leaf is the mean of its metric's diagonal.
template <int M>
double meanDiagonal(const Mat<M>& A) {
  return A.diagonal().mean();
}

/// The standard RMP sum resolved once at the root (eq. 3.1 + 3.2 combined):
/// accumulate Σ JᵢᵀAᵢJᵢ and Σ JᵢᵀAᵢfᵢ over the leaves, then one regularised
/// solve. Equal to pulling every leaf back and summing with eq. 3.2, because
/// JᵀAf lies in the range of JᵀAJ.
template <int N>
class MetricSum {
 public:
  template <int M>
  void add(const Rmp<M>& x, const Jac<M, N>& J) {
    const Jac<N, M> JtA = J.transpose() * x.A;
    metric_ += JtA * J;
    force_ += JtA * x.f;
  }
  /// A leaf already in configuration space.
  void add(const Rmp<N>& x) {
    metric_ += x.A;
    force_ += x.A * x.f;
  }
  const Mat<N>& metric() const { return metric_; }
  const Vec<N>& force() const { return force_; }

  /// (M + ε tr(M) I)⁻¹ b with ε = `rel_regularisation`. The relative ε makes the
  /// solve scale-free and keeps a rank-deficient M (e.g. only the ground
  /// leaf active) solvable; directions M does not see get no acceleration.
  /// All-zero (or non-finite) metrics give zero acceleration.
  Vec<N> resolve(double rel_regularisation) const {
    const double tr = metric_.trace();
    if (!(tr > 0.0) || !std::isfinite(tr) || !force_.allFinite()) return Vec<N>::Zero();
    Mat<N> reg = metric_;
    reg.diagonal().array() += rel_regularisation * tr;
    return reg.llt().solve(force_);
  }

 private:
  Mat<N> metric_ = Mat<N>::Zero();
  Vec<N> force_ = Vec<N>::Zero();
};

/// The thesis's summation (eq. 3.21–3.24): the direction of Σ AᵢQ fᵢQ in
/// configuration space (= Σ JᵢᵀAᵢfᵢ), the magnitude Σ wᵢ|fᵢQ| / Σ wᵢ, where fᵢQ
/// is the leaf's pulled-back acceleration and wᵢ the mean of the diagonal of
/// the metric as set (eq. 3.22).
template <int N>
class ThesisSum {
 public:
  /// Adds a leaf; `weight` is wᵢ of eq. 3.22 (the mean of the metric *as set*,
  /// which for the image leaf is not the eq. 3.17-scaled A). |fᵢQ| comes from
  /// the closed form pulledAccelerationNorm (no pseudo-inverse per leaf).
  template <int M>
  void add(const Rmp<M>& x, const Jac<M, N>& J, double weight) {
    const Vec<N> JtAf = J.transpose() * (x.A * x.f);
    direction_ += JtAf;
    scale2_ += JtAf.squaredNorm();
    weight_ += weight;
    weighted_magnitude_ += weight * pulledAccelerationNorm<M, N>(x, J);
  }
  template <int M>
  void add(const Rmp<M>& x, const Jac<M, N>& J) {
    add<M>(x, J, meanDiagonal<M>(x.A));
  }
  /// As add(), for a caller that knows |fᵢQ| in closed form already (a 1-D
  /// leaf with a unit-norm Jacobian and a positive metric: |fᵢQ| = |fᵢ|).
  template <int M>
  void addWithPulledNorm(const Rmp<M>& x, const Jac<M, N>& J, double weight, double pulled_norm) {
    const Vec<N> JtAf = J.transpose() * (x.A * x.f);
    direction_ += JtAf;
    scale2_ += JtAf.squaredNorm();
    weight_ += weight;
    weighted_magnitude_ += weight * pulled_norm;
  }

  /// Eq. 3.23.
  double magnitude() const { return weight_ > 0.0 ? weighted_magnitude_ / weight_ : 0.0; }
  const Vec<N>& direction() const { return direction_; }

  /// Eq. 3.24. Σ wᵢ = 0 (all metrics zero) or Σ AᵢQ fᵢQ = 0 (no direction, e.g.
  /// two leaves cancelling exactly) give zero acceleration: "zero" is a
  /// direction sum shorter than 1e-12 of the root-sum-square of its terms.
  Vec<N> resolve() const {
    const double n2 = direction_.squaredNorm();
    if (!(weight_ > 0.0) || !(n2 > 1e-24 * scale2_) || !std::isfinite(n2)) return Vec<N>::Zero();
    const double n = std::sqrt(n2);
    return direction_ * (weighted_magnitude_ / (weight_ * n));
  }

 private:
  Vec<N> direction_ = Vec<N>::Zero();
  double scale2_ = 0.0;
  double weight_ = 0.0;
  double weighted_magnitude_ = 0.0;
};

}  // namespace rmpcatch::rmp
