// Trajectory::sample as the controller uses it: linear interpolation between
// points, the last point held past the end, the first before the start, yaw
// along the shorter arc.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch {
namespace {

Trajectory threePoints() {
  Trajectory tr;
  tr.t_start_s = 1.0;
  tr.dt_s = 0.01;
  tr.points.resize(3);
  tr.points[0].p_world = Vec3(0, 0, 10);
  tr.points[1].p_world = Vec3(1, 0, 10);
  tr.points[2].p_world = Vec3(1, 2, 12);
  tr.points[0].v_world = Vec3(100, 0, 0);
  tr.points[1].v_world = Vec3(50, 100, 0);
  tr.points[2].v_world = Vec3(0, 200, 200);
  tr.points[2].a_world = Vec3(0, 0, -1);
  tr.points[0].yaw_rad = 3.0;
  tr.points[1].yaw_rad = -3.0;
  tr.points[2].yaw_rad = -2.0;
  return tr;
}

TEST(TrajectorySampling, InterpolatesLinearlyBetweenPoints) {
  const Trajectory tr = threePoints();
  const TrajectoryPoint a = tr.sample(1.0025);
  EXPECT_LT((a.p_world - Vec3(0.25, 0, 10)).norm(), 1e-12) << a.p_world.transpose();
  EXPECT_LT((a.v_world - Vec3(87.5, 25, 0)).norm(), 1e-9) << a.v_world.transpose();
  const TrajectoryPoint b = tr.sample(1.015);
  EXPECT_LT((b.p_world - Vec3(1, 1, 11)).norm(), 1e-9) << b.p_world.transpose();
  EXPECT_LT((b.a_world - Vec3(0, 0, -0.5)).norm(), 1e-9);
}

TEST(TrajectorySampling, HitsPointsExactlyAtTheirTimes) {
  const Trajectory tr = threePoints();
  EXPECT_LT((tr.sample(1.01).p_world - tr.points[1].p_world).norm(), 1e-9);
  EXPECT_LT((tr.sample(1.0).p_world - tr.points[0].p_world).norm(), 1e-15);
}

TEST(TrajectorySampling, HoldsLastPointPastTheEndAndFirstBeforeTheStart) {
  const Trajectory tr = threePoints();
  EXPECT_LT((tr.sample(1.02).v_world - tr.points[2].v_world).norm(), 1e-15);
  for (double t : {1.02, 1.5, 100.0}) {
    const TrajectoryPoint p = tr.sample(t);
    EXPECT_LT((p.p_world - tr.points[2].p_world).norm(), 1e-15) << "t " << t;
    if (t > 1.02) {
      // Past the end: held at rest at the last position.
      EXPECT_EQ(p.v_world.norm(), 0.0) << "t " << t;
      EXPECT_EQ(p.a_world.norm(), 0.0) << "t " << t;
    }
    EXPECT_DOUBLE_EQ(p.yaw_rad, -2.0);
  }
  EXPECT_LT((tr.sample(0.0).p_world - tr.points[0].p_world).norm(), 1e-15);
  EXPECT_LT((tr.sample(std::nan("")).p_world - tr.points[0].p_world).norm(), 1e-15);
}

TEST(TrajectorySampling, YawInterpolatesAcrossPlusMinusPiTheShortWay) {
  const Trajectory tr = threePoints();
  // 3.0 → -3.0 is 0.283 rad through π, not 6 rad through 0.
  const double yaw = tr.sample(1.005).yaw_rad;
  EXPECT_NEAR(std::remainder(yaw - M_PI, 2 * M_PI), 0.0, 1e-9) << "yaw " << yaw;
}

}  // namespace
}  // namespace rmpcatch
