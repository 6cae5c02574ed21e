// One replanning end to end (thesis §3.6, Algorithm 1): trajectory shape,
// integration, the mode used, the logged accelerations, and each mode's
// dampers and summation, rebuilt independently from the rmp primitives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/planner_test_util.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::planner {
namespace {

using testing::attitude;
using testing::carrierAt;
using testing::detect;
using testing::randomAttitude;

const CameraIntrinsics kCam;

TEST(Replan, TrajectoryHas200PointsTenMillisecondsApartFromTheStateTime) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10));
  Trajectory traj;
  ASSERT_EQ(planner.replan(s, detect(s, Vec3(2, 1, 18), kCam), 3.4, traj), PlanStatus::kPlanned);
  ASSERT_EQ(traj.points.size(), 200u);
  EXPECT_EQ(traj.dt_s, 0.01);
  EXPECT_EQ(traj.t_start_s, 3.4);
  EXPECT_NEAR(traj.duration_s(), 1.99, 1e-12);
}

TEST(Replan, PointCountAndSpacingComeFromTheParameters) {
  PlannerParams p;
  p.num_points = 50;
  p.dt_s = 0.02;
  Planner planner{p, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10));
  Trajectory traj;
  planner.replan(s, detect(s, Vec3(2, 1, 18), kCam), 0.0, traj);
  EXPECT_EQ(traj.points.size(), 50u);
  EXPECT_EQ(traj.dt_s, 0.02);
}

TEST(Replan, FirstPointIsTheCarrierStateAndYawIsHeldAtTheCarrierYaw) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(1, -2, 10), attitude(0.7, 0.1, -0.05), Vec3(0.5, -1.0, 0.2));
  Trajectory traj;
  ASSERT_EQ(planner.replan(s, detect(s, Vec3(3, 0, 17), kCam), 0.0, traj), PlanStatus::kPlanned);
  EXPECT_EQ(traj.points.front().p_world, s.p_world);
  EXPECT_EQ(traj.points.front().v_world, s.v_world);
  for (const TrajectoryPoint& tp : traj.points) ASSERT_NEAR(tp.yaw_rad, 0.7, 1e-12);
}

TEST(Replan, ConsecutivePointsSatisfyTheTrapezoidalRule) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> off(-6.0, 6.0);
  std::normal_distribution<double> vel(0.0, 2.0);
  for (int mode = 0; mode < static_cast<int>(kModeCount); ++mode) {
    Planner planner{PlannerParams{}, kCam};
    planner.setMode(static_cast<Mode>(mode));
    const CarrierState s = carrierAt(Vec3(0, 0, 10), randomAttitude(rng, 0.3),
                                     Vec3(vel(rng), vel(rng), vel(rng)));
    Trajectory traj;
    ASSERT_EQ(planner.replan(s, detect(s, Vec3(off(rng), off(rng), 16), kCam), 0.0, traj),
              PlanStatus::kPlanned);
    const double dt = traj.dt_s;
    for (std::size_t i = 0; i + 1 < traj.points.size(); ++i) {
      const TrajectoryPoint& a = traj.points[i];
      const TrajectoryPoint& b = traj.points[i + 1];
      const Vec3 v_rule = a.v_world + 0.5 * dt * (a.a_world + b.a_world);
      const Vec3 p_rule = a.p_world + 0.5 * dt * (a.v_world + b.v_world);
      ASSERT_LT((b.v_world - v_rule).norm(), 1e-12) << modeName(planner.mode()) << " point " << i;
      ASSERT_LT((b.p_world - p_rule).norm(), 1e-12) << modeName(planner.mode()) << " point " << i;
    }
  }
}

TEST(Replan, AccelerationOfEachPointIsTheRmpAtTheStatePredictedFromThePreviousPoint) {
  // The explicit trapezoid (Heun) evaluates a[i+1] at p[i] + dt v[i] + dt²/2 a[i],
  // v[i] + dt a[i]; the first point's acceleration is the RMP at the state itself.
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10), Quat::Identity(), Vec3(1, 0, 0));
  Trajectory traj;
  PlanReport rep;
  planner.replan(s, detect(s, Vec3(3, 2, 18), kCam), 0.0, traj, &rep);
  const double yaw = traj.points[0].yaw_rad;
  EXPECT_LT((traj.points[0].a_world -
             planner.acceleration(rep.mode, s.p_world, s.v_world, true, rep.p_target_world, yaw, 0.0))
                .norm(),
            1e-12);
  const double dt = traj.dt_s;
  for (std::size_t i = 0; i + 1 < traj.points.size(); i += 37) {
    const TrajectoryPoint& a = traj.points[i];
    const Vec3 p_pred = a.p_world + dt * a.v_world + 0.5 * dt * dt * a.a_world;
    const Vec3 v_pred = a.v_world + dt * a.a_world;
    const Vec3 expected =
        planner.acceleration(rep.mode, p_pred, v_pred, true, rep.p_target_world, yaw, 0.0);
    ASSERT_LT((traj.points[i + 1].a_world - expected).norm(), 1e-12) << "point " << i + 1;
  }
}

TEST(Replan, StationaryTargetInCatchModeEndsCloserThanItStarts) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> off(-2.0, 2.0);  // stays inside the outer fifth
  std::uniform_real_distribution<double> up(6.0, 12.0);
  for (int i = 0; i < 50; ++i) {
    Planner planner{PlannerParams{}, kCam};
    planner.setMode(Mode::kCatch);
    const CarrierState s = carrierAt(Vec3(0, 0, 10), randomAttitude(rng, 0.2));
    const Vec3 target(off(rng), off(rng), 10.0 + up(rng));
    Trajectory traj;
    PlanReport rep;
    ASSERT_EQ(planner.replan(s, detect(s, target, kCam), 0.0, traj, &rep), PlanStatus::kPlanned);
    ASSERT_EQ(rep.mode, Mode::kCatch) << "target " << target.transpose();
    const double d0 = (traj.points.front().p_world - target).norm();
    const double d1 = (traj.points.back().p_world - target).norm();
    EXPECT_LT(d1, d0) << "target " << target.transpose() << " start " << d0 << " end " << d1;
    EXPECT_LT(d1, 0.8 * d0) << "catch should close in within 2 s: start " << d0 << " end " << d1;
  }
}

TEST(Replan, FollowModeMovesTowardTheGoalDistance) {
  Planner far_planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10));
  Trajectory traj;
  PlanReport rep;
  far_planner.replan(s, detect(s, Vec3(3.0, 0.0, 20.0), kCam), 0.0, traj, &rep);  // d ≈ 10.4 m, u ≈ 342 px
  ASSERT_EQ(rep.mode, Mode::kFollow);
  EXPECT_LT((traj.points.back().p_world - rep.p_target_world).norm(), rep.d_m);
  Planner near_planner{PlannerParams{}, kCam};
  near_planner.replan(s, detect(s, Vec3(0.8, 0.0, 12.5), kCam), 0.0, traj, &rep);  // d ≈ 2.6 m
  ASSERT_EQ(rep.mode, Mode::kFollow);
  EXPECT_GT((traj.points.back().p_world - rep.p_target_world).norm(), rep.d_m);
}

TEST(Replan, ReportsTheModeUsedAndTheSwitch) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10));
  Trajectory traj;
  PlanReport rep;
  planner.replan(s, detect(s, Vec3(0.1, 0.0, 18), kCam), 0.0, traj, &rep);  // inner fifth
  EXPECT_EQ(rep.previous_mode, Mode::kFollow);
  EXPECT_EQ(rep.mode, Mode::kCatch);
  EXPECT_EQ(planner.mode(), Mode::kCatch);
  EXPECT_EQ(rep.status, PlanStatus::kPlanned);
  EXPECT_TRUE(rep.target_known && rep.target_in_front);
  EXPECT_NEAR(rep.altitude_m, 10.0, 1e-12);
  EXPECT_NEAR(rep.d_m, std::hypot(0.1, 8.0), 1e-12);
  EXPECT_NEAR(rep.uv_zero_tilt_px.x(), 1140.0 * 0.1 / 8.0, 1e-9);
  EXPECT_EQ(rep.nonfinite_guards, 0);
}

TEST(Replan, LogsPerPolicyAccelerationsThatCombineIntoTheFirstPoint) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10), attitude(0.4, 0.05, 0.0), Vec3(0.3, 0.2, 0.0));
  Trajectory traj;
  PlanReport rep;
  planner.replan(s, detect(s, Vec3(3.0, -1.0, 19.0), kCam), 0.0, traj, &rep);
  ASSERT_EQ(rep.mode, Mode::kFollow);
  const AccelerationBreakdown& b = rep.first;
  EXPECT_EQ(b.a_sum_world, traj.points[0].a_world);
  EXPECT_TRUE(b.a_ground_world.isZero(0.0));  // a_d2g = 0 in follow
  EXPECT_GT(b.a_distance_world.norm(), 0.1);
  EXPECT_GT(b.a_image_world.norm(), 0.1);
  // Thesis sum with equal weights (1, 1): magnitude is the mean of the two.
  EXPECT_NEAR(b.a_sum_world.norm(), 0.5 * (b.a_distance_world.norm() + b.a_image_world.norm()), 1e-12)
      << "distance " << b.a_distance_world.transpose() << " image " << b.a_image_world.transpose();
  EXPECT_NEAR(b.d_m, rep.d_m, 1e-9);
  EXPECT_LT((b.uv_zero_tilt_px - rep.uv_zero_tilt_px).norm(), 1e-9);
}

// Rebuild one mode's acceleration from the rmp primitives and Table 3.1/3.2.
Vec3 referenceAcceleration(const PlannerParams& p, Mode m, const Vec3& pos, const Vec3& vel,
                           const Vec3& target, double yaw, double z_ground) {
  const ModeParams& mp = p.mode(m);
  const DampingColumn& col = p.dampingColumn();
  const rmp::TaskPoint<1> dist = rmp::DistanceMap{target}.at(pos);
  const bool off = dist.x(0) < mp.dampers_off_below_m;
  rmp::DistancePolicy dp;
  dp.d_goal_m = mp.d_goal_m;
  dp.beta_d = (mp.distance_damper && !off) ? col.beta_d * mp.beta_d_scale : 0.0;
  dp.a_d = mp.a_d;
  const rmp::Rmp<1> fd = dp.evaluate(dist.x(0), (dist.J * vel)(0));

  const rmp::ImageMap im = rmp::ImageMap::make(target, yaw, kCam.fx_px, kCam.fy_px, 0.1);
  const rmp::TaskPoint<2> img = im.at(pos);
  rmp::ImagePolicy ip;
  ip.beta_uv = (mp.image_damper && !off) ? col.beta_uv : 0.0;
  ip.a_u_set = mp.a_u;
  ip.a_v_set = mp.a_v;
  const rmp::Rmp<2> fi = ip.evaluate(img.x, img.J * vel, im.height(pos));
  const rmp::Jac<2, 3> Js = rmp::scaleZColumn(img.J, mp.image_z_column_scale);

  rmp::GroundPolicy gp;
  gp.alpha = col.alpha_d2g;
  gp.beta = col.beta_d2g;
  gp.a_d2g = mp.a_d2g;
  const rmp::TaskPoint<1> g = rmp::GroundMap{z_ground}.at(pos);
  const rmp::Rmp<1> fg = gp.evaluate(g.x(0), vel.z());

  Vec3 a;
  if (mp.summation == Summation::kThesis) {
    rmp::ThesisSum<3> s;
    s.add<1>(fd, dist.J, mp.a_d);
    s.add<2>(fi, Js, 0.5 * (mp.a_u + mp.a_v));
    s.add<1>(fg, g.J, mp.a_d2g);
    a = s.resolve();
  } else {
    const rmp::Rmp<3> s = rmp::sum<3>({rmp::pull<1, 3>(fd, dist.J), rmp::pull<2, 3>(fi, Js),
                                       rmp::pull<1, 3>(fg, g.J)});
    a = s.f;
  }
  if (a.norm() > p.accel_limit_mps2) a *= p.accel_limit_mps2 / a.norm();
  return a;
}

TEST(Acceleration, EveryModeMatchesAnIndependentRebuildFromTheTables) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> off(-8.0, 8.0);
  std::uniform_real_distribution<double> up(0.5, 12.0);
  std::normal_distribution<double> vel(0.0, 2.0);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  const double speeds[] = {0.0, 2.0, 4.0};
  for (int i = 0; i < 3000; ++i) {
    PlannerParams p;
    p.target_speed_mps = speeds[i % 3];
    const Mode m = static_cast<Mode>(i % kModeCount);
    if ((i / 5) % 2 == 1) p.mode(m).summation = Summation::kMetricWeighted;
    const Planner planner{p, kCam};
    const Vec3 pos(off(rng), off(rng), 3.0 + up(rng));
    const Vec3 target = pos + Vec3(off(rng) * 0.3, off(rng) * 0.3, up(rng));
    const Vec3 v(vel(rng), vel(rng), vel(rng));
    const double psi = yaw(rng);
    const Vec3 got = planner.acceleration(m, pos, v, true, target, psi, 0.0);
    const Vec3 want = referenceAcceleration(p, m, pos, v, target, psi, 0.0);
    ASSERT_LT((got - want).norm(), 1e-6 * (1.0 + want.norm()))
        << modeName(m) << (p.mode(m).summation == Summation::kThesis ? " thesis" : " metric")
        << " case " << i << ": got " << got.transpose() << " want " << want.transpose();
  }
}

TEST(Acceleration, CatchSwitchesBothDampersOffBelowOnePointFiveMetres) {
  const Planner planner{PlannerParams{}, kCam};
  const Vec3 target(0.0, 0.0, 11.0);
  const Vec3 v(1.0, -0.5, 0.7);
  AccelerationBreakdown near, near_still, far, far_still;
  // d = 1.4 m: velocity does not enter the policies.
  planner.acceleration(Mode::kCatch, Vec3(0.2, 0.0, 9.61), v, true, target, 0.0, 0.0, &near);
  planner.acceleration(Mode::kCatch, Vec3(0.2, 0.0, 9.61), Vec3::Zero(), true, target, 0.0, 0.0, &near_still);
  ASSERT_LT(near.d_m, 1.5);
  EXPECT_EQ(near.f_distance_mps2, near_still.f_distance_mps2);
  EXPECT_EQ(near.f_image_pxps2, near_still.f_image_pxps2);
  // d = 1.6 m: it does.
  planner.acceleration(Mode::kCatch, Vec3(0.2, 0.0, 9.41), v, true, target, 0.0, 0.0, &far);
  planner.acceleration(Mode::kCatch, Vec3(0.2, 0.0, 9.41), Vec3::Zero(), true, target, 0.0, 0.0, &far_still);
  ASSERT_GT(far.d_m, 1.5);
  EXPECT_NE(far.f_distance_mps2, far_still.f_distance_mps2);
  EXPECT_NE(far.f_image_pxps2, far_still.f_image_pxps2);
}

TEST(Acceleration, RecoverSwitchesOnlyTheImageDamperOff) {
  const Planner planner{PlannerParams{}, kCam};
  const Vec3 target(4.0, 1.0, 15.0);
  const Vec3 pos(0, 0, 10);
  AccelerationBreakdown moving, still;
  planner.acceleration(Mode::kRecover, pos, Vec3(1.0, 0.5, -0.3), true, target, 0.0, 0.0, &moving);
  planner.acceleration(Mode::kRecover, pos, Vec3::Zero(), true, target, 0.0, 0.0, &still);
  EXPECT_EQ(moving.f_image_pxps2, still.f_image_pxps2);
  EXPECT_NE(moving.f_distance_mps2, still.f_distance_mps2);
}

TEST(Acceleration, RecoverDistanceHalvesTheDistanceDamper) {
  PlannerParams p;
  p.target_speed_mps = 2.0;  // β_d = 5.0
  const Planner planner{p, kCam};
  const Vec3 target(0.0, 0.0, 30.0);
  const Vec3 pos(0, 0, 10);
  AccelerationBreakdown moving, still;
  planner.acceleration(Mode::kRecoverDistance, pos, Vec3(0, 0, -1.0), true, target, 0.0, 0.0, &moving);
  planner.acceleration(Mode::kRecoverDistance, pos, Vec3::Zero(), true, target, 0.0, 0.0, &still);
  // ḋ = +1 m/s (moving away): damping −0.5·5.0·1.
  EXPECT_NEAR(moving.f_distance_mps2 - still.f_distance_mps2, -2.5, 1e-12);
}

TEST(Acceleration, PreventGroundCrashUsesOnlyTheGroundPolicy) {
  const Planner planner{PlannerParams{}, kCam};
  AccelerationBreakdown b;
  const Vec3 a = planner.acceleration(Mode::kPreventGroundCrash, Vec3(0, 0, 1.5), Vec3(2, 0, -1), true,
                                      Vec3(5, 0, 8), 0.0, 0.0, &b);
  // α/d − β ż = 3/1.5 + 0.5 = 2.5 m/s² straight up.
  EXPECT_NEAR(a.z(), 2.5, 1e-12) << a.transpose();
  EXPECT_EQ(a.x(), 0.0);
  EXPECT_EQ(a.y(), 0.0);
  EXPECT_TRUE(b.a_distance_world.isZero(0.0));
  EXPECT_TRUE(b.a_image_world.isZero(0.0));
}

TEST(Acceleration, GroundHeightFollowsTheTerrainBelowEachPoint) {
  Planner planner{PlannerParams{}, kCam};
  planner.setTerrain([](double x, double) { return x > 0.0 ? 5.0 : 0.0; });  // a 5 m step at x = 0
  const CarrierState s = carrierAt(Vec3(-0.5, 0, 6.5), Quat::Identity(), Vec3(3.0, 0, 0));
  Trajectory traj;
  PlanReport rep;
  ASSERT_EQ(planner.replan(s, Detection{}, 0.0, traj, &rep), PlanStatus::kNoDetection);
  EXPECT_NEAR(rep.altitude_m, 6.5, 1e-12);
  const CarrierState over = carrierAt(Vec3(0.5, 0, 6.5));
  planner.replan(over, Detection{}, 0.0, traj, &rep);  // 1.5 m above the step: ground crash
  EXPECT_EQ(rep.mode, Mode::kPreventGroundCrash);
  EXPECT_EQ(rep.status, PlanStatus::kPlanned);
  EXPECT_NEAR(rep.first.a_sum_world.z(), 2.0, 1e-12);  // α/1.5
}

TEST(Params, PlannerStartsInTheConfiguredInitialMode) {
  PlannerParams p;
  EXPECT_EQ(Planner(p, kCam).mode(), Mode::kFollow);
  p.initial_mode = Mode::kCatch;
  EXPECT_EQ(Planner(p, kCam).mode(), Mode::kCatch);
  Mode m = Mode::kFollow;
  EXPECT_TRUE(modeFromName("recover_distance", &m));
  EXPECT_EQ(m, Mode::kRecoverDistance);
  EXPECT_FALSE(modeFromName("hover", &m));
}

TEST(Params, TargetSpeedPicksTheNearestTable31Column) {
  PlannerParams p;
  const double cases[][2] = {{0.0, 5.0}, {0.9, 5.0}, {1.0, 2.9}, {2.0, 2.9}, {3.2, 1.8}, {4.0, 1.8}, {9.0, 1.8}};
  for (const auto& c : cases) {
    p.target_speed_mps = c[0];
    EXPECT_EQ(p.dampingColumn().beta_uv, c[1]) << "speed " << c[0];
  }
}

TEST(Params, DefaultsAreTable32) {
  const PlannerParams p;
  const ModeParams& f = p.mode(Mode::kFollow);
  const ModeParams& c = p.mode(Mode::kCatch);
  const ModeParams& r = p.mode(Mode::kRecover);
  const ModeParams& g = p.mode(Mode::kPreventGroundCrash);
  const ModeParams& rd = p.mode(Mode::kRecoverDistance);
  EXPECT_EQ(f.a_u + f.a_v + f.a_d + f.a_d2g, 3.0);
  EXPECT_EQ(c.a_d, 4.0);
  EXPECT_EQ(c.d_goal_m, 0.0);
  EXPECT_EQ(c.image_z_column_scale, 0.0);
  EXPECT_EQ(c.dampers_off_below_m, 1.5);
  EXPECT_EQ(r.a_u, 5.0);
  EXPECT_EQ(r.image_z_column_scale, 2.0);
  EXPECT_FALSE(r.image_damper);
  EXPECT_EQ(g.a_u + g.a_v + g.a_d, 0.0);
  EXPECT_EQ(g.a_d2g, 1.0);
  EXPECT_EQ(rd.a_d, 2.0);
  EXPECT_EQ(rd.beta_d_scale, 0.5);
  EXPECT_EQ(f.image_z_column_scale, 0.5);
  for (const ModeParams& m : p.modes) EXPECT_EQ(m.summation, Summation::kThesis);
}

}  // namespace
}  // namespace rmpcatch::planner
