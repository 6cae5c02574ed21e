// Exposure blur maths (perception/exposure.hpp) against brute force.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/perception/exposure.hpp"

using namespace rmpcatch;
using namespace rmpcatch::perception;

namespace {

// The lit area by brute force: a fine grid of points, each lit when the moving
// disc covers it for at least `f` of the exposure (200 time samples).
double bruteForceArea(double area_px, double smear_px, double f) {
  const double r = std::sqrt(area_px / M_PI);
  const double h = 0.02;  // grid step, px
  const int steps = 200;
  double lit = 0.0;
  for (double y = -r; y <= r; y += h) {
    for (double x = -r; x <= smear_px + r; x += h) {
      int covered = 0;
      for (int k = 0; k < steps; ++k) {
        const double cx = smear_px * (k + 0.5) / steps;
        if ((x - cx) * (x - cx) + y * y <= r * r) ++covered;
      }
      if (covered >= f * steps) lit += h * h;
    }
  }
  return lit;
}

}  // namespace

TEST(Exposure, SweptDiscAreaMatchesBruteForce) {
  const double f = 160.0 / 255.0;
  EXPECT_DOUBLE_EQ(sweptDiscAreaPx(50.0, 0.0, f), 50.0);
  for (double smear : {0.5, 2.0, 5.0, 9.0}) {
    const double closed = sweptDiscAreaPx(50.0, smear, f);
    const double brute = bruteForceArea(50.0, smear, f);
    EXPECT_NEAR(closed, brute, 0.02 * 50.0) << "smear " << smear;
  }
  // Half lit: the area does not change with a short smear; more than half: it shrinks.
  EXPECT_NEAR(sweptDiscAreaPx(50.0, 3.0, 0.5), bruteForceArea(50.0, 3.0, 0.5), 1.0);
  EXPECT_LT(sweptDiscAreaPx(50.0, 3.0, f), 50.0);
  // Too fast: nothing is lit long enough (f L > 2R).
  const double r = std::sqrt(50.0 / M_PI);
  EXPECT_EQ(sweptDiscAreaPx(50.0, 2.0 * r / f + 0.1, f), 0.0);
  EXPECT_GT(sweptDiscAreaPx(50.0, 2.0 * r / f - 0.5, f), 0.0);
}

TEST(Exposure, BackExtrapolationUndoesConstantMotion) {
  CarrierState s;
  s.p_world = Vec3(1, 2, 10);
  s.v_world = Vec3(2, -1, 0.5);
  s.omega_body = Vec3(0.0, 0.0, 2.0);  // yawing at 2 rad/s
  s.q_world_body = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const CarrierState b = backExtrapolate(s, 0.01);
  EXPECT_LT((b.p_world - Vec3(0.98, 2.01, 9.995)).norm(), 1e-12);
  const double yaw = 2.0 * std::atan2(b.q_world_body.z(), b.q_world_body.w());
  EXPECT_NEAR(yaw, 0.3 - 0.02, 1e-12);
  ExposureParams e;
  e.exposure_s = 0.02;
  e.samples = 4;
  EXPECT_TRUE(e.enabled());
  EXPECT_DOUBLE_EQ(e.offset_s(0), 0.0025);
  EXPECT_DOUBLE_EQ(e.offset_s(3), 0.0175);
}
