// Degenerate inputs of issue 3: each gives a finite, documented result
// (docs/PLANNER.md "Degenerate inputs").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/planner_test_util.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::planner {
namespace {

using testing::attitude;
using testing::carrierAt;
using testing::detect;

const CameraIntrinsics kCam;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

::testing::AssertionResult allFinite(const Trajectory& t) {
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const TrajectoryPoint& p = t.points[i];
    if (!p.p_world.allFinite() || !p.v_world.allFinite() || !p.a_world.allFinite() ||
        !std::isfinite(p.yaw_rad)) {
      return ::testing::AssertionFailure() << "point " << i << " p=" << p.p_world.transpose()
                                           << " v=" << p.v_world.transpose()
                                           << " a=" << p.a_world.transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Degenerate, LevelTargetCountsAsOutsideTheImageAndPlansFinitely) {
  // A carrier rolled 60° sees a target level with it; zero-tilt Δz = 0.
  const CarrierState s = carrierAt(Vec3(0, 0, 10), attitude(0.0, 0.0, -M_PI / 3.0));
  const Vec3 target(0.0, 6.0, 10.0);
  const Detection det = detect(s, target, kCam);
  ASSERT_TRUE(det.valid);
  for (Mode m : {Mode::kFollow, Mode::kCatch, Mode::kRecover, Mode::kRecoverDistance}) {
    Planner planner{PlannerParams{}, kCam};
    planner.setMode(m);
    Trajectory traj;
    PlanReport rep;
    ASSERT_EQ(planner.replan(s, det, 0.0, traj, &rep), PlanStatus::kPlanned);
    EXPECT_FALSE(rep.target_in_front);
    EXPECT_EQ(rep.mode, Mode::kRecover) << "from " << modeName(m);  // d = 6 m: not "very close"
    EXPECT_TRUE(allFinite(traj)) << "from " << modeName(m);
    EXPECT_TRUE(rep.uv_zero_tilt_px.allFinite());
  }
}

TEST(Degenerate, TargetBelowTheCarrierIsFinite) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10), attitude(0.0, 2.0, 0.0));  // camera looks down-ish
  const Detection det = detect(s, Vec3(3.0, 1.0, 6.0), kCam);
  ASSERT_TRUE(det.valid);
  Trajectory traj;
  PlanReport rep;
  ASSERT_EQ(planner.replan(s, det, 0.0, traj, &rep), PlanStatus::kPlanned);
  EXPECT_FALSE(rep.target_in_front);
  EXPECT_TRUE(allFinite(traj));
}

TEST(Degenerate, TargetStraightAboveAtVanishingDistanceIsFiniteInCatch) {
  for (double d : {1e-3, 1e-9, 1e-300}) {
    Planner planner{PlannerParams{}, kCam};
    planner.setMode(Mode::kCatch);
    const CarrierState s = carrierAt(Vec3(0, 0, 10), Quat::Identity(), Vec3(0.2, 0.0, 1.0));
    Detection det;
    det.d_m = d;
    det.valid = true;
    Trajectory traj;
    PlanReport rep;
    ASSERT_EQ(planner.replan(s, det, 0.0, traj, &rep), PlanStatus::kPlanned) << d;
    EXPECT_EQ(rep.mode, Mode::kCatch) << "d=" << d;  // very close: no switch to recover
    EXPECT_TRUE(allFinite(traj)) << "d=" << d;
    EXPECT_EQ(rep.nonfinite_guards, 0);
  }
}

TEST(Degenerate, CarrierExactlyAtTheTargetGivesNoDistanceAcceleration) {
  const Planner planner{PlannerParams{}, kCam};
  AccelerationBreakdown b;
  const Vec3 p(1, 2, 10);
  const Vec3 a = planner.acceleration(Mode::kCatch, p, Vec3::Zero(), true, p, 0.0, 0.0, &b);
  EXPECT_TRUE(a.allFinite()) << a.transpose();
  EXPECT_TRUE(b.a_distance_world.isZero(0.0)) << b.a_distance_world.transpose();
}

TEST(Degenerate, AllMetricsZeroGivesZeroAccelerationAndACoastingTrajectory) {
  for (Summation sum : {Summation::kThesis, Summation::kMetricWeighted}) {
    PlannerParams p;
    ModeParams& f = p.mode(Mode::kFollow);
    f.a_u = f.a_v = f.a_d = f.a_d2g = 0.0;
    f.summation = sum;
    p.catching_enabled = false;
    Planner planner{p, kCam};
    const CarrierState s = carrierAt(Vec3(0, 0, 10), Quat::Identity(), Vec3(1.0, 0.0, 0.5));
    Trajectory traj;
    ASSERT_EQ(planner.replan(s, detect(s, Vec3(1, 1, 17), kCam), 0.0, traj), PlanStatus::kPlanned);
    EXPECT_TRUE(allFinite(traj));
    const TrajectoryPoint& last = traj.points.back();
    EXPECT_TRUE(last.a_world.isZero(0.0)) << last.a_world.transpose();
    EXPECT_LT((last.p_world - (s.p_world + 1.99 * s.v_world)).norm(), 1e-12);
  }
}

TEST(Degenerate, PoliciesInBalanceGiveZeroDirectionSumAndZeroAcceleration) {
  // Carrier at the follow goal distance, target at the image centre, at rest:
  // every fᵢ = 0, Σ Aᵢfᵢ = 0 → zero acceleration, not 0/0.
  for (Summation sum : {Summation::kThesis, Summation::kMetricWeighted}) {
    PlannerParams p;
    p.mode(Mode::kFollow).summation = sum;
    const Planner planner{p, kCam};
    const Vec3 a = planner.acceleration(Mode::kFollow, Vec3(0, 0, 10), Vec3::Zero(), true,
                                        Vec3(0, 0, 15), 0.3, 0.0);
    EXPECT_TRUE(a.allFinite());
    EXPECT_LT(a.norm(), 1e-12) << a.transpose();
  }
}

TEST(Degenerate, MissingDetectionLeavesTheLastTrajectoryUntouched) {
  Planner planner{PlannerParams{}, kCam};
  const CarrierState s = carrierAt(Vec3(0, 0, 10));
  Trajectory traj;
  ASSERT_EQ(planner.replan(s, detect(s, Vec3(1, 0, 16), kCam), 0.0, traj), PlanStatus::kPlanned);
  const Trajectory before = traj;
  const Mode mode_before = planner.mode();
  Detection bad[5];
  bad[0].valid = false;
  bad[0].d_m = 5.0;
  bad[1] = detect(s, Vec3(1, 0, 16), kCam);
  bad[1].d_m = kNaN;
  bad[2] = detect(s, Vec3(1, 0, 16), kCam);
  bad[2].d_m = -1.0;
  bad[3] = detect(s, Vec3(1, 0, 16), kCam);
  bad[3].u_px = kInf;
  bad[4] = detect(s, Vec3(1, 0, 16), kCam);
  bad[4].d_m = 0.0;
  for (const Detection& d : bad) {
    PlanReport rep;
    ASSERT_EQ(planner.replan(carrierAt(Vec3(3, 3, 12)), d, 1.0, traj, &rep), PlanStatus::kNoDetection);
    EXPECT_EQ(rep.status, PlanStatus::kNoDetection);
    EXPECT_EQ(planner.mode(), mode_before);
    EXPECT_EQ(traj.t_start_s, before.t_start_s);
    ASSERT_EQ(traj.points.size(), before.points.size());
    EXPECT_EQ(traj.points.back().p_world, before.points.back().p_world);
  }
}

TEST(Degenerate, MissingDetectionBelowTwoMetresPlansAGroundOnlyClimb) {
  Planner planner{PlannerParams{}, kCam};
  Trajectory traj;
  PlanReport rep;
  const CarrierState s = carrierAt(Vec3(0, 0, 1.2), Quat::Identity(), Vec3(0, 0, -1.0));
  ASSERT_EQ(planner.replan(s, Detection{}, 0.0, traj, &rep), PlanStatus::kPlanned);
  EXPECT_EQ(rep.mode, Mode::kPreventGroundCrash);
  EXPECT_FALSE(rep.target_known);
  EXPECT_TRUE(allFinite(traj));
  EXPECT_GT(traj.points.back().v_world.z(), 0.0);
  EXPECT_GT(traj.points.back().p_world.z(), s.p_world.z());
  EXPECT_NEAR(rep.first.a_sum_world.z(), 3.0 / 1.2 + 0.5, 1e-12);
}

TEST(Degenerate, MissingDetectionAboveTheGroundBandKeepsTheLastTrajectory) {
  Planner planner{PlannerParams{}, kCam};
  Trajectory traj;
  const CarrierState low = carrierAt(Vec3(0, 0, 1.5));
  ASSERT_EQ(planner.replan(low, Detection{}, 0.0, traj), PlanStatus::kPlanned);
  ASSERT_EQ(planner.mode(), Mode::kPreventGroundCrash);
  const Vec3 last = traj.points.back().p_world;
  PlanReport rep;
  EXPECT_EQ(planner.replan(carrierAt(Vec3(0, 0, 2.1)), Detection{}, 0.1, traj, &rep), PlanStatus::kPlanned);
  EXPECT_EQ(planner.replan(carrierAt(Vec3(0, 0, 3.0)), Detection{}, 0.2, traj, &rep), PlanStatus::kNoDetection);
  EXPECT_EQ(rep.mode, Mode::kPreventGroundCrash);  // leaving needs the image rule, i.e. a target
  EXPECT_EQ(traj.t_start_s, 0.1);
  EXPECT_NE(traj.points.back().p_world, last);
}

TEST(Degenerate, NonFiniteCarrierStateIsRejectedWithoutTouchingAnything) {
  Planner planner{PlannerParams{}, kCam};
  Trajectory traj;
  CarrierState s = carrierAt(Vec3(0, 0, 10));
  ASSERT_EQ(planner.replan(s, detect(s, Vec3(1, 0, 16), kCam), 0.0, traj), PlanStatus::kPlanned);
  const std::size_t n = traj.points.size();
  const Mode m = planner.mode();
  CarrierState bad = s;
  bad.p_world.x() = kNaN;
  EXPECT_EQ(planner.replan(bad, detect(s, Vec3(1, 0, 16), kCam), 1.0, traj), PlanStatus::kInvalidState);
  bad = s;
  bad.v_world.z() = kInf;
  EXPECT_EQ(planner.replan(bad, detect(s, Vec3(1, 0, 16), kCam), 1.0, traj), PlanStatus::kInvalidState);
  bad = s;
  bad.q_world_body.coeffs().setZero();
  EXPECT_EQ(planner.replan(bad, detect(s, Vec3(1, 0, 16), kCam), 1.0, traj), PlanStatus::kInvalidState);
  EXPECT_EQ(traj.points.size(), n);
  EXPECT_EQ(traj.t_start_s, 0.0);
  EXPECT_EQ(planner.mode(), m);
}

TEST(Degenerate, NonFiniteTerrainMeansNoGroundInformation) {
  Planner planner{PlannerParams{}, kCam};
  planner.setTerrain([](double, double) { return kNaN; });
  const CarrierState s = carrierAt(Vec3(0, 0, 1.0));
  Trajectory traj;
  PlanReport rep;
  ASSERT_EQ(planner.replan(s, detect(s, Vec3(1, 0, 7), kCam), 0.0, traj, &rep), PlanStatus::kPlanned);
  EXPECT_TRUE(std::isinf(rep.altitude_m));
  EXPECT_NE(rep.mode, Mode::kPreventGroundCrash);
  EXPECT_TRUE(allFinite(traj));
}

TEST(Degenerate, UnnormalisedQuaternionIsNormalised) {
  Planner a{PlannerParams{}, kCam}, b{PlannerParams{}, kCam};
  CarrierState s = carrierAt(Vec3(0, 0, 10), attitude(0.5, 0.1, 0.1));
  const Detection det = detect(s, Vec3(1, 2, 16), kCam);
  Trajectory ta, tb;
  a.replan(s, det, 0.0, ta);
  s.q_world_body.coeffs() *= 3.0;
  b.replan(s, det, 0.0, tb);
  EXPECT_LT((ta.points.back().p_world - tb.points.back().p_world).norm(), 1e-9);
}

}  // namespace
}  // namespace rmpcatch::planner
