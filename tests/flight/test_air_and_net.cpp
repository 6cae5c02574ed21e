// Issue 10 in the closed loop: drag against its analytic terminal speed, hover
// in a steady wind, the wind's push on the target, and the net catch rule
// (capture through the ring, too fast, body contact), each against physical sense.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/flight/flight.hpp"
#include "flight/flight_helpers.hpp"
#include "rmpcatch/flight/metrics.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;
using namespace rmpcatch::flight_test;

namespace {

FlightParams interceptorParams(double duration_s = 20.0) {
  FlightParams p;
  p.duration_s = duration_s;
  p.pilot.kind = "interceptor";
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_path.kind = "linear";
  p.target_path.speed_mps = 2.0;
  p.outcome.catch_rule = OutcomeParams::CatchRule::kNet;
  p.world.aero.enabled = true;
  return p;
}

}  // namespace

TEST(Aerodynamics, FallingCarrierReachesTheAnalyticTerminalSpeed) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = 14.0;
  p.carrier_start = Vec3(0, 0, 600);
  p.motors_off_at_s = 0.0;
  p.world.aero.enabled = true;
  Flight f(p);
  f.reset(1);
  f.run();
  ASSERT_EQ(f.outcome(), Outcome::kFollowed);
  const double vt = sim::fallingTerminalSpeed(p.world.aero, f.world().vehicle());
  const double v = -f.world().carrierState().v_world.z();
  EXPECT_NEAR(v / vt, 1.0, 0.02) << "fell at " << v << " m/s, terminal " << vt << " m/s";
  EXPECT_GT(vt, 10.0);  // and drag was really there: free fall would reach 137 m/s
}

TEST(Aerodynamics, WithoutDragTheCarrierFallsFreely) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = 3.0;
  p.carrier_start = Vec3(0, 0, 600);
  p.motors_off_at_s = 0.0;
  Flight f(p);
  f.reset(1);
  f.run();
  // g t minus what the decaying motor thrust (τ = 0.025 s) still gave: within 1 %.
  EXPECT_NEAR(-f.world().carrierState().v_world.z(), 9.81 * 3.0, 0.3);
}

TEST(Wind, HoverInSteadyFiveMetrePerSecondWindHoldsWithinThirtyCentimetres) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = 10.0;
  p.world.aero.enabled = true;
  p.wind.mean_mps = Vec3(5, 0, 0);
  Flight f(p);
  f.reset(1);
  double worst = 0.0, first_second = 0.0;
  while (f.step()) {
    const double e = (f.world().carrierState().p_world - p.carrier_start).norm();
    if (f.time_s() >= 5.0) worst = std::max(worst, e);
    if (f.time_s() <= 1.0) first_second = std::max(first_second, e);
  }
  EXPECT_LT(worst, 0.3) << "hover error after 5 s";
  EXPECT_GT(first_second, 0.02) << "the wind did not push the carrier at all";
  EXPECT_NEAR(f.world().aeroWrench().force_world.x(), f.world().aeroWrench().force_world.norm(), 0.05);
}

TEST(Wind, StillAirLeavesTheTargetOnItsPathAndWindMovesIt) {
  FlightParams p = interceptorParams(3.0);
  p.pilot.kind = "hover";  // the target alone
  Flight still(p);
  still.reset(4);
  still.run();
  EXPECT_EQ(still.targetPosition(), still.targetPath().position());
  p.wind.mean_mps = Vec3(0, 6, 0);
  Flight windy(p);
  windy.reset(4);
  windy.run();
  const Vec3 push = windy.targetPosition() - windy.targetPath().position();
  EXPECT_GT(push.y(), 0.3);  // downwind
  EXPECT_NEAR(push.x(), 0.0, 1e-9);
}

TEST(NetRule, InterceptorCatchesThroughTheRingAtCaptureSpeed) {
  Flight f(interceptorParams());
  for (std::uint64_t seed : {1, 2, 3}) {
    const FlightMetrics m = fly(f, seed);
    ASSERT_EQ(m.outcome, Outcome::kCaught) << "seed " << seed;
    const CaptureEvent& c = f.capture();
    ASSERT_TRUE(c.happened);
    EXPECT_FALSE(c.contact);
    EXPECT_LT(c.miss_m, f.world().net().radius_m);
    EXPECT_NEAR(c.point_body.z(), f.world().net().height_m, 1e-12);
    EXPECT_LE(m.capture_relative_speed_mps, 3.0);
    EXPECT_LT(c.relative_velocity_world.z(), 0.0) << "the target came down into the net";
    EXPECT_EQ(m.capture_horizontal_miss_m, c.miss_m);
  }
}

TEST(NetRule, TooFastIsACollision) {
  FlightParams p = interceptorParams();
  p.outcome.capture_speed_max_mps = 0.5;  // the interceptor arrives at ~1.5 m/s
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCollision);
  EXPECT_FALSE(m.collision_contact);
  EXPECT_GT(m.collision_relative_speed_mps, 0.5);
  EXPECT_TRUE(std::isnan(m.capture_relative_speed_mps));
}

TEST(NetRule, TargetAgainstTheCarriersSideIsABodyContact) {
  FlightParams p = interceptorParams(2.0);
  p.target_path.kind = "stationary";
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = p.carrier_start + Vec3(0.4, 0, 0.02);  // discs of 0.32 m and 0.15 m overlap
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCollision);
  EXPECT_TRUE(m.collision_contact);
  EXPECT_LT(f.simTime_s(), 0.01);
}

TEST(NetRule, TheRingComesFromTheModel) {
  Flight f(interceptorParams(1.0));
  EXPECT_TRUE(f.world().net().present);
  EXPECT_NEAR(f.world().net().radius_m, 0.32, 1e-4);  // models/hexacopter.xml net_rim* (4-digit end points)
  EXPECT_NEAR(f.world().net().height_m, 0.12, 1e-6);
}

TEST(NetRule, BoxRuleTargetTouchesNothing) {
  FlightParams p = interceptorParams(2.0);
  p.outcome.catch_rule = OutcomeParams::CatchRule::kBox;
  p.target_path.kind = "stationary";
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = p.carrier_start + Vec3(0.4, 0, 0.02);
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCaught);  // the SPEC box: 0.4 m < 0.6 m, 0.02 m < 0.25 m
  EXPECT_FALSE(f.world().carrierTouchesTarget());
}
