#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "rmpcatch/estimation/chi_square.hpp"
#include "rmpcatch/estimation/params.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"

using namespace rmpcatch;
using namespace rmpcatch::estimation;

TEST(ChiSquare, QuantilesMatchClosedFormsForTwoAndFourDof) {
  for (double p : {0.025, 0.5, 0.95, 0.975, 0.9999}) {
    // 2 dof: F(x) = 1 - exp(-x/2).
    EXPECT_NEAR(chiSquareQuantile(p, 2.0), -2.0 * std::log(1.0 - p), 1e-9) << p;
    // 4 dof: F(x) = 1 - exp(-x/2) (1 + x/2).
    const double x = chiSquareQuantile(p, 4.0);
    EXPECT_NEAR(1.0 - std::exp(-0.5 * x) * (1.0 + 0.5 * x), p, 1e-12) << p;
  }
}

TEST(ChiSquare, QuantilesMatchTabulatedValues) {
  EXPECT_NEAR(chiSquareQuantile(0.95, 1.0), 3.841458820694124, 1e-9);  // 1.959964²
  EXPECT_NEAR(chiSquareQuantile(0.95, 3.0), 7.814727903251178, 1e-9);
  // Large dof: Wilson–Hilferty is accurate to ~1e-3 relative there.
  for (double k : {150.0, 300.0, 600.0}) {
    for (double z : {-1.959963984540054, 1.959963984540054}) {
      const double a = 2.0 / (9.0 * k);
      const double wh = k * std::pow(1.0 - a + z * std::sqrt(a), 3);
      const double p = z < 0 ? 0.025 : 0.975;
      EXPECT_NEAR(chiSquareQuantile(p, k) / wh, 1.0, 1e-3) << k << " " << p;
    }
  }
}

TEST(ChiSquare, CdfInvertsQuantile) {
  for (double k : {1.0, 3.0, 6.0, 300.0}) {
    for (double p : {1e-4, 0.3, 0.9999}) EXPECT_NEAR(chiSquareCdf(chiSquareQuantile(p, k), k), p, 1e-10);
  }
}

namespace {
std::string errorOf(const EstimatorParams& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(EstimatorParams, DefaultsAreValid) { EXPECT_EQ(errorOf(EstimatorParams{}), ""); }

TEST(EstimatorParams, ValidationNamesTheFieldAndItsRange) {
  EstimatorParams p;
  p.models[1].mean_sojourn_s = 0.0;
  EXPECT_EQ(errorOf(p), "estimator params: models[1].mean_sojourn_s must be in (0, inf)");
  p = EstimatorParams{};
  p.gate_probability = 1.0;
  EXPECT_EQ(errorOf(p), "estimator params: gate_probability must be in (0, 1)");
  p = EstimatorParams{};
  p.models.clear();
  EXPECT_EQ(errorOf(p), "estimator params: models (count) must be in [1, 4]");
  p = EstimatorParams{};
  p.noise.correlation_time_s = -0.1;
  EXPECT_EQ(errorOf(p), "estimator params: noise.correlation_time_s must be in [0, inf)");
  p = EstimatorParams{};
  p.lost_after_s = std::nan("");
  EXPECT_EQ(errorOf(p), "estimator params: lost_after_s must be in (0, inf)");
  p = EstimatorParams{};
  p.reinit_after_rejections = 0;
  EXPECT_EQ(errorOf(p), "estimator params: reinit_after_rejections must be in [1, inf)");
}

TEST(EstimatorParams, TheEstimatorRefusesBadParameters) {
  EstimatorParams p;
  p.history_s = -1.0;
  EXPECT_THROW(TargetEstimator(p, CameraIntrinsics{}), std::invalid_argument);
}
