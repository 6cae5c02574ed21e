// Pullback (eq. 3.1), metric-weighted sum (eq. 3.2) and the thesis's
// summation (eq. 3.21–3.24), checked against identities and hand computations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rmpcatch/rmp/rmp.hpp"

namespace rmpcatch::rmp {
namespace {

template <int N>
Mat<N> randomSpd(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Mat<N> B;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) B(i, j) = g(rng);
  return B * B.transpose() + 0.1 * Mat<N>::Identity();
}

template <int R, int C>
Eigen::Matrix<double, R, C> randomMatrix(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Matrix<double, R, C> M;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) M(i, j) = g(rng);
  return M;
}

TEST(Pullback, IdentityMapLeavesAnRmpUnchanged) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100; ++i) {
    Rmp<3> x;
    x.f = randomMatrix<3, 1>(rng);
    x.A = randomSpd<3>(rng);
    const Rmp<3> q = pull<3, 3>(x, Jac<3, 3>::Identity());
    ASSERT_LT((q.f - x.f).norm(), 1e-10 * (1.0 + x.f.norm())) << q.f.transpose() << " vs " << x.f.transpose();
    ASSERT_LT((q.A - x.A).norm(), 1e-12 * x.A.norm());
  }
}

TEST(Pullback, PulledMetricIsJtAJ) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100; ++i) {
    Rmp<2> x;
    x.f = randomMatrix<2, 1>(rng);
    x.A = randomSpd<2>(rng);
    const Jac<2, 3> J = randomMatrix<2, 3>(rng);
    const Rmp<3> q = pull<2, 3>(x, J);
    const Mat<3> expected = J.transpose() * x.A * J;
    ASSERT_LT((q.A - expected).norm(), 1e-12 * expected.norm()) << q.A << "\nvs\n" << expected;
  }
}

TEST(Pullback, PulledAccelerationReproducesTheTaskAccelerationThroughJ) {
  // For a full-row-rank J the pulled-back acceleration q satisfies J q = f.
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    Rmp<2> x;
    x.f = randomMatrix<2, 1>(rng);
    x.A = randomSpd<2>(rng);
    const Jac<2, 3> J = randomMatrix<2, 3>(rng);
    const Rmp<3> q = pull<2, 3>(x, J);
    ASSERT_LT((J * q.f - x.f).norm(), 1e-8 * (1.0 + x.f.norm())) << (J * q.f).transpose() << " vs " << x.f.transpose();
  }
}

TEST(Sum, SumOfOneRmpIsItself) {
  std::mt19937_64 rng(4);
  Rmp<3> x;
  x.f = randomMatrix<3, 1>(rng);
  x.A = randomSpd<3>(rng);
  const Rmp<3> s = sum<3>({x});
  EXPECT_LT((s.f - x.f).norm(), 1e-10 * x.f.norm()) << s.f.transpose() << " vs " << x.f.transpose();
  EXPECT_EQ(s.A, x.A);
}

TEST(Sum, IsMetricWeightedAverageOfTwoScalarRmps) {
  Rmp<1> a, b;
  a.f << 2.0;
  a.A << 1.0;
  b.f << 8.0;
  b.A << 3.0;
  const Rmp<1> s = sum<1>({a, b});
  EXPECT_NEAR(s.f(0), (1.0 * 2.0 + 3.0 * 8.0) / 4.0, 1e-12);
  EXPECT_NEAR(s.A(0, 0), 4.0, 1e-15);
}

TEST(PulledAcceleration, ClosedFormsEqualTheGeneralPseudoInverse) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> pattern(0, 3);
  for (int i = 0; i < 1000; ++i) {
    // 1-D leaves
    Rmp<1> x1;
    x1.f = randomMatrix<1, 1>(rng);
    x1.A(0, 0) = (i % 5 == 0) ? 0.0 : std::fabs(randomMatrix<1, 1>(rng)(0)) + 0.01;
    const Jac<1, 3> J1 = randomMatrix<1, 3>(rng);
    const Vec<3> c1 = pulledAcceleration<1, 3>(x1, J1);
    const Vec<3> g1 = pull<1, 3>(x1, J1).f;
    ASSERT_LT((c1 - g1).norm(), 1e-9 * (1.0 + g1.norm())) << c1.transpose() << " vs " << g1.transpose();

    // 2-D leaves with diagonal metrics, some weights zero
    Rmp<2> x2;
    x2.f = randomMatrix<2, 1>(rng);
    const int pat = pattern(rng);
    x2.A(0, 0) = (pat & 1) ? 0.0 : 0.5 + std::fabs(randomMatrix<1, 1>(rng)(0));
    x2.A(1, 1) = (pat & 2) ? 0.0 : 0.5 + std::fabs(randomMatrix<1, 1>(rng)(0));
    const Jac<2, 3> J2 = randomMatrix<2, 3>(rng);
    const Vec<3> c2 = pulledAcceleration<2, 3>(x2, J2);
    const Vec<3> g2 = pull<2, 3>(x2, J2).f;
    ASSERT_LT((c2 - g2).norm(), 1e-8 * (1.0 + g2.norm()))
        << "pattern " << pat << ": " << c2.transpose() << " vs " << g2.transpose();

    // 2-D leaves with a full SPD metric
    x2.A = randomSpd<2>(rng);
    const Vec<3> c3 = pulledAcceleration<2, 3>(x2, J2);
    const Vec<3> g3 = pull<2, 3>(x2, J2).f;
    ASSERT_LT((c3 - g3).norm(), 1e-8 * (1.0 + g3.norm())) << c3.transpose() << " vs " << g3.transpose();
  }
}

TEST(PulledAcceleration, ClosedFormNormEqualsTheNormOfThePseudoInverseSolution) {
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> pattern(0, 4);
  for (int i = 0; i < 1000; ++i) {
    Rmp<1> x1;
    x1.f = randomMatrix<1, 1>(rng);
    x1.A(0, 0) = (i % 7 == 0) ? 0.0 : 1.3;
    const Jac<1, 3> J1 = randomMatrix<1, 3>(rng);
    const double ref1 = pull<1, 3>(x1, J1).f.norm();
    const double got1 = pulledAccelerationNorm<1, 3>(x1, J1);
    ASSERT_NEAR(got1, ref1, 1e-9 * (1.0 + ref1));
    Rmp<2> x2;
    x2.f = randomMatrix<2, 1>(rng);
    const int pat = pattern(rng);
    if (pat == 4) {
      x2.A = randomSpd<2>(rng);
    } else {
      x2.A(0, 0) = (pat & 1) ? 0.0 : 0.7;
      x2.A(1, 1) = (pat & 2) ? 0.0 : 2.0;
    }
    const Jac<2, 3> J2 = randomMatrix<2, 3>(rng);
    const double ref = pull<2, 3>(x2, J2).f.norm();
    const double got = pulledAccelerationNorm<2, 3>(x2, J2);
    ASSERT_NEAR(got, ref, 1e-8 * (1.0 + ref)) << "pattern " << pat;
  }
}

TEST(MetricSum, RootResolveEqualsSumOfPullbacks) {
  std::mt19937_64 rng(6);
  int compared = 0;
  for (int i = 0; i < 200; ++i) {
    Rmp<1> d;
    d.f = randomMatrix<1, 1>(rng);
    d.A(0, 0) = 2.0;
    Rmp<2> img;
    img.f = randomMatrix<2, 1>(rng);
    img.A = randomSpd<2>(rng);
    const Jac<1, 3> Jd = randomMatrix<1, 3>(rng);
    const Jac<2, 3> Ji = randomMatrix<2, 3>(rng);

    MetricSum<3> root;
    root.add<1>(d, Jd);
    root.add<2>(img, Ji);
    // The regularised solve differs from the exact one by ~ε·cond(M); compare
    // on well-conditioned cases only.
    const Eigen::SelfAdjointEigenSolver<Mat<3>> es(root.metric());
    if (es.eigenvalues().maxCoeff() > 1e4 * es.eigenvalues().minCoeff()) continue;
    const Vec<3> a_root = root.resolve(1e-12);
    const Rmp<3> reference = sum<3>({pull<1, 3>(d, Jd), pull<2, 3>(img, Ji)});
    ASSERT_LT((a_root - reference.f).norm(), 1e-6 * (1.0 + reference.f.norm()))
        << a_root.transpose() << " vs " << reference.f.transpose();
    ASSERT_LT((root.metric() - reference.A).norm(), 1e-12 * reference.A.norm());
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

TEST(MetricSum, RankDeficientMetricGivesAccelerationOnlyWhereItSees) {
  // Only a ground-like leaf: M = e_z e_zᵀ, singular. The solve must give the
  // leaf's own acceleration along z and nothing else.
  Rmp<1> g;
  g.f << 3.0;
  g.A << 1.0;
  MetricSum<3> root;
  root.add<1>(g, (Jac<1, 3>() << 0, 0, 1).finished());
  const Vec<3> a = root.resolve(1e-9);
  EXPECT_NEAR(a.z(), 3.0, 1e-8);
  EXPECT_EQ(a.x(), 0.0);
  EXPECT_EQ(a.y(), 0.0);
}

TEST(MetricSum, AllZeroMetricsGiveZeroNotNaN) {
  Rmp<1> g;
  g.f << 3.0;
  MetricSum<3> root;
  root.add<1>(g, (Jac<1, 3>() << 0, 0, 1).finished());
  const Vec<3> a = root.resolve(1e-9);
  EXPECT_TRUE(a.allFinite());
  EXPECT_TRUE(a.isZero(0.0)) << a.transpose();
}

TEST(ThesisSum, TwoPerpendicularPoliciesWithUnequalWeightsMatchHandComputation) {
  // Leaf 1 on x: J = [1 0 0], A = 2, f = 3  ⇒ pulled (3,0,0), JᵀAf = (6,0,0), w = 2.
  // Leaf 2 on z: J = [0 0 1], A = 1, f = 4  ⇒ pulled (0,0,4), JᵀAf = (0,0,4), w = 1.
  // eq. 3.23: |f| = (2·3 + 1·4)/3 = 10/3. eq. 3.21: direction (6,0,4)/√52.
  Rmp<1> a, b;
  a.f << 3.0;
  a.A << 2.0;
  b.f << 4.0;
  b.A << 1.0;
  ThesisSum<3> s;
  s.add<1>(a, (Jac<1, 3>() << 1, 0, 0).finished());
  s.add<1>(b, (Jac<1, 3>() << 0, 0, 1).finished());
  const Vec<3> f = s.resolve();
  const double mag = 10.0 / 3.0;
  const double n = std::sqrt(52.0);
  EXPECT_NEAR(f.x(), mag * 6.0 / n, 1e-12) << f.transpose();
  EXPECT_NEAR(f.y(), 0.0, 1e-15);
  EXPECT_NEAR(f.z(), mag * 4.0 / n, 1e-12) << f.transpose();
  EXPECT_NEAR(s.magnitude(), mag, 1e-12);
  // The standard sum cannot weigh perpendicular axes: it returns (3, 0, 4).
  MetricSum<3> m;
  m.add<1>(a, (Jac<1, 3>() << 1, 0, 0).finished());
  m.add<1>(b, (Jac<1, 3>() << 0, 0, 1).finished());
  const Vec<3> g = m.resolve(1e-12);
  EXPECT_NEAR(g.x(), 3.0, 1e-9);
  EXPECT_NEAR(g.z(), 4.0, 1e-9);
}

TEST(ThesisSum, WeightGivenExplicitlyOverridesTheMetricMean) {
  // The image leaf's weight comes from the metric as set, not the scaled A.
  Rmp<2> img;
  img.f << 100.0, 0.0;
  img.A = Mat<2>::Identity() * 1e-4;
  Jac<2, 3> J = Jac<2, 3>::Zero();
  J(0, 0) = -100.0;
  J(1, 1) = -100.0;
  Rmp<1> d;
  d.f << 2.0;
  d.A << 1.0;
  ThesisSum<3> s;
  s.add<2>(img, J, 1.0);  // pulled: (−1, 0, 0)
  s.add<1>(d, (Jac<1, 3>() << 0, 0, 1).finished());
  const Vec<3> a_img = pulledAcceleration<2, 3>(img, J);
  EXPECT_NEAR(a_img.x(), -1.0, 1e-12);
  EXPECT_NEAR(s.magnitude(), (1.0 * 1.0 + 1.0 * 2.0) / 2.0, 1e-12);
}

TEST(ThesisSum, OneLeafGivesItsPulledBackAcceleration) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    Rmp<2> x;
    x.f = randomMatrix<2, 1>(rng);
    x.A = Mat<2>::Zero();
    x.A(0, 0) = 1.5;
    x.A(1, 1) = 0.5;
    const Jac<2, 3> J = randomMatrix<2, 3>(rng);
    ThesisSum<3> s;
    s.add<2>(x, J);
    const Vec<3> expected = pull<2, 3>(x, J).f;
    // Direction JᵀAf and pulled acceleration differ in direction unless A ∝ I,
    // so compare the magnitude and that direction is JᵀAf.
    const Vec<3> f = s.resolve();
    ASSERT_NEAR(f.norm(), expected.norm(), 1e-9 * (1.0 + expected.norm()));
    const Vec<3> dir = J.transpose() * x.A * x.f;
    ASSERT_NEAR(f.normalized().dot(dir.normalized()), 1.0, 1e-12);
  }
}

TEST(ThesisSum, IsotropicLeafGivesExactlyItsPulledBackAcceleration) {
  Rmp<1> x;
  x.f << -2.5;
  x.A << 3.0;
  const Jac<1, 3> J = (Jac<1, 3>() << 0.6, 0.0, 0.8).finished();
  ThesisSum<3> s;
  s.add<1>(x, J);
  const Vec<3> f = s.resolve();
  EXPECT_LT((f - Vec<3>(-1.5, 0.0, -2.0)).norm(), 1e-12) << f.transpose();
}

TEST(ThesisSum, ExactlyCancellingLeavesGiveZeroNotNaN) {
  Rmp<1> a, b;
  a.f << 3.0;
  a.A << 1.0;
  b.f << -3.0;
  b.A << 1.0;
  ThesisSum<3> s;
  s.add<1>(a, (Jac<1, 3>() << 1, 0, 0).finished());
  s.add<1>(b, (Jac<1, 3>() << 1, 0, 0).finished());
  const Vec<3> f = s.resolve();
  EXPECT_TRUE(f.allFinite());
  EXPECT_TRUE(f.isZero(0.0)) << f.transpose();
  EXPECT_NEAR(s.magnitude(), 3.0, 1e-15);  // the magnitude alone is well defined
}

TEST(ThesisSum, AllZeroMetricsGiveZeroNotNaN) {
  Rmp<1> a;
  a.f << 3.0;
  Rmp<2> b;
  b.f << 1.0, 2.0;
  ThesisSum<3> s;
  s.add<1>(a, (Jac<1, 3>() << 1, 0, 0).finished());
  s.add<2>(b, Jac<2, 3>::Identity());
  const Vec<3> f = s.resolve();
  EXPECT_TRUE(f.allFinite());
  EXPECT_TRUE(f.isZero(0.0)) << f.transpose();
}

TEST(ThesisSum, NoLeavesGiveZero) {
  ThesisSum<3> s;
  EXPECT_TRUE(s.resolve().isZero(0.0));
}

}  // namespace
}  // namespace rmpcatch::rmp
