// The pointed camera's maths (perception/gimbal.hpp): the cone, the slew rate,
// the mount's rotation and a projection through it, each against a hand check.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/perception/gimbal.hpp"

namespace rmpcatch::perception {
namespace {

constexpr double kDeg = M_PI / 180.0;

GimbalParams params(double max_deg, double rate_dps) {
  GimbalParams p;
  p.enabled = true;
  p.max_angle_rad = max_deg * kDeg;
  p.rate_rad_s = rate_dps * kDeg;
  return p;
}

TEST(Gimbal, StartsCentredAndReachesAnAimInsideTheCone) {
  Gimbal g(params(80, 1000));
  EXPECT_NEAR((g.axisBody() - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  const Vec3 aim(1.0, 0.0, 1.0);  // 45 deg off the vertical, level body
  g.point(Quat::Identity(), aim, 1.0);
  EXPECT_NEAR((g.axisBody() - aim.normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(g.angle(), 45.0 * kDeg, 1e-12);
}

TEST(Gimbal, AnAimBeyondTheConeStopsOnItsEdgeTowardsTheAim) {
  Gimbal g(params(60, 1000));
  g.point(Quat::Identity(), Vec3(0.0, -3.0, 0.2), 1.0);  // 86 deg off: beyond 60
  EXPECT_NEAR(g.angle(), 60.0 * kDeg, 1e-12);
  // On the edge, in the aim's azimuth: (0, -sin 60, cos 60).
  EXPECT_NEAR((g.axisBody() - Vec3(0.0, -std::sin(60 * kDeg), std::cos(60 * kDeg))).norm(), 0.0, 1e-12);
  g.point(Quat::Identity(), Vec3(0.0, 0.0, -1.0), 1.0);  // straight down: no azimuth, the cone's edge is undefined
  EXPECT_LE(g.angle(), 60.0 * kDeg + 1e-12);
}

TEST(Gimbal, TurnsAtMostItsRateAlongTheGreatCircle) {
  Gimbal g(params(80, 90));  // 90 deg/s
  const Vec3 aim(std::sin(60 * kDeg), 0.0, std::cos(60 * kDeg));
  for (int k = 1; k <= 5; ++k) {
    g.point(Quat::Identity(), aim, 0.1);  // 9 deg a step
    EXPECT_NEAR(g.angle(), std::min(9.0 * k, 60.0) * kDeg, 1e-12) << k;
    EXPECT_NEAR(g.axisBody().y(), 0.0, 1e-15);  // in the plane of the turn
  }
  for (int k = 0; k < 3; ++k) g.point(Quat::Identity(), aim, 0.1);
  EXPECT_NEAR((g.axisBody() - aim).norm(), 0.0, 1e-12);  // reached after 60/9 steps, then held
}

TEST(Gimbal, AimsInTheBodyFrameOfATiltedCarrier) {
  Gimbal g(params(80, 1000));
  // A body rolled 30 deg about world x: world up is, in the body, (0, sin 30, cos 30)...
  const Quat q(Eigen::AngleAxisd(30 * kDeg, Vec3::UnitX()));
  g.point(q, Vec3::UnitZ(), 1.0);
  EXPECT_NEAR((q * g.axisBody() - Vec3::UnitZ()).norm(), 0.0, 1e-12);  // ...and the camera looks straight up
  EXPECT_NEAR(g.angle(), 30.0 * kDeg, 1e-12);
}

TEST(Gimbal, MountTakesTheCentredAxisToTheOpticalAxisAndProjectsTheAimOnTheImageCentre) {
  Gimbal g(params(80, 1000));
  const Quat q_wb(Eigen::AngleAxisd(0.4, Vec3(0.3, -0.2, 1.0).normalized()));
  const Vec3 p_carrier(1.0, 2.0, 3.0), target(4.0, -1.0, 7.0);
  g.point(q_wb, target - p_carrier, 1.0);
  const Quat m = g.mount();
  EXPECT_NEAR((m * Vec3::UnitZ() - g.axisBody()).norm(), 0.0, 1e-12);
  // The camera frame is the world through q_wb * mount: the aim lies on its +z.
  const Vec3 in_cam = (q_wb * m).conjugate() * (target - p_carrier);
  EXPECT_NEAR(in_cam.x() / in_cam.z(), 0.0, 1e-12);
  EXPECT_NEAR(in_cam.y() / in_cam.z(), 0.0, 1e-12);
  EXPECT_GT(in_cam.z(), 0.0);
}

TEST(Gimbal, AZeroOrNonFiniteAimKeepsTheAxisAndParamsAreChecked) {
  Gimbal g(params(80, 1000));
  g.point(Quat::Identity(), Vec3(1.0, 0.0, 1.0), 1.0);
  const Vec3 before = g.axisBody();
  g.point(Quat::Identity(), Vec3::Zero(), 1.0);
  g.point(Quat::Identity(), Vec3(NAN, 0.0, 1.0), 1.0);
  EXPECT_EQ(g.axisBody(), before);
  g.reset();
  EXPECT_EQ(g.axisBody(), Vec3::UnitZ());
  EXPECT_STREQ(gimbalParamsError(params(80, 100)), "");
  EXPECT_STRNE(gimbalParamsError(params(0, 100)), "");
  EXPECT_STRNE(gimbalParamsError(params(91, 100)), "");
  EXPECT_STRNE(gimbalParamsError(params(80, 0)), "");
}

}  // namespace
}  // namespace rmpcatch::perception
