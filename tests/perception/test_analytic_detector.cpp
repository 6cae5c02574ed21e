#include <gtest/gtest.h>

#include "rmpcatch/perception/analytic_detector.hpp"

using namespace rmpcatch;
using namespace rmpcatch::perception;

namespace {
CarrierState hoverAt(const Vec3& p, double yaw = 0.0, double roll = 0.0) {
  CarrierState s;
  s.p_world = p;
  s.q_world_body = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(roll, Vec3::UnitX()));
  return s;
}
AnalyticDetector nominal() { return AnalyticDetector(CameraModel(CameraIntrinsics{}), {}, {}); }
}  // namespace

TEST(AnalyticDetector, TargetStraightAboveIsAtImageCentre) {
  const Detection d = nominal().detect(hoverAt({1, 2, 10}), {1, 2, 15}, 0.25);
  EXPECT_TRUE(d.valid);
  EXPECT_NEAR(d.u_px, 0.0, 1e-12);
  EXPECT_NEAR(d.v_px, 0.0, 1e-12);
  EXPECT_NEAR(d.d_m, 5.0, 1e-12);
  EXPECT_EQ(d.t_s, 0.25);
}

TEST(AnalyticDetector, RollTiltsTheTargetIntoTheImage) {
  // Roll +0.1 rad about body x tilts body +y upwards, so a target straight above
  // appears at v = +f tan(0.1).
  const Detection d = nominal().detect(hoverAt({0, 0, 10}, 0.0, 0.1), {0, 0, 20}, 0.0);
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.u_px, 0.0, 1e-9);
  EXPECT_NEAR(d.v_px, 1140.0 * std::tan(0.1), 1e-9);
}

TEST(AnalyticDetector, OutOfImageIsInvalid) {
  // u = 1140 * 10 / 5 = 2280 > 1024.
  EXPECT_FALSE(nominal().detect(hoverAt({0, 0, 10}), {10, 0, 15}, 0).valid);
  EXPECT_TRUE(nominal().detect(hoverAt({0, 0, 10}), {4, 0, 15}, 0).valid);
}

TEST(AnalyticDetector, BehindOrLevelIsInvalid) {
  EXPECT_FALSE(nominal().detect(hoverAt({0, 0, 10}), {0, 0, 5}, 0).valid);
  EXPECT_FALSE(nominal().detect(hoverAt({0, 0, 10}), {3, 0, 10}, 0).valid);
}

TEST(AnalyticDetector, BeyondRangeIsInvalid) {
  EXPECT_TRUE(nominal().detect(hoverAt({0, 0, 10}), {0, 0, 39.9}, 0).valid);
  EXPECT_FALSE(nominal().detect(hoverAt({0, 0, 10}), {0, 0, 40.1}, 0).valid);
}

TEST(AnalyticDetector, UnderMinimumAreaIsInvalid) {
  // A 64x48 camera (f = 35.6 px): area = f² A / z² = 1267 * 0.0303 / z² px,
  // 4 px at z = 3.10 m.
  const CameraModel tiny = CameraModel(CameraIntrinsics{}).scaled(64, 48);
  const AnalyticDetector det(tiny, {}, {});
  const double z4 = tiny.f() * std::sqrt(0.0303 / 4.0);
  EXPECT_TRUE(det.detect(hoverAt({0, 0, 10}), {0, 0, 10 + z4 - 0.05}, 0).valid);
  EXPECT_FALSE(det.detect(hoverAt({0, 0, 10}), {0, 0, 10 + z4 + 0.05}, 0).valid);
}

TEST(AnalyticDetector, ApparentAreaFollowsSolidAngle) {
  // Straight above: f² A / z². A level patch 45° off-axis at the same depth covers
  // the same image area (a level patch under a level camera is only scaled by f/z).
  const double f = 1000.0, A = 0.03;
  EXPECT_NEAR(apparentAreaPx(f, A, {0, 0, 10}, Vec3::UnitZ()), f * f * A / 100.0, 1e-9);
  EXPECT_NEAR(apparentAreaPx(f, A, {10, 0, 10}, Vec3::UnitZ()), f * f * A / 100.0, 1e-9);
  // Patch tilted by 60° against the optical axis, straight above: cos 60 smaller.
  const Vec3 n(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
  EXPECT_NEAR(apparentAreaPx(f, A, {0, 0, 10}, n), 0.5 * f * f * A / 100.0, 1e-9);
}
