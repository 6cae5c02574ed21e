// Soft normalisation, eq. 3.20.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/rmp/soft_normalization.hpp"

namespace rmpcatch::rmp {
namespace {

const SoftNormalization kDistance{1.0, 0.5};
const SoftNormalization kImage{640.0, 0.05};

// Eq. 3.20 written naively; only safe where exp(-2cz/σ) does not overflow.
double naiveH(const SoftNormalization& s, double z) {
  return z + s.sigma * s.c * std::log(1.0 + std::exp(-2.0 * s.c * z / s.sigma));
}

TEST(SoftNormalization, HOfZeroIsSigmaCLn2) {
  EXPECT_NEAR(kDistance.h(0.0), 1.0 * 0.5 * std::log(2.0), 1e-15);
  EXPECT_NEAR(kImage.h(0.0), 640.0 * 0.05 * std::log(2.0), 1e-12);
}

TEST(SoftNormalization, MatchesTheNaiveFormulaWhereThatIsSafe) {
  for (const SoftNormalization& s : {kDistance, kImage}) {
    for (double z = 0.0; z < 50.0 * s.sigma; z += 0.013 * s.sigma) {
      ASSERT_NEAR(s.h(z), naiveH(s, z), 1e-12 * (1.0 + z)) << "sigma " << s.sigma << " z " << z;
    }
  }
}

TEST(SoftNormalization, SoftplusSeriesAgreesWithLog1pAcrossItsBranchPoint) {
  double worst = 0.0;
  for (double a = 0.0; a < 2.0; a += 1e-4) {
    const double ref = std::log1p(std::exp(-a));
    worst = std::fmax(worst, std::fabs(SoftNormalization::softplusNeg(a) - ref));
  }
  EXPECT_LT(worst, 5e-14) << "worst absolute error " << worst;
  // Continuous across the branch point a = 1/4.
  EXPECT_NEAR(SoftNormalization::softplusNeg(std::nextafter(0.25, 0.0)),
              SoftNormalization::softplusNeg(0.25), 5e-14);
}

TEST(SoftNormalization, IsZeroAtZeroAndOdd) {
  EXPECT_EQ(kDistance(0.0), 0.0);
  for (double x : {0.1, 1.0, 3.0, 700.0}) {
    EXPECT_EQ(kDistance(-x), -kDistance(x)) << x;
    EXPECT_EQ(kImage(-x), -kImage(x)) << x;
  }
}

TEST(SoftNormalization, MagnitudeTendsToOneFarBeyondSigma) {
  for (const SoftNormalization& s : {kDistance, kImage}) {
    const double x = 400.0 * s.sigma;
    EXPECT_GT(std::fabs(s(x)), 1.0 - 1e-9) << s(x);
    EXPECT_LE(std::fabs(s(x)), 1.0);
    EXPECT_GT(std::fabs(s(-x)), 1.0 - 1e-9) << s(-x);
  }
}

TEST(SoftNormalization, MagnitudeBelowOneAndIncreasing) {
  for (const SoftNormalization& s : {kDistance, kImage}) {
    double prev = 0.0;
    for (double x = 1e-3 * s.sigma; x < 20.0 * s.sigma; x *= 1.1) {
      const double y = s(x);
      ASSERT_LT(y, 1.0) << x;
      ASSERT_GT(y, prev) << "not increasing at x=" << x;
      prev = y;
    }
  }
}

TEST(SoftNormalization, FiniteAtZeroOneBillionAndBeyond) {
  for (const SoftNormalization& s : {kDistance, kImage}) {
    for (double x : {0.0, 1e9, -1e9, 1e300, -1e300, 1e-300}) {
      const double y = s(x);
      ASSERT_TRUE(std::isfinite(y)) << "x=" << x << " s=" << y;
      ASSERT_LE(std::fabs(y), 1.0);
    }
    EXPECT_NEAR(s(1e9), 1.0, 1e-15);
    EXPECT_TRUE(std::isfinite(s.h(-1e9)));  // h itself is safe for any finite z
  }
}

TEST(SoftNormalization, VectorKeepsDirectionAndSurvivesNormOverflow) {
  const Eigen::Vector2d x(3.0, 4.0);
  const Eigen::Vector2d y = kImage(x);
  EXPECT_NEAR(y.x() / y.y(), 0.75, 1e-15);
  EXPECT_NEAR(y.norm(), 5.0 / kImage.h(5.0), 1e-15);
  EXPECT_TRUE(kImage(Eigen::Vector2d::Zero().eval()).isZero(0.0));
  const Eigen::Vector2d big(3e200, -4e200);  // ‖x‖² overflows
  const Eigen::Vector2d yb = kImage(big);
  ASSERT_TRUE(yb.allFinite()) << yb.transpose();
  EXPECT_NEAR(yb.x(), 0.6, 1e-12);
  EXPECT_NEAR(yb.y(), -0.8, 1e-12);
}

}  // namespace
}  // namespace rmpcatch::rmp
