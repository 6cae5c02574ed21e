// The evading intruder (sim/evader.hpp): its bounds (speed, acceleration,
// floor) at every step, its reaction delay and view cone, and each strategy
// against what it is defined to do: flee away and up, jink at a rate that
// grows as the carrier closes, break sideways when the time to go falls under
// the threshold; the same seed gives the same flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rmpcatch/sim/evader.hpp"

namespace {

using rmpcatch::Vec3;
using namespace rmpcatch::sim;

constexpr double kDt = 0.002;

// Flies the evader for `seconds` with the carrier at a fixed point; checks the bounds at every step.
void fly(Evader& e, const EvaderParams& p, double t0, double seconds, const Vec3& carrier, const Vec3& carrier_v = Vec3::Zero()) {
  Vec3 v_prev = e.velocity();
  for (double t = t0; t < t0 + seconds - 1e-12; t += kDt) {
    e.step(t, kDt, carrier, carrier_v);
    ASSERT_LE(e.velocity().norm(), p.speed_max_mps + 1e-9);
    ASSERT_LE((e.velocity() - v_prev).norm() / kDt, p.accel_max_mps2 + 1e-6);
    ASSERT_GE(e.position().z(), p.floor_z_m - 0.05);
    v_prev = e.velocity();
  }
}

TEST(Evader, FleesAwayFromTheCarrierAndUpWithinItsBounds) {
  EvaderParams p;
  p.strategy = EvadeStrategy::kFlee;
  p.speed_max_mps = 5.0, p.accel_max_mps2 = 4.0, p.flee_up_weight = 0.5, p.sense_range_m = 100.0;
  Evader e(p, Vec3(0, 0, 10), Vec3::UnitY(), 1);
  fly(e, p, 0.0, 4.0, Vec3(-5, 0, 5));  // carrier 5 m behind (−x) and 5 m below
  // At full speed along the direction away from the carrier, tilted up by 0.5
  // (the carrier stands still: the reaction delay does not move it).
  const Vec3 away = (e.position() - Vec3(-5, 0, 5)).normalized();
  const Vec3 want = (away + 0.5 * Vec3::UnitZ()).normalized() * 5.0;
  EXPECT_LT((e.velocity() - want).norm(), 0.1) << e.velocity().transpose();
  EXPECT_GT(e.position().z(), 20.0) << "it climbs away";
  EXPECT_TRUE(e.aware());
}

TEST(Evader, CruisesUntilItNoticesAndReactsOneReactionTimeLate) {
  EvaderParams p;
  p.reaction_s = 0.5, p.sense_range_m = 10.0, p.cruise_speed_mps = 2.0;
  Evader e(p, Vec3(0, 0, 10), Vec3::UnitX(), 2);
  fly(e, p, 0.0, 1.0, Vec3(0, 0, -100));  // far below: out of range
  EXPECT_FALSE(e.aware());
  EXPECT_LT((e.velocity() - Vec3(2, 0, 0)).norm(), 1e-9) << "cruising along its heading";
  // The carrier appears 5 m below at t = 1: noticed at t = 1.5, not before.
  const Vec3 near(e.position() - Vec3(0, 0, 5));
  fly(e, p, 1.0, 0.498, near);
  EXPECT_FALSE(e.aware());
  fly(e, p, 1.498, 0.004, near);
  EXPECT_TRUE(e.aware());
}

TEST(Evader, SeesOnlyInsideItsDownwardCone) {
  EvaderParams p;
  p.sense_half_angle_rad = M_PI / 3.0, p.reaction_s = 0.0;
  Evader above(p, Vec3(0, 0, 10), Vec3::UnitX(), 3);
  fly(above, p, 0.0, 0.1, Vec3(0, 0, 13));  // above it: outside the cone
  EXPECT_FALSE(above.aware());
  Evader below(p, Vec3(0, 0, 10), Vec3::UnitX(), 3);
  fly(below, p, 0.0, 0.1, Vec3(1, 0, 7));  // 18° off straight down
  EXPECT_TRUE(below.aware());
}

TEST(Evader, JinksMoreOftenAsTheCarrierCloses) {
  EvaderParams p;
  p.strategy = EvadeStrategy::kJink;
  p.sense_range_m = 100.0, p.reaction_s = 0.0, p.speed_max_mps = 3.0;
  p.jink_rate_far_hz = 0.5, p.jink_rate_near_hz = 4.0, p.jink_far_m = 10.0, p.jink_near_m = 2.0;
  // The carrier kept at a fixed offset below (range 1 m: the near rate; 30 m: the far rate), 20 s.
  auto count = [&](double range) {
    Evader e(p, Vec3(0, 0, 10), Vec3::UnitX(), 4);
    for (double t = 0; t < 20.0 - 1e-12; t += kDt) e.step(t, kDt, e.position() - Vec3(0, 0, range), Vec3::Zero());
    return e.jinks();
  };
  const int near = count(1.0), far = count(30.0);
  // Poisson means 80 and 10 (+1 for the first draw): within ~4 sigma.
  EXPECT_GT(near, 45);
  EXPECT_LT(near, 120);
  EXPECT_GT(far, 1);
  EXPECT_LT(far, 25);
}

TEST(Evader, BreaksSidewaysWhenTheTimeToGoFallsUnderTheThreshold) {
  EvaderParams p;
  p.strategy = EvadeStrategy::kBreak;
  p.reaction_s = 0.0, p.sense_range_m = 100.0, p.cruise_speed_mps = 0.0, p.break_time_to_go_s = 1.0;
  p.speed_max_mps = 5.0, p.accel_max_mps2 = 8.0;
  Evader e(p, Vec3(0, 0, 10), Vec3::UnitX(), 5);
  // The carrier climbs at it from 20 m below at 5 m/s: t_go = 1 s at 5 m.
  double broke_at_range = -1.0;
  for (double t = 0; t < 3.8 - 1e-12; t += kDt) {
    const Vec3 c(0.3, 0, 10 - 20 + 5 * t);
    const double range = (e.position() - c).norm();
    e.step(t, kDt, c, Vec3(0, 0, 5));
    if (e.breaking() && broke_at_range < 0) broke_at_range = range;
  }
  EXPECT_NEAR(broke_at_range, 5.0, 0.05);
  // Level and perpendicular to the line of sight (nearly vertical): sideways.
  EXPECT_NEAR(e.velocity().z(), 0.0, 0.2);
  EXPECT_GT(e.velocity().head<2>().norm(), 4.2);
}

TEST(Evader, NeverBelowItsFloorAndTheSameSeedFliesTheSame) {
  EvaderParams p;
  p.strategy = EvadeStrategy::kJink;
  p.reaction_s = 0.0, p.floor_z_m = 8.0, p.jink_cone_rad = M_PI;  // any direction, down too
  Evader a(p, Vec3(0, 0, 9), Vec3::UnitX(), 6), b(p, Vec3(0, 0, 9), Vec3::UnitX(), 6), c(p, Vec3(0, 0, 9), Vec3::UnitX(), 7);
  fly(a, p, 0.0, 10.0, Vec3(0, 0, 9));
  fly(b, p, 0.0, 10.0, Vec3(0, 0, 9));
  fly(c, p, 0.0, 10.0, Vec3(0, 0, 9));
  EXPECT_EQ(a.position(), b.position());
  // Diving straight at the floor from 4 m over it at its top speed: never under it.
  EvaderParams d = p;
  d.strategy = EvadeStrategy::kFlee, d.flee_up_weight = 0.0, d.cruise_speed_mps = d.speed_max_mps;
  Evader diver(d, Vec3(0, 0, 12), -Vec3::UnitZ(), 1);
  double lowest = 1e9;
  for (int k = 0; k < 5000; ++k) {
    diver.step(k * 0.002, 0.002, Vec3(0, 0, 14), Vec3::Zero());  // the carrier above: away is down
    lowest = std::min(lowest, diver.position().z());
  }
  EXPECT_GE(lowest, 8.0);
  EXPECT_LT(lowest, 8.2);
  EXPECT_NE(a.position(), c.position());
}

// An agent's command (PursuitEvasionEnv): sense() tells what the next step
// acts on; the strategy's own velocity as a command flies the same path bit for
// bit; any command keeps the bounds, also reversing at full acceleration on the
// way down to the floor (the vertical braking is served first there).
TEST(Evader, SenseIsWhatTheNextStepActsOn) {
  EvaderParams p;
  p.reaction_s = 0.1, p.sense_range_m = 10.0;
  Evader e(p, Vec3(0, 0, 10), Vec3::UnitX(), 1);
  Vec3 sp, sv;
  for (int k = 0; k < 400; ++k) {
    const double t = k * kDt;
    const Vec3 carrier(-20.0 + 0.05 * k, 0.0, 5.0), cv(25.0, 0.0, 0.0);  // comes into range, passes by
    const bool will = e.sense(t, carrier, cv, sp, sv);
    e.step(t, kDt, carrier, cv);
    ASSERT_EQ(will, e.aware()) << k;
    if (will) ASSERT_LE((sp - carrier).norm(), 0.05 * (0.1 / kDt) + 1e-9);  // one reaction time old
  }
}

TEST(Evader, TheStrategysVelocityAsACommandFliesTheSamePath) {
  EvaderParams p;
  p.strategy = EvadeStrategy::kFlee;
  p.sense_range_m = 100.0, p.reaction_s = 0.0, p.flee_up_weight = 0.5;
  Evader scripted(p, Vec3(0, 0, 10), Vec3::UnitY(), 3), agent(p, Vec3(0, 0, 10), Vec3::UnitY(), 3);
  const Vec3 carrier(-5, 1, 5);
  for (int k = 0; k < 1000; ++k) {
    Vec3 sp, sv;
    ASSERT_TRUE(agent.sense(k * kDt, carrier, Vec3::Zero(), sp, sv));
    const Vec3 away = (agent.position() - sp).normalized();
    agent.setCommand((away + p.flee_up_weight * Vec3::UnitZ()).normalized() * p.speed_max_mps);
    scripted.step(k * kDt, kDt, carrier, Vec3::Zero());
    agent.step(k * kDt, kDt, carrier, Vec3::Zero());
    ASSERT_EQ(scripted.position(), agent.position()) << k;
    ASSERT_EQ(scripted.velocity(), agent.velocity()) << k;
  }
  agent.setCommand(Vec3(100, 0, 0));
  EXPECT_DOUBLE_EQ(agent.command().norm(), p.speed_max_mps);
}

TEST(Evader, AnyCommandKeepsTheBoundsDownToTheFloor) {
  EvaderParams p;
  p.speed_max_mps = 4.0, p.accel_max_mps2 = 3.0, p.floor_z_m = 2.0;
  Evader e(p, Vec3(0, 0, 12), Vec3::UnitX(), 1);
  Vec3 v_prev = e.velocity();
  for (int k = 0; k < 8000; ++k) {
    const double sx = ((k / 40) % 2) ? 1e3 : -1e3;  // reverse every 0.08 s while diving
    e.setCommand(Vec3(sx, -sx, -1e3));
    e.step(k * kDt, kDt, Vec3(50, 50, 50), Vec3::Zero());
    ASSERT_LE(e.velocity().norm(), p.speed_max_mps * (1 + 1e-12)) << k;
    ASSERT_LE((e.velocity() - v_prev).norm(), p.accel_max_mps2 * kDt * (1 + 1e-9)) << k;
    ASSERT_GE(e.position().z(), p.floor_z_m) << k;
    v_prev = e.velocity();
  }
  EXPECT_LT(e.position().z(), p.floor_z_m + 0.05);  // it got down there
}

TEST(Evader, OutOfRangeParametersNameTheirKey) {
  EvaderParams p;
  p.speed_max_mps = 0.0;
  try {
    validate(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "target.evader.speed_max_mps: must be in (0, 50]");
  }
  p = EvaderParams{};
  p.cruise_speed_mps = 9.0;  // above speed_max
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = EvaderParams{};
  p.jink_far_m = 1.0;  // not beyond jink_near_m
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
