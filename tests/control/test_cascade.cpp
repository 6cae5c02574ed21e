// Each stage of the cascade on hand-checked cases: signs, limits, frames.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/control/cascade.hpp"

namespace rmpcatch::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

Mat3 rotX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

ThrustLimits limits() {
  ThrustLimits l;
  l.max_tilt_rad = 45.0 * kDeg;
  l.collective_min_n = 3.6;
  l.collective_max_n = 32.4;
  return l;
}

TEST(Cascade, PositionErrorAccelerationPointsBackToReference) {
  ControllerParams p;
  TrajectoryPoint ref;
  ref.p_world = Vec3(1.0, 2.0, 10.0);
  const Vec3 a = accelerationCommand(ref, Vec3(2.0, 2.0, 9.0), Vec3::Zero(), Vec3::Zero(), p);
  EXPECT_NEAR(a.x(), -p.kp_xy_per_s2, 1e-12) << "1 m too far along +x → accelerate along -x";
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
  EXPECT_NEAR(a.z(), p.kp_z_per_s2, 1e-12) << "1 m too low → accelerate up";
}

TEST(Cascade, VelocityErrorIsDampedAndFeedForwardAdded) {
  ControllerParams p;
  TrajectoryPoint ref;
  ref.v_world = Vec3(1.0, 0.0, 0.0);
  ref.a_world = Vec3(0.0, 2.0, 0.0);
  const Vec3 a = accelerationCommand(ref, Vec3::Zero(), Vec3(3.0, 0.0, -1.0), Vec3(0.1, 0.2, 0.3), p);
  EXPECT_NEAR(a.x(), -2.0 * p.kv_xy_per_s + 0.1, 1e-12);
  EXPECT_NEAR(a.y(), 2.0 + 0.2, 1e-12);
  EXPECT_NEAR(a.z(), p.kv_z_per_s + 0.3, 1e-12);
  p.acceleration_feedforward = false;
  EXPECT_NEAR(accelerationCommand(ref, Vec3::Zero(), ref.v_world, Vec3::Zero(), p).y(), 0.0, 1e-12);
}

TEST(Cascade, ThrustVectorBalancesGravity) {
  const Vec3 f = thrustVectorFromAcceleration(Vec3(1.0, 0.0, 0.0), 2.0, 9.81);
  EXPECT_NEAR((f - Vec3(2.0, 0.0, 19.62)).norm(), 0.0, 1e-12) << f.transpose();
}

TEST(Cascade, ThrustWithinLimitsIsUnchanged) {
  const LimitedThrust t = limitThrustVector(Vec3(3.0, -4.0, 15.0), limits());
  EXPECT_FALSE(t.limited);
  EXPECT_NEAR((t.thrust_world_n - Vec3(3.0, -4.0, 15.0)).norm(), 0.0, 1e-15);
}

TEST(Cascade, TiltLimitShortensHorizontalThrustAndKeepsVertical) {
  const LimitedThrust t = limitThrustVector(Vec3(30.0, 40.0, 15.0), limits());
  EXPECT_TRUE(t.limited);
  EXPECT_NEAR(t.thrust_world_n.z(), 15.0, 1e-12);
  const double tilt = std::atan2(t.thrust_world_n.head<2>().norm(), t.thrust_world_n.z());
  EXPECT_NEAR(tilt, 45.0 * kDeg, 1e-12) << "tilt " << tilt / kDeg << " deg";
  EXPECT_NEAR(t.thrust_world_n.y() / t.thrust_world_n.x(), 4.0 / 3.0, 1e-12) << "horizontal direction kept";
}

TEST(Cascade, CollectiveLimitServesVerticalFirst) {
  // 30 N up leaves sqrt(32.4² - 30²) N for the horizontal part.
  const LimitedThrust t = limitThrustVector(Vec3(20.0, 0.0, 30.0), limits());
  EXPECT_TRUE(t.limited);
  EXPECT_NEAR(t.thrust_world_n.z(), 30.0, 1e-12);
  EXPECT_NEAR(t.thrust_world_n.norm(), 32.4, 1e-9);
  // More than the maximum straight up: capped, no horizontal part left.
  const LimitedThrust up = limitThrustVector(Vec3(5.0, 0.0, 40.0), limits());
  EXPECT_NEAR((up.thrust_world_n - Vec3(0.0, 0.0, 32.4)).norm(), 0.0, 1e-9) << up.thrust_world_n.transpose();
}

TEST(Cascade, DownwardDemandKeepsMinimumVerticalThrust) {
  const LimitedThrust t = limitThrustVector(Vec3(10.0, 0.0, -5.0), limits());
  EXPECT_TRUE(t.limited);
  EXPECT_NEAR(t.thrust_world_n.z(), 3.6, 1e-12);
  EXPECT_NEAR(t.thrust_world_n.x(), 3.6, 1e-12) << "45° tilt at the minimum vertical thrust";
}

TEST(Cascade, DesiredAttitudeLevelThrustIsPureYaw) {
  EXPECT_LT((desiredAttitude(Vec3(0, 0, 5), 0.0) - Mat3::Identity()).norm(), 1e-12);
  EXPECT_LT((desiredAttitude(Vec3(0, 0, 5), 0.7) - rotZ(0.7)).norm(), 1e-12);
  EXPECT_LT((desiredAttitude(Vec3(0, 0, 5), -2.5) - rotZ(-2.5)).norm(), 1e-12);
}

TEST(Cascade, DesiredAttitudeTiltsBodyZAlongThrust) {
  // Thrust toward +x at yaw 0: pitch +45° about body y (nose down).
  const Mat3 r = desiredAttitude(Vec3(1, 0, 1), 0.0);
  EXPECT_LT((r - rotY(45.0 * kDeg)).norm(), 1e-12) << r;
  // Thrust toward +y at yaw 0: roll -45° about body x.
  EXPECT_LT((desiredAttitude(Vec3(0, 1, 1), 0.0) - rotX(-45.0 * kDeg)).norm(), 1e-12);
  // Thrust toward +y at yaw 90°: the nose points along +y and pitches down.
  const Mat3 r90 = desiredAttitude(Vec3(0, 1, 1), 90.0 * kDeg);
  EXPECT_LT((r90 - rotZ(90.0 * kDeg) * rotY(45.0 * kDeg)).norm(), 1e-12) << r90;
  // Always a rotation, body x in the heading's vertical plane.
  const Mat3 q = desiredAttitude(Vec3(0.3, -0.4, 2.0), 1.2);
  EXPECT_LT((q.transpose() * q - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(q.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(q.col(0).dot(Vec3(-std::sin(1.2), std::cos(1.2), 0.0)), 0.0, 1e-12);
  EXPECT_GT(q.col(0).dot(Vec3(std::cos(1.2), std::sin(1.2), 0.0)), 0.0);
  EXPECT_NEAR(std::atan2(q(1, 0), q(0, 0)), 1.2, 1e-12) << "yaw of the desired attitude";
}

TEST(Cascade, AttitudeErrorIsSineOfAngleAboutTheOffendingAxis) {
  EXPECT_LT((attitudeError(rotX(0.3), Mat3::Identity()) - Vec3(std::sin(0.3), 0, 0)).norm(), 1e-12);
  EXPECT_LT((attitudeError(rotY(-0.2), Mat3::Identity()) - Vec3(0, std::sin(-0.2), 0)).norm(), 1e-12);
  EXPECT_LT((attitudeError(rotZ(0.1), rotZ(0.4)) - Vec3(0, 0, std::sin(-0.3))).norm(), 1e-12);
  EXPECT_LT(attitudeError(rotZ(1.0) * rotY(0.2), rotZ(1.0) * rotY(0.2)).norm(), 1e-15);
  // In body frame: yawed 90°, a desired roll error appears about body x.
  const Vec3 e = attitudeError(rotZ(M_PI / 2), rotZ(M_PI / 2) * rotX(0.25));
  EXPECT_LT((e - Vec3(-std::sin(0.25), 0, 0)).norm(), 1e-12) << e.transpose();
}

TEST(Cascade, RateCommandTurnsBackAndIsClamped) {
  const Vec3 w = rateCommand(Vec3(0.1, -0.05, 0.02), Vec3(8, 8, 2), Vec3(5, 5, 2));
  EXPECT_LT((w - Vec3(-0.8, 0.4, -0.04)).norm(), 1e-12) << w.transpose();
  const Vec3 big = rateCommand(Vec3(1.0, -1.0, 2.0), Vec3(8, 8, 2), Vec3(5, 5, 2));
  EXPECT_LT((big - Vec3(-5, 5, -2)).norm(), 1e-12) << big.transpose();
}

TEST(Cascade, AngularAccelerationDrivesRateToCommand) {
  const Vec3 a = angularAccelerationCommand(Vec3(1, 0, -1), Vec3(0.5, 0.5, 0), Vec3(20, 20, 5));
  EXPECT_LT((a - Vec3(10, -10, -5)).norm(), 1e-12) << a.transpose();
}

TEST(Cascade, TorqueIncludesGyroscopicTerm) {
  const Mat3 j = Vec3(0.0347563, 0.0458929, 0.0977).asDiagonal();
  const Vec3 alpha(1.0, 2.0, 3.0);
  EXPECT_LT((torqueCommand(alpha, Vec3::Zero(), j) - j * alpha).norm(), 1e-15);
  // ω = (1, 1, 0): ω × Jω = (0, 0, Jyy - Jxx).
  const Vec3 tau = torqueCommand(Vec3::Zero(), Vec3(1, 1, 0), j);
  EXPECT_LT((tau - Vec3(0, 0, 0.0458929 - 0.0347563)).norm(), 1e-15) << tau.transpose();
}

TEST(Cascade, CollectiveThrustIsProjectionOnBodyZ) {
  EXPECT_NEAR(collectiveThrust(Vec3(0, 0, 15), Mat3::Identity(), limits()), 15.0, 1e-12);
  EXPECT_NEAR(collectiveThrust(Vec3(0, 0, 15), rotX(60 * kDeg), limits()), 7.5, 1e-12);
  EXPECT_NEAR(collectiveThrust(Vec3(0, 0, 15), rotX(100 * kDeg), limits()), 3.6, 1e-12)
      << "upside down: minimum, never negative";
  EXPECT_NEAR(collectiveThrust(Vec3(0, 0, 50), Mat3::Identity(), limits()), 32.4, 1e-12);
}

}  // namespace
}  // namespace rmpcatch::control
