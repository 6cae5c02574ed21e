// The interceptor planner (planner/interceptor.hpp): hand-derived cases for
// each leaf, the envelope, the terrain barrier, the phases, and a point-mass
// closed loop flying its own plans against a moving target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "rmpcatch/planner/interceptor.hpp"

namespace rmpcatch::planner {
namespace {

const CameraIntrinsics kCam;  // 2048x1536, f = 1140 px

AccelerationEnvelope airframe() { return AccelerationEnvelope{}; }

TargetPrediction target(const Vec3& p, const Vec3& v = Vec3::Zero(), double t_s = 0.0) {
  TargetPrediction tp;
  tp.valid = true;
  tp.t_s = t_s;
  tp.p_world = p;
  tp.v_world = v;
  return tp;
}

CarrierState carrier(const Vec3& p, const Vec3& v = Vec3::Zero()) {
  CarrierState s;
  s.p_world = p;
  s.v_world = v;
  return s;
}

InterceptorParams noLeavesButAttractor() {
  InterceptorParams p;
  p.view_metric = 0.0;
  p.ground_metric = 0.0;
  p.target_accel_feedforward = 0.0;
  return p;
}

// The committed climb alone: stage and commit off, so the final approach climbs
// straight on (what the staged climb flies once it has committed).
InterceptorParams committedClimb() {
  InterceptorParams p = noLeavesButAttractor();
  p.final_stage_gap_m = 0.0;
  return p;
}

TEST(Interceptor, ValidationNamesTheFieldAndRange) {
  InterceptorParams p;
  p.capture_speed_mps = 0.0;
  try {
    validate(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner.interceptor.capture_speed_mps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 10]"), std::string::npos) << e.what();
  }
  p = InterceptorParams{};
  p.final_exit_radius_m = 0.1;  // below the enter radius
  EXPECT_THROW(validate(p), std::invalid_argument);
  EXPECT_NO_THROW(validate(InterceptorParams{}));
}

TEST(Interceptor, PredictionIsConstantAccelerationForTwoSecondsThenConstantVelocity) {
  TargetPrediction tp = target(Vec3(1, 2, 3), Vec3(1, 0, 0), 5.0);
  tp.a_world = Vec3(0, 2, 0);
  EXPECT_TRUE(tp.positionAt(6.0).isApprox(Vec3(2, 3, 3)));             // ½·2·1²
  EXPECT_TRUE(tp.positionAt(8.0).isApprox(Vec3(4, 2 + 4 + 4 * 1, 3)));  // ½·2·2² + (2·2)·1
  EXPECT_TRUE(tp.velocityAt(9.0).isApprox(Vec3(1, 4, 0)));
  EXPECT_TRUE(tp.positionAt(4.0).isApprox(tp.p_world));  // never extrapolated backwards
}

// Far from the goal the desired velocity is the closing-speed limit along the
// line to the intercept point; the acceleration is k_v (v_des − v).
TEST(Interceptor, FarAttractorClosesAtTheScheduledClosingSpeed) {
  const InterceptorParams p = noLeavesButAttractor();
  InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(2, 0, 0);
  const TargetPrediction tp = target(Vec3(20, 0, 14), tv);
  const Vec3 pos(0, 0, 10);
  InterceptLeaves lv;
  planner.acceleration(InterceptPhase::kApproach, 0.0, pos, Vec3::Zero(), 0.0, tp, &lv);
  const Vec3 goal0 = tp.p_world - Vec3(0, 0, p.follow_height_m);
  const double v_close = p.closing_speed_base_mps + p.closing_speed_gain * tv.norm();
  const double t_go = (goal0 - pos).norm() / v_close;
  EXPECT_NEAR(lv.time_to_go_s, t_go, 1e-12);
  const Vec3 aim = tp.p_world + tv * t_go - Vec3(0, 0, p.follow_height_m);
  EXPECT_TRUE(lv.goal_world.isApprox(aim, 1e-12));
  EXPECT_TRUE(lv.a_attractor.isApprox(p.velocity_gain_per_s * (aim - pos) / t_go, 1e-12));
}

// At the goal and moving with the target, the approach asks for nothing: the
// damping acts on the velocity relative to the target (no lag, no lead).
TEST(Interceptor, MatchedVelocityBelowTheTargetIsAnEquilibrium) {
  const InterceptorParams p = noLeavesButAttractor();
  InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(3, -1, 0.5);
  const TargetPrediction tp = target(Vec3(5, 5, 20), tv);
  const Vec3 pos = tp.p_world - Vec3(0, 0, p.follow_height_m);
  const Vec3 a = planner.acceleration(InterceptPhase::kApproach, 0.0, pos, tv, 0.0, tp);
  EXPECT_LT(a.norm(), 1e-9);
}

// Final approach: aligned and moving with the target horizontally, within the
// last gap, the carrier is asked to climb at the target's vertical speed +
// capture_speed_mps − capture_speed_margin_mps.
TEST(Interceptor, FinalApproachClimbsAtCaptureSpeedRelativeToTheTarget) {
  const InterceptorParams p = committedClimb();
  InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(2, 1, 0.3);
  const TargetPrediction tp = target(Vec3(0, 0, 15), tv);
  const Vec3 pos(0, 0, 15 - 0.9 * p.final_capture_gap_m);
  const double c = p.capture_speed_mps - p.capture_speed_margin_mps;
  ASSERT_GT(c, 0.0);
  const Vec3 v_eq(tv.x(), tv.y(), tv.z() + c);
  const Vec3 a = planner.acceleration(InterceptPhase::kFinal, 0.0, pos, v_eq, 0.0, tp);
  EXPECT_LT(a.norm(), 1e-6);
  // Slower than that: pushed up by k_final times the shortfall.
  const Vec3 a2 = planner.acceleration(InterceptPhase::kFinal, 0.0, pos, v_eq - Vec3(0, 0, 1), 0.0, tp);
  EXPECT_NEAR(a2.z(), p.final_velocity_gain_per_s * 1.0, 1e-6);  // 1e-9 relative regularisation
}

// The climb profile, by hand: c = 1.5 − 0.1 = 1.4 m/s within the last 0.5 m;
// sqrt(c² + 2 b (Δz − 0.5)) above it (b = 2: 1.4² + 4·1 = 5.96 at Δz = 1.5);
// never more than the fast climb (3 m/s: reached at Δz = 0.5 + (9 − 1.96)/4 =
// 2.26 m); fast ≤ c turns the profile off (c everywhere).
TEST(Interceptor, FinalClimbSpeedBrakesFromTheFastClimbToCaptureSpeed) {
  InterceptorParams p;
  p.capture_speed_mps = 1.5;
  p.capture_speed_margin_mps = 0.1;
  p.final_climb_fast_mps = 3.0;
  p.final_brake_mps2 = 2.0;
  p.final_capture_gap_m = 0.5;
  const InterceptorPlanner planner(p, kCam, airframe(), true);
  EXPECT_DOUBLE_EQ(planner.finalClimbSpeed(0.0), 1.4);
  EXPECT_DOUBLE_EQ(planner.finalClimbSpeed(0.5), 1.4);
  EXPECT_NEAR(planner.finalClimbSpeed(1.5), std::sqrt(5.96), 1e-12);
  EXPECT_NEAR(planner.finalClimbSpeed(2.26), 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(planner.finalClimbSpeed(10.0), 3.0);
  // Braking distance: from 3 m/s to 1.4 at 2 m/s² takes (9 − 1.96) / 4 = 1.76 m.
  for (double dz = 0.6; dz < 2.2; dz += 0.1) {
    const double v = planner.finalClimbSpeed(dz);
    EXPECT_NEAR((v * v - 1.96) / (2 * 2.0), dz - 0.5, 1e-9);
  }
  p.final_climb_fast_mps = 1.0;
  const InterceptorPlanner off(p, kCam, airframe(), true);
  EXPECT_DOUBLE_EQ(off.finalClimbSpeed(5.0), 1.4);
  // The margin must leave a positive capture speed.
  p.capture_speed_margin_mps = 1.5;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// In the braking band the final approach's vertical acceleration is the
// velocity error times the gain plus the profile's derivative along the
// relative motion: (b / w(Δz)) (v_target,z − v_z).
TEST(Interceptor, FinalClimbBrakingHasItsFeedForward) {
  const InterceptorParams p = committedClimb();
  const InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(0, 0, 0);
  const TargetPrediction tp = target(Vec3(0, 0, 15), tv);
  const Vec3 pos(0, 0, 13.8);  // Δz = 1.2: between the gap and the fast climb
  const double w = planner.finalClimbSpeed(1.2);
  ASSERT_GT(w, p.capture_speed_mps - p.capture_speed_margin_mps);
  ASSERT_LT(w, p.final_climb_fast_mps);
  const Vec3 v_on(0, 0, w);  // on the profile: only the braking remains
  const Vec3 a = planner.acceleration(InterceptPhase::kFinal, 0.0, pos, v_on, 0.0, tp);
  EXPECT_NEAR(a.z(), -p.final_brake_mps2, 1e-6);
  // Far below (Δz = 4 m), on the fast climb: no feed-forward, no acceleration.
  const Vec3 a_far = planner.acceleration(InterceptPhase::kFinal, 0.0, Vec3(0, 0, 11), Vec3(0, 0, 3.0), 0.0, tp);
  EXPECT_NEAR(a_far.z(), 0.0, 1e-6);
}

TEST(Interceptor, ViewGuardScalesTheFinalClimbByTheTargetsOffAxisTangent) {
  InterceptorParams p;
  p.final_view_slow = 0.9;
  p.final_view_open = 1.2;
  p.final_view_tolerance_m = 0.15;
  const InterceptorPlanner planner(p, kCam, airframe(), true);
  // n_lim: the smaller half-field tangent, 768 / 1140.
  const double n_lim = 768.0 / 1140.0;
  const Vec3 c(0, 0, 10);
  auto at = [&](double n, double dz) {  // target at off-axis tangent n (tolerance added back)
    return Vec3(n * dz + p.final_view_tolerance_m, 0, 10 + dz);
  };
  EXPECT_DOUBLE_EQ(planner.finalClimbScale(Vec3(0, 0, 12), c), 1.0);          // straight above
  EXPECT_DOUBLE_EQ(planner.finalClimbScale(Vec3(0.15, 0, 10.2), c), 1.0);     // inside the tolerance, close
  EXPECT_NEAR(planner.finalClimbScale(at(0.8 * n_lim, 2.0), c), 1.0, 1e-12);  // below slow
  EXPECT_NEAR(planner.finalClimbScale(at(1.05 * n_lim, 2.0), c), 0.0, 1e-9);  // half-way: hold the gap
  EXPECT_NEAR(planner.finalClimbScale(at(1.2 * n_lim, 2.0), c), -1.0, 1e-9);  // at open: open the gap
  EXPECT_NEAR(planner.finalClimbScale(at(3.0 * n_lim, 2.0), c), -1.0, 1e-12);  // beyond: no faster
  // The same tangent at another depth gives the same scale; direction does not matter.
  EXPECT_NEAR(planner.finalClimbScale(at(1.1 * n_lim, 0.7), c), planner.finalClimbScale(at(1.1 * n_lim, 3.0), c), 1e-9);
  const Vec3 d = at(1.1 * n_lim, 2.0) - c;
  EXPECT_NEAR(planner.finalClimbScale(c + Vec3(0, -d.x(), d.z()), c), planner.finalClimbScale(c + d, c), 1e-12);
  // Off: always the full climb.
  p.final_view_open = 0.0;
  const InterceptorPlanner off(p, kCam, airframe(), true);
  EXPECT_DOUBLE_EQ(off.finalClimbScale(at(3.0 * n_lim, 2.0), c), 1.0);
}

TEST(Interceptor, ViewGuardOpensTheGapWhenTheTargetDriftsOutOfView) {
  InterceptorParams p = committedClimb();
  p.final_velocity_gain_per_s = 1.0;  // every acceleration below inside the envelope (no clamping)
  const InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(0, 0, -0.5);  // descending onto the carrier
  const Vec3 pos(0, 0, 13);
  // Aligned: the desired vertical velocity is the target's plus capture speed.
  const TargetPrediction above = target(Vec3(0, 0, 14), tv);
  const Vec3 a_in = planner.acceleration(InterceptPhase::kFinal, 0.0, pos, Vec3::Zero(), 0.0, above);
  const double w = planner.finalClimbSpeed(1.0);
  const double ff = w > planner.finalClimbSpeed(0.0) ? p.final_brake_mps2 / w * tv.z() : 0.0;
  EXPECT_NEAR(a_in.z(), p.final_velocity_gain_per_s * (tv.z() + w) + ff, 1e-6);
  // 1 m off axis at 1 m of height (outside the view): it opens the gap
  // at capture speed relative to the target, i.e. descends.
  const TargetPrediction beside = target(Vec3(1, 0, 14), tv);
  const Vec3 a_out = planner.acceleration(InterceptPhase::kFinal, 0.0, pos, Vec3::Zero(), 0.0, beside);
  EXPECT_NEAR(a_out.z(), p.final_velocity_gain_per_s * (tv.z() - planner.finalClimbSpeed(0.0)), 1e-6);
}

// The stage profile, by hand (k = 4 /s, b = 2 m/s², fast 3 m/s): zero at the
// stage height (capture height 0.25 + gap 0.1 = 0.35 m), k d within
// d0 = 2 b / k² = 0.25 m above it, sqrt(2 b d) beyond (equal at d0: 1 m/s),
// capped at the fast climb; negative (backing off) closer than the stage.
TEST(Interceptor, StageSpeedHoldsAtTheStageHeightAboveTheCaptureHeight) {
  InterceptorParams p;
  p.final_stage_gap_m = 0.1;
  p.final_stage_gain_per_s = 4.0;
  p.final_brake_mps2 = 2.0;
  p.final_climb_fast_mps = 3.0;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  EXPECT_DOUBLE_EQ(planner.stageHeight(), 0.35);  // the SPEC box's top by default
  double slope = 0.0;
  EXPECT_NEAR(planner.finalStageSpeed(0.35, &slope), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(slope, 4.0);
  EXPECT_NEAR(planner.finalStageSpeed(0.45), 0.4, 1e-12);
  EXPECT_NEAR(planner.finalStageSpeed(0.25), -0.4, 1e-12);  // too close: back off
  EXPECT_NEAR(planner.finalStageSpeed(0.6), 1.0, 1e-12);    // the two branches meet
  EXPECT_NEAR(planner.finalStageSpeed(0.6 + 1e-9), 1.0, 1e-6);
  EXPECT_NEAR(planner.finalStageSpeed(1.35, &slope), 2.0, 1e-12);  // sqrt(2·2·1)
  EXPECT_NEAR(slope, 2.0 / 2.0, 1e-12);                              // b / w
  EXPECT_DOUBLE_EQ(planner.finalStageSpeed(5.0, &slope), 3.0);
  EXPECT_DOUBLE_EQ(slope, 0.0);
  // Under the net rule the capture height is the ring's plane.
  planner.setCaptureHeight(0.12);
  EXPECT_NEAR(planner.finalStageSpeed(0.22), 0.0, 1e-12);
  // Validation: the abort radius may not be inside the commit radius.
  p.final_abort_radius_m = 0.1;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// Stage and commit through plan(): held at the stage height while the target
// is 0.25 m off axis; committed once within the commit radius (the climb then
// accelerates at the commit gain times capture speed); back to the stage when
// the target moves off at 2 m/s (predicted miss 0.1 + 2·0.35/1.4 = 0.6 m);
// never committed outside the final approach; always committed with it off.
TEST(Interceptor, StagedClimbHoldsUntilAlignedThenCommitsAndAbortsOnAPredictedMiss) {
  InterceptorParams p = noLeavesButAttractor();
  p.envelope_margin = 1.0;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  Trajectory out;
  const CarrierState c = carrier(Vec3(0, 0, 10));
  planner.plan(0.0, c, target(Vec3(0.25, 0, 10.35)), out);
  ASSERT_EQ(planner.phase(), InterceptPhase::kFinal);
  EXPECT_FALSE(planner.committed());
  EXPECT_NEAR(planner.firstLeaves().a_attractor.z(), 0.0, 1e-12);  // holding: the stage speed is 0
  planner.plan(0.1, c, target(Vec3(0.1, 0, 10.35)), out);
  EXPECT_TRUE(planner.committed());
  const double cap = p.capture_speed_mps - p.capture_speed_margin_mps;
  EXPECT_NEAR(planner.firstLeaves().a_attractor.z(), p.final_commit_gain_per_s * cap, 1e-9);
  planner.plan(0.2, c, target(Vec3(0.1, 0, 10.35), Vec3(2, 0, 0)), out);
  EXPECT_FALSE(planner.committed());
  planner.plan(0.3, c, target(Vec3(0.1, 0, 10.35)), out);
  EXPECT_TRUE(planner.committed());
  planner.plan(0.4, c, target(Vec3(0.1, 0, 9.0)), out);  // below the carrier: approach
  EXPECT_EQ(planner.phase(), InterceptPhase::kApproach);
  EXPECT_FALSE(planner.committed());
  // Not at the stage height yet (1 m below the target): no commit however aligned.
  planner.plan(0.5, c, target(Vec3(0.0, 0, 11.0)), out);
  EXPECT_EQ(planner.phase(), InterceptPhase::kFinal);
  EXPECT_FALSE(planner.committed());
  p.final_stage_gap_m = 0.0;
  const InterceptorPlanner off(p, kCam, airframe(), true);
  EXPECT_TRUE(off.committed());
}

TEST(Interceptor, PhaseEntersFinalWhenAlignedAndLeavesItWithHysteresis) {
  InterceptorParams p;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  Trajectory out;
  planner.plan(0.0, carrier(Vec3(0, 0, 10)), target(Vec3(2, 0, 14)), out);
  EXPECT_EQ(planner.phase(), InterceptPhase::kApproach);
  planner.plan(0.1, carrier(Vec3(0, 0, 10)), target(Vec3(0.4, 0, 14)), out);
  EXPECT_EQ(planner.phase(), InterceptPhase::kFinal);
  planner.plan(0.2, carrier(Vec3(0, 0, 10)), target(Vec3(2.0, 0, 14)), out);  // between enter and exit
  EXPECT_EQ(planner.phase(), InterceptPhase::kFinal);
  planner.plan(0.3, carrier(Vec3(0, 0, 10)), target(Vec3(2.6, 0, 14)), out);
  EXPECT_EQ(planner.phase(), InterceptPhase::kApproach);
  planner.plan(0.4, carrier(Vec3(0, 0, 10)), TargetPrediction{}, out);
  EXPECT_EQ(planner.phase(), InterceptPhase::kNoTarget);
  // Catching off: never the final approach.
  InterceptorPlanner follower(p, kCam, airframe(), false);
  follower.plan(0.0, carrier(Vec3(0, 0, 10)), target(Vec3(0.1, 0, 14)), out);
  EXPECT_EQ(follower.phase(), InterceptPhase::kApproach);
}

TEST(Interceptor, EveryPlannedAccelerationIsInsideTheAirframeEnvelope) {
  InterceptorParams p;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Trajectory out;
  for (int trial = 0; trial < 300; ++trial) {
    const CarrierState s = carrier(Vec3(10 * u(rng), 10 * u(rng), 10 + 5 * u(rng)),
                                   Vec3(6 * u(rng), 6 * u(rng), 3 * u(rng)));
    const TargetPrediction tp = target(Vec3(20 * u(rng), 20 * u(rng), 15 + 10 * u(rng)),
                                       Vec3(5 * u(rng), 5 * u(rng), 2 * u(rng)));
    planner.plan(0.1 * trial, s, tp, out);
    ASSERT_EQ(out.points.size(), 200u);
    for (const TrajectoryPoint& pt : out.points) {
      ASSERT_TRUE(pt.a_world.allFinite());
      ASSERT_TRUE(airframe().contains(pt.a_world, 1e-9)) << pt.a_world.transpose();
      ASSERT_TRUE(planner.planningEnvelope().contains(pt.a_world, 1e-9)) << pt.a_world.transpose();
    }
  }
  // The planning envelope is the airframe's shrunk by the margin.
  EXPECT_NEAR(planner.planningEnvelope().up_max_mps2(), p.envelope_margin * airframe().up_max_mps2(), 1e-9);
}

// No dive: a target far below (a ground dive) never pulls a plan under the band,
// and a carrier falling fast is braked before the band by the barrier.
TEST(Interceptor, PlansStayAboveTheGroundBand) {
  InterceptorParams p;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  Trajectory out;
  planner.plan(0.0, carrier(Vec3(0, 0, 6), Vec3(0, 0, -4)), target(Vec3(3, 0, 1.0), Vec3(0, 0, -1)), out);
  double z_min = 1e9;
  for (const TrajectoryPoint& pt : out.points) z_min = std::min(z_min, pt.p_world.z());
  EXPECT_GT(z_min, p.ground_band_m - 0.3);
  EXPECT_GT(out.points.back().v_world.z(), -0.5);  // stopped (or climbing) by the end
}

// Terrain ahead: a wall 8 m ahead of a carrier flying at 5 m/s is climbed
// before it is reached; the same planner looking straight down only is not.
TEST(Interceptor, ClimbsASlopeBeforeReachingIt) {
  auto wall = [](double x, double) { return x > 8.0 ? 8.0 : 0.0; };
  const CarrierState s = carrier(Vec3(0, 0, 6), Vec3(5, 0, 0));
  const TargetPrediction tp = target(Vec3(40, 0, 10), Vec3(5, 0, 0));
  InterceptorParams ahead;
  InterceptorPlanner a(ahead, kCam, airframe(), false);
  a.setTerrain(wall);
  InterceptorParams down = ahead;
  down.ground_lookahead_samples = 1;
  InterceptorPlanner b(down, kCam, airframe(), false);
  b.setTerrain(wall);
  Trajectory ta, tb;
  a.plan(0.0, s, tp, ta);
  b.plan(0.0, s, tp, tb);
  EXPECT_TRUE(a.firstLeaves().ground_active);
  EXPECT_FALSE(b.firstLeaves().ground_active);
  EXPECT_GT(ta.points[50].v_world.z(), tb.points[50].v_world.z() + 0.5);
}

// Keep in view: a target near the image edge makes the view leaf pull the
// carrier towards it (normalised coordinates: the same for any intrinsics
// with the same field of view).
TEST(Interceptor, ViewLeafActsNearTheEdgeTheSameForAnyIntrinsics) {
  InterceptorParams p;
  const Vec3 pos(0, 0, 10);
  const TargetPrediction tp = target(Vec3(3.2, 0, 14));  // x/Δz = 0.8 of 0.898 (half width / f)
  CameraIntrinsics small;
  small.width_px = 1024;
  small.height_px = 768;
  small.fx_px = small.fy_px = 570.0;  // same field of view, half the pixels
  InterceptLeaves la, lb;
  InterceptorPlanner(p, kCam, airframe(), false).acceleration(InterceptPhase::kApproach, 0, pos, Vec3::Zero(), 0, tp, &la);
  InterceptorPlanner(p, small, airframe(), false).acceleration(InterceptPhase::kApproach, 0, pos, Vec3::Zero(), 0, tp, &lb);
  EXPECT_TRUE(la.view_active);
  EXPECT_GT(la.a_view.x(), 0.0);
  EXPECT_EQ(la.a_view.z(), 0.0);  // sideways, never a dive
  EXPECT_TRUE(la.a_sum.isApprox(lb.a_sum, 1e-12));
  // Near the centre: inactive.
  InterceptLeaves lc;
  InterceptorPlanner(p, kCam, airframe(), false)
      .acceleration(InterceptPhase::kApproach, 0, pos, Vec3::Zero(), 0, target(Vec3(0.5, 0, 14)), &lc);
  EXPECT_FALSE(lc.view_active);
}

// Closed loop on a point mass with a first-order acceleration lag flying the
// first 0.1 s of each plan: a 4 m/s target is reached from below, the final
// approach's relative speed is near capture_speed_mps, and the carrier passes
// within 0.15 m horizontally of the target's centre.
// A steady push (wind on the carrier's drag): a point mass with an 80 ms
// acceleration lag and a constant extra acceleration d follows a stationary
// target at the standoff (catching off). Without the disturbance estimate the
// carrier settles off the goal, by about d τ_att-worth of the attractor's
// error; with it, d̂ converges to d and the offset goes (docs/PLANNER.md
// "A steady push").
struct PushResult {
  double offset_m = 0.0;
  Eigen::Vector2d d_hat = Eigen::Vector2d::Zero();
};

PushResult followUnderAPush(double tau_s, const Vec3& push) {
  InterceptorParams p;
  p.disturbance_tau_s = tau_s;
  InterceptorPlanner planner(p, kCam, airframe(), false);
  const Vec3 tgt(2, 1, 16);
  Vec3 pos(0, 0, 12), vel = Vec3::Zero(), acc = Vec3::Zero();
  Trajectory out;
  const double dt = 0.002, lag = 0.08;
  for (int k = 0; k < 10000; ++k) {  // 20 s
    const double t = k * dt;
    if (k % 50 == 0) planner.plan(t, carrier(pos, vel), target(tgt, Vec3::Zero(), t), out);
    acc += dt / lag * (out.sample(t).a_world - acc);
    vel += dt * (acc + push);
    pos += dt * vel;
  }
  return {(tgt - pos).head<2>().norm(), planner.disturbance()};
}

TEST(Interceptor, DisturbanceEstimateRemovesTheOffsetOfASteadyPush) {
  const Vec3 push(1.5, -0.5, 0.0);
  const PushResult off = followUnderAPush(0.0, push);
  const PushResult on = followUnderAPush(2.0, push);
  EXPECT_EQ(off.d_hat, Eigen::Vector2d::Zero()) << "tau 0: no estimate";
  EXPECT_GT(off.offset_m, 0.2) << "without it the push holds the carrier off the target";
  EXPECT_LT((on.d_hat - push.head<2>()).norm(), 0.05) << "d_hat " << on.d_hat.transpose();
  EXPECT_LT(on.offset_m, 0.02) << "with it, under the target";
}

TEST(Interceptor, DisturbanceResidualIsBoundedSoAManoeuvreMovesTheEstimateLittle) {
  // One replanning 0.1 s after the first, the carrier 2 m/s off the plan's
  // prediction (a 20 m/s² residual): d̂ moves by at most the residual limit
  // times Δt/τ.
  InterceptorParams p;
  p.disturbance_tau_s = 2.0;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  Trajectory out;
  const TargetPrediction tgt = target(Vec3(0, 0, 16));
  planner.plan(0.0, carrier(Vec3(0, 0, 12)), tgt, out);
  const Vec3 predicted = out.sample(0.1).v_world;
  planner.plan(0.1, carrier(out.sample(0.1).p_world, predicted + Vec3(2.0, 0.0, 0.0)), tgt, out);
  EXPECT_NEAR(planner.disturbance().x(), p.disturbance_residual_limit_mps2 * 0.1 / 2.0, 1e-9);
  EXPECT_NEAR(planner.disturbance().y(), 0.0, 1e-12);
}

TEST(Interceptor, PointMassCatchesAFourMetrePerSecondTargetSlowly) {
  InterceptorParams p;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  const Vec3 tv(4, 1, 0);
  Vec3 tp0(8, -6, 18);
  Vec3 pos(0, 0, 10), vel = Vec3::Zero(), acc = Vec3::Zero();
  Trajectory out;
  const double dt = 0.002, tau = 0.08;
  bool caught = false;
  double rel_speed = 0, miss = 0;
  for (int k = 0; k < 20000 && !caught; ++k) {
    const double t = k * dt;
    const Vec3 tgt = tp0 + tv * t;
    if (k % 50 == 0) planner.plan(t, carrier(pos, vel), target(tgt, tv, t), out);
    const Vec3 a_ref = out.sample(t).a_world;
    acc += dt / tau * (a_ref - acc);
    vel += dt * acc;
    pos += dt * vel;
    const Vec3 rel = tgt - pos;
    if (rel.head<2>().norm() < 0.6 && std::fabs(rel.z()) < 0.25) {
      caught = true;
      rel_speed = (vel - tv).norm();
      miss = rel.head<2>().norm();
    }
  }
  ASSERT_TRUE(caught);
  EXPECT_LT(rel_speed, 2.0);
  EXPECT_GT(rel_speed, 0.8);
  EXPECT_LT(miss, 0.15);
}

// Stage and commit against a manoeuvring target, on a point mass (first-order
// acceleration lag, 80 ms) with a perfect constant-velocity prediction: a
// target flying at 2 m/s along x starts, at one of 53 onsets over the last
// second before the unperturbed capture, to accelerate sideways at 5 or
// 10 m/s² up to 3 m/s. The climb that goes straight on lets the box take the
// target outside the ring after many onsets; the staged climb keeps it inside
// (docs/PLANNER.md "Stage and commit").
struct PointMassCapture {
  bool caught = false;
  double miss_m = 0.0, t_s = 0.0;
};

PointMassCapture flyAgainstSideStep(const InterceptorParams& p, double onset_s, double accel_mps2) {
  InterceptorPlanner planner(p, kCam, airframe(), true);
  Vec3 tp(3, -2, 14), tv(2, 0, 0);
  Vec3 pos(0, 0, 10), vel = Vec3::Zero(), acc = Vec3::Zero();
  Trajectory out;
  const double dt = 0.002, tau = 0.08;
  for (int k = 0; k < 15000; ++k) {
    const double t = k * dt;
    if (t >= onset_s) tv.y() = std::min(3.0, tv.y() + accel_mps2 * dt);
    tp += tv * dt;
    if (k % 50 == 0) planner.plan(t, carrier(pos, vel), target(tp, tv, t), out);
    acc += dt / tau * (out.sample(t).a_world - acc);
    vel += dt * acc;
    pos += dt * vel;
    const Vec3 rel = tp - pos;
    if (rel.head<2>().norm() < 0.6 && std::fabs(rel.z()) < 0.25) return {true, rel.head<2>().norm(), t};
  }
  return {};
}

TEST(Interceptor, PointMassStageAndCommitKeepsASideSteppingTargetInTheRing) {
  InterceptorParams staged;
  InterceptorParams straight;  // the design before stage and commit
  straight.final_stage_gap_m = 0.0;
  straight.final_view_tolerance_m = 0.15;
  auto ringOuts = [](const InterceptorParams& p, double accel) {
    const PointMassCapture still = flyAgainstSideStep(p, 1e9, accel);
    EXPECT_TRUE(still.caught);
    EXPECT_LT(still.miss_m, 0.05);
    int outside = 0;
    for (int i = 0; i <= 52; ++i) {
      const PointMassCapture c = flyAgainstSideStep(p, still.t_s - 1.0 + 0.02 * i, accel);
      EXPECT_TRUE(c.caught);
      outside += c.miss_m > 0.32;
    }
    return outside;
  };
  EXPECT_EQ(ringOuts(staged, 5.0), 0);
  EXPECT_LE(ringOuts(staged, 10.0), 1);
  EXPECT_GE(ringOuts(straight, 5.0), 8);
  EXPECT_GE(ringOuts(straight, 10.0), 4);
}

}  // namespace
}  // namespace rmpcatch::planner

namespace rmpcatch::planner {
namespace {

// A target lapping a circle of radius r about (cx, cy) at height 16 m, two
// laps in the watch's 7 s window, fed to plan() every 0.1 s from a hovering carrier.
InterceptorPlanner watchingACircle(double r, InterceptorParams p = {}) {
  p.watch_window_s = 7.0;
  InterceptorPlanner planner(p, kCam, airframe(), true);
  const double w = 2.0 * M_PI / 3.5, cx = 3.0, cy = -2.0;
  Trajectory out;
  for (int k = 0; k <= 80; ++k) {
    const double t = 0.1 * k;
    const Vec3 pt(cx + r * std::cos(w * t), cy + r * std::sin(w * t), 16.0);
    const Vec3 vt(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
    planner.plan(t, carrier(Vec3(0, 0, 4)), target(pt, vt, t), out);
  }
  return planner;
}

TEST(InterceptorWatch, HoldsUnderTheTracksCentreDeepEnoughToSeeAllOfIt) {
  const InterceptorPlanner planner = watchingACircle(5.0);  // 9 m/s
  ASSERT_TRUE(planner.watching());
  // The centre of two whole laps; the depth by hand: the spread 5 m over
  // 0.7 of the smaller half-field tangent 768/1140 is 10.60 m below 16 m.
  EXPECT_NEAR(planner.watchGoal().x(), 3.0, 0.15);
  EXPECT_NEAR(planner.watchGoal().y(), -2.0, 0.15);
  // (The window's 71 samples over-weight one point: the centre is off by up
  // to 0.15 m, the spread by as much, the depth by that over 0.47.)
  EXPECT_NEAR(planner.watchGoal().z(), 16.0 - 5.0 / (0.7 * 768.0 / 1140.0), 0.35);
  // A wider track is watched from deeper, never beyond watch_depth_max_m.
  EXPECT_NEAR(watchingACircle(8.0).watchGoal().z(), 16.0 - 12.0, 1e-9);
}

TEST(InterceptorWatch, OnlyForAFastTrackAndOnlyWhenOn) {
  EXPECT_FALSE(watchingACircle(1.0).watching()) << "1.8 m/s is below watch_speed_min_mps";
  InterceptorParams off;
  InterceptorPlanner chase(off, kCam, airframe(), true);
  Trajectory out;
  for (int k = 0; k <= 80; ++k)
    chase.plan(0.1 * k, carrier(Vec3(0, 0, 4)), target(Vec3(0.9 * k, 0, 16), Vec3(9, 0, 0), 0.1 * k), out);
  EXPECT_FALSE(chase.watching()) << "watch_window_s = 0 chases";
}

TEST(InterceptorWatch, ViewConeTiltsTowardATargetAtTheEdgeAndCapsTheAccelerationInside) {
  const InterceptorPlanner planner = watchingACircle(5.0);
  ASSERT_TRUE(planner.watching());
  const InterceptorParams& p = planner.params();
  const double g = 9.81;
  // The target 8 m ahead and 8 m up (45° off the axis, beyond 0.7 of the 41.9°
  // half-field): whatever the goal asks, the thrust leans toward it so that it
  // is at most 0.7 of the half-field off the optical axis.
  const double theta_x = p.watch_cone_fraction * std::atan(0.5 * 2048.0 / 1140.0);
  for (const Vec3& v : {Vec3(0, 0, 0), Vec3(-4, 0, 0), Vec3(0, 3, 0)}) {
    const Vec3 c(0, 0, 8);
    const Vec3 a = planner.acceleration(InterceptPhase::kApproach, 8.0, c, v, 0.0,
                                        target(Vec3(8, 0, 16), Vec3::Zero(), 8.0));
    const double tilt_x = std::atan2(a.x(), g + a.z());
    EXPECT_GE(tilt_x, std::atan2(8.0, 8.0) - theta_x - 1e-9) << v.transpose();
    EXPECT_LE(std::fabs(std::atan2(a.y(), g + a.z())), std::atan(0.5 * 1536.0 / 1140.0) * 0.7 + 1e-9);
  }
  // The target straight above: inside the cone, the sideways pull to the
  // far goal is at most watch_accel_max_mps2.
  const Vec3 a = planner.acceleration(InterceptPhase::kApproach, 8.0, Vec3(-20, 15, 5), Vec3::Zero(), 0.0,
                                      target(Vec3(-20, 15, 16), Vec3::Zero(), 8.0));
  EXPECT_LE(a.head<2>().norm(), p.watch_accel_max_mps2 + 1e-9);
  EXPECT_GT(a.head<2>().norm(), 0.5 * p.watch_accel_max_mps2) << "the goal is 25 m away: it pulls";
}

TEST(InterceptorWatch, WithoutTheConeNeitherTiltsTowardTheTargetNorCapsThePull) {
  InterceptorParams p;
  p.watch_cone_fraction = 0.0;
  const InterceptorPlanner planner = watchingACircle(5.0, p);
  ASSERT_TRUE(planner.watching());
  const InterceptorPlanner with_cone = watchingACircle(5.0);  // the same watch with the default cone
  // The target 45° off the axis, the carrier at rest on the watch goal: with
  // the cone the thrust leans towards the target; without it the attractor
  // alone acts (it holds the goal: almost no horizontal acceleration).
  const Vec3 c = planner.watchGoal();
  const TargetPrediction off_axis = target(c + Vec3(8, 0, 8), Vec3::Zero(), 8.0);
  const Vec3 a_free = planner.acceleration(InterceptPhase::kApproach, 8.0, c, Vec3::Zero(), 0.0, off_axis);
  const Vec3 a_cone = with_cone.acceleration(InterceptPhase::kApproach, 8.0, c, Vec3::Zero(), 0.0, off_axis);
  EXPECT_LT(a_free.head<2>().norm(), 0.5) << a_free.transpose();
  EXPECT_GT(a_cone.x(), 2.0) << a_cone.transpose();
  // The goal 25 m away with the target overhead: no watch_accel_max_mps2 cap.
  const Vec3 far = planner.acceleration(InterceptPhase::kApproach, 8.0, c + Vec3(-20, 15, 0), Vec3::Zero(), 0.0,
                                        target(c + Vec3(-20, 15, 11), Vec3::Zero(), 8.0));
  EXPECT_GT(far.head<2>().norm(), 2.0 * p.watch_accel_max_mps2) << far.transpose();
}

}  // namespace
}  // namespace rmpcatch::planner
