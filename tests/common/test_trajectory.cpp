// Trajectories built from a state (common/types.hpp): the hold and the brake
// to rest, against the constant-deceleration closed form.
#include <gtest/gtest.h>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch {
namespace {

TEST(Trajectory, BrakingDeceleratesToRestAlongTheVelocityThenHolds) {
  // 4 m/s along (0.6, 0.8, 0) braking at 2 m/s²: rest after 2 s, 4 m on.
  const Vec3 p0(1, 2, 10), v0(2.4, 3.2, 0), u(0.6, 0.8, 0);
  const Trajectory tr = brakingTrajectory(p0, v0, 0.3, 5.0, 2.0);
  EXPECT_DOUBLE_EQ(tr.t_start_s, 5.0);
  EXPECT_NEAR(tr.duration_s(), 2.0, 1e-9);
  const TrajectoryPoint mid = tr.sample(6.0);
  EXPECT_LT((mid.p_world - (p0 + 3.0 * u)).norm(), 1e-9);  // 4·1 − ½·2·1²
  EXPECT_LT((mid.v_world - 2.0 * u).norm(), 1e-9);
  EXPECT_LT((mid.a_world + 2.0 * u).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(mid.yaw_rad, 0.3);
  const TrajectoryPoint end = tr.sample(9.0);  // held after the end
  EXPECT_LT((end.p_world - (p0 + 4.0 * u)).norm(), 1e-9);
  EXPECT_LT(end.v_world.norm(), 1e-9);
  EXPECT_LT(end.a_world.norm(), 1e-12);
  // At rest it is a hold.
  const Trajectory hold = brakingTrajectory(p0, Vec3::Zero(), 0.0, 0.0, 2.0);
  ASSERT_EQ(hold.points.size(), 1u);
  EXPECT_EQ(hold.points.front().p_world, p0);
}

}  // namespace
}  // namespace rmpcatch
