// The engagement from a pad (issue 24 item 2): the top speed, the approach law
// and the phases, without MuJoCo.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/flight/approach_law.hpp"
#include "rmpcatch/flight/engagement.hpp"
#include "rmpcatch/flight/load_release.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

VehicleParams hexacopter() {
  VehicleParams v;
  for (int i = 0; i < 6; ++i) v.rotors.push_back(Rotor{});
  return v;
}

// Flies `approachTrajectory` on itself: every `replan_s` a new reference from
// the reference's own state, as the engagement does while the carrier tracks it.
struct Flown {
  Vec3 p, v;
  double max_speed = 0.0, max_accel = 0.0, max_climb = 0.0, max_descent = 0.0;
};
Flown flyOnItself(const ApproachLimits& lim, Vec3 p, Vec3 v, Vec3 goal, const Vec3& goal_v, double seconds) {
  Flown f;
  constexpr double kReplan = 0.1;
  for (double t = 0.0; t < seconds; t += kReplan) {
    const Trajectory tr = approachTrajectory(lim, p, v, goal, goal_v, 0.0, t);
    for (const TrajectoryPoint& pt : tr.points) {
      if (pt.p_world == p && pt.v_world == v) continue;
      f.max_speed = std::max(f.max_speed, pt.v_world.norm());
      f.max_accel = std::max(f.max_accel, pt.a_world.norm());
      f.max_climb = std::max(f.max_climb, pt.v_world.z() - goal_v.z());
      f.max_descent = std::max(f.max_descent, goal_v.z() - pt.v_world.z());
    }
    const TrajectoryPoint next = tr.sample(t + kReplan);
    p = next.p_world, v = next.v_world;
    goal += goal_v * kReplan;
  }
  f.p = p - goal;
  f.v = v - goal_v;
  return f;
}

}  // namespace

TEST(TopSpeed, InfiniteWithoutDragAndTheClosedFormWithIsotropicBodyDragAlone) {
  AccelerationEnvelope env;  // 1.53 kg, thrust up to 32.4 N, tilt 45 deg
  sim::AeroParams a;
  EXPECT_TRUE(std::isinf(levelTopSpeed_mps(a, hexacopter(), env)));  // aerodynamics off
  a.enabled = true;
  a.rotor_drag_coeff = 0.0;
  a.body_drag_coeff = Vec3::Constant(0.05);
  // Drag c v² along −v: T sin θ = c v², T cos θ = m g, largest at the tilt limit.
  const double expected = std::sqrt(1.53 * 9.81 * std::tan(env.max_tilt_rad) / 0.05);
  EXPECT_NEAR(levelTopSpeed_mps(a, hexacopter(), env), expected, 1e-6 * expected);
}

TEST(TopSpeed, TheFireflyDefaultsGiveTheDocumentedSpeedAndMoreDragLowersIt) {
  AccelerationEnvelope env;
  sim::AeroParams a;
  a.enabled = true;
  const double v = levelTopSpeed_mps(a, hexacopter(), env);
  EXPECT_NEAR(v, 20.21, 0.01);  // docs/FLIGHT.md "Pad, take-off and landing": 1.53 kg
  VehicleParams heavier = hexacopter();
  heavier.mass_kg = 1.63;  // with the net physics' pocket (0.1 kg): more thrust at the same tilt
  EXPECT_NEAR(levelTopSpeed_mps(a, heavier, env), 20.86, 0.01);
  a.body_drag_coeff.x() *= 2.0;
  EXPECT_LT(levelTopSpeed_mps(a, hexacopter(), env), v - 1.0);
  a = sim::AeroParams{};
  a.enabled = true;
  a.rotor_drag_coeff *= 2.0;
  EXPECT_LT(levelTopSpeed_mps(a, hexacopter(), env), v - 1.0);
}

TEST(ApproachLaw, ReachesAStillGoalAtRestWithinItsBounds) {
  ApproachLimits lim;
  lim.speed_max_mps = 20.0;
  lim.accel_max_mps2 = 4.0;
  lim.climb_max_mps = 3.0;
  lim.descent_max_mps = 1.0;
  const Flown f = flyOnItself(lim, Vec3(0, 0, 0.3), Vec3::Zero(), Vec3(120, -40, 15), Vec3::Zero(), 40.0);
  EXPECT_LT(f.p.norm(), 0.05);
  EXPECT_LT(f.v.norm(), 0.05);
  EXPECT_LE(f.max_speed, 20.0 + 1e-9);
  EXPECT_GT(f.max_speed, 15.0);  // 126 m is long enough to get near the cap
  EXPECT_LE(f.max_accel, 4.0 + 1e-9);
  EXPECT_LE(f.max_climb, 3.0 + 1e-6);
  // Down: from 15 m above a goal, the descent stays within its bound.
  const Flown down = flyOnItself(lim, Vec3(0, 0, 15), Vec3::Zero(), Vec3(0, 0, 0), Vec3::Zero(), 30.0);
  EXPECT_LT(down.p.norm(), 0.05);
  EXPECT_LE(down.max_descent, 1.0 + 1e-6);
}

TEST(ApproachLaw, EndsUnderAMovingGoalAtItsVelocity) {
  ApproachLimits lim;
  lim.speed_max_mps = 15.0;
  const Vec3 goal_v(2, 1, 0);
  const Flown f = flyOnItself(lim, Vec3::Zero(), Vec3::Zero(), Vec3(80, 0, 11), goal_v, 40.0);
  EXPECT_LT(f.p.norm(), 0.05);
  EXPECT_LT(f.v.norm(), 0.05);
  EXPECT_LE(f.max_speed, 15.0 + 1e-9);
}

TEST(Engagement, PhasesFromThePadToTheLanding) {
  MissionParams m;
  m.start_on_pad = true;
  m.return_home = true;
  const Vec3 rest(0, 0, 0.26);
  Engagement e(m, rest, 20.0);
  e.reset(0.0);
  CarrierState c;
  c.p_world = rest;
  estimation::TargetTrack target;
  target.status = estimation::TrackStatus::kTracking;
  target.p_world = Vec3(60, 0, 15);
  Engagement::Input in;
  in.carrier = &c;
  Trajectory out;
  bool handed = false;
  // On the pad until the cue designates: motors idle, no reference.
  in.t_s = 0.5;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_TRUE(e.onPad());
  EXPECT_TRUE(out.empty());
  in.t_s = 1.2;
  in.designated = true;
  in.target = &target;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_EQ(e.phase(), EngagementPhase::kTakeoff);
  EXPECT_DOUBLE_EQ(e.record().launch_s, 1.2);
  EXPECT_DOUBLE_EQ(e.record().first_designation_s, 1.2);
  EXPECT_NEAR(out.points.back().p_world.x(), 0.0, 1e-12);  // straight up first
  EXPECT_GT(out.points.back().p_world.z(), rest.z());
  // At the take-off height: out towards 4 m under the target.
  c.p_world = rest + Vec3(0, 0, 3.0);
  in.t_s = 3.0;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_EQ(e.phase(), EngagementPhase::kOutbound);
  EXPECT_GT(out.points.back().v_world.x(), 1.0);
  EXPECT_EQ(e.record().cruise_speed_mps, 20.0);  // auto: the top speed
  // The camera has the target: the pilot takes over.
  in.camera_track = true;
  in.t_s = 8.0;
  EXPECT_FALSE(e.steer(in, out, handed));
  EXPECT_TRUE(handed);
  EXPECT_EQ(e.phase(), EngagementPhase::kPursuit);
  EXPECT_TRUE(e.record().handover_on_camera);
  EXPECT_FALSE(e.steer(in, out, handed));
  EXPECT_FALSE(handed);
  // Caught: home, 6 m over the pad, then down.
  e.onNetEntry();
  EXPECT_EQ(e.phase(), EngagementPhase::kCapture);
  e.onCaught(15.0);
  EXPECT_EQ(e.phase(), EngagementPhase::kReturn);
  c.p_world = Vec3(60, 0, 11);
  in.t_s = 15.1;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_LT(out.points.back().v_world.x(), 0.0);
  EXPECT_FALSE(e.onPadContact(15.1, c));  // not landing yet: not a landing
  c.p_world = rest + Vec3(0.1, 0, 6.0);
  c.v_world = Vec3::Zero();
  in.t_s = 30.0;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_EQ(e.phase(), EngagementPhase::kLanding);
  EXPECT_LT(out.points.back().v_world.z(), 0.0);
  EXPECT_GE(out.points.back().v_world.z(), -m.landing_speed_mps - 1e-9);
  c.p_world = rest + Vec3(0.1, 0, 0.0);
  c.v_world = Vec3(0, 0, -0.4);
  EXPECT_TRUE(e.onPadContact(45.0, c));
  EXPECT_EQ(e.phase(), EngagementPhase::kLanded);
  EXPECT_DOUBLE_EQ(e.record().touchdown_speed_mps, 0.4);
  EXPECT_NEAR(e.record().pad_error_m, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(e.record().capture_s, 15.0);
}

TEST(Engagement, LaunchTimeAndHandOverOnRange) {
  MissionParams m;
  m.start_on_pad = true;
  m.launch_at_s = 2.0;
  m.cruise_speed_mps = 8.0;
  const Vec3 rest(5, 5, 0.26);
  Engagement e(m, rest, 20.0);
  e.reset(0.0);
  EXPECT_EQ(e.record().cruise_speed_mps, 8.0);
  CarrierState c;
  c.p_world = rest;
  Engagement::Input in;
  in.carrier = &c;
  in.designated = true;  // ignored: the launch is at 2 s
  Trajectory out;
  bool handed = false;
  in.t_s = 1.9;
  e.steer(in, out, handed);
  EXPECT_TRUE(e.onPad());
  in.t_s = 2.0;
  e.steer(in, out, handed);
  EXPECT_EQ(e.phase(), EngagementPhase::kTakeoff);
  c.p_world = rest + Vec3(0, 0, 3);
  // No target estimate: it stops and waits.
  in.t_s = 4.0;
  EXPECT_TRUE(e.steer(in, out, handed));
  EXPECT_EQ(e.phase(), EngagementPhase::kOutbound);
  EXPECT_LT(out.points.back().v_world.norm(), 1e-9);
  // Within handover_range_m of the aim point (4 m under the target), no camera: the pilot's.
  estimation::TargetTrack target;
  target.status = estimation::TrackStatus::kTracking;
  target.p_world = c.p_world + Vec3(9, 0, 4);
  in.target = &target;
  in.t_s = 5.0;
  EXPECT_FALSE(e.steer(in, out, handed));
  EXPECT_TRUE(handed);
  EXPECT_FALSE(e.record().handover_on_camera);
  // Without the return, a catch is the end: no return phase.
  e.onCaught(9.0);
  EXPECT_EQ(e.phase(), EngagementPhase::kPursuit);
  EXPECT_FALSE(e.carriesHome());
}

// The carried-mass estimate (FLIGHT.md "Release"): a body of mass m under a
// known vertical force F(t) and gravity, integrated exactly, gives m back once
// the window is full, whatever F does; a fall faster than 0.9 g reads infinite.
TEST(CarriedMass, AMassUnderAKnownForceIsRecoveredOverTheWindow) {
  constexpr double dt = 0.002, g = 9.81;
  for (double m : {1.63, 2.63, 3.63}) {
    CarriedMassEstimate est(500, dt, g);
    double v = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double f = 30.0 + 5.0 * std::sin(0.01 * k);  // sinking (3.63 kg) or climbing, unevenly
      v += (f / m - g) * dt;
      est.add(f, v);
      if (k < 500) {
        EXPECT_FALSE(est.full()) << k;
        EXPECT_TRUE(std::isnan(est.massKg()));
      } else {
        ASSERT_TRUE(est.full()) << k;
        EXPECT_NEAR(est.massKg(), m, 1e-9 * m) << k;
      }
    }
    est.reset();
    EXPECT_FALSE(est.full());
  }
  CarriedMassEstimate fall(100, dt, g);
  double v = 0.0;
  for (int k = 0; k < 200; ++k) {
    v -= 0.95 * g * dt;
    fall.add(1.0, v);
  }
  EXPECT_TRUE(std::isinf(fall.massKg()));
  EXPECT_THROW(CarriedMassEstimate(0, dt, g), std::invalid_argument);
}

// The distress rule (docs/FLIGHT.md "Release"): only time sinking or tipped
// with the controller saturated counts; an unsaturated step in an episode adds
// nothing and does not end it; being neither sinking nor tipped ends it.
TEST(CarryDistress, CountsSaturatedSinkingOrTippedTimeSinceTheLastCalmStep) {
  LoadReleaseParams p;  // 4 m/s, 60°, 0.5 s
  CarryDistress d(p);
  constexpr double dt = 0.002, deg = 3.14159265358979323846 / 180.0;
  for (int k = 0; k < 1000; ++k) d.add(dt, -3.9, 59.0 * deg, true);  // within both bounds: never
  EXPECT_FALSE(d.distressed());
  EXPECT_EQ(d.timeS(), 0.0);
  for (int k = 0; k < 1000; ++k) d.add(dt, -6.0, 10.0 * deg, false);  // sinking but not saturated: a descent it chose
  EXPECT_FALSE(d.distressed());
  for (int k = 0; k < 200; ++k) d.add(dt, -6.0, 10.0 * deg, true);  // 0.4 s saturated
  EXPECT_FALSE(d.distressed()) << d.timeS();
  for (int k = 0; k < 100; ++k) d.add(dt, -1.0, 70.0 * deg, k % 2 == 0);  // tipped, saturated every other step
  EXPECT_NEAR(d.timeS(), 0.5, 1e-9);
  EXPECT_TRUE(d.distressed());
  d.add(dt, -1.0, 30.0 * deg, true);  // calm: over
  EXPECT_FALSE(d.distressed());
  EXPECT_EQ(d.timeS(), 0.0);
  p.distress = false;
  CarryDistress off(p);
  for (int k = 0; k < 1000; ++k) off.add(dt, -10.0, 120.0 * deg, true);
  EXPECT_FALSE(off.distressed());
}

// The floor (mission.floor_m): a goal below it, or one diving at 6 m/s, no
// longer draws the reference into the ground: it stops within the law's lag
// (τ = 0.5 s: the reference's velocity follows the wanted one, so it passes
// the floor by 0.5 m at a 2 m/s descent and 1.7 m in an 8 m/s dive, and then
// descends no more); one sinking fast onto it brakes at up to
// floor_accel_max, harder than accel_max.
TEST(ApproachLaw, StopsAtItsFloorWithinTheLagAndBrakesOntoItHarder) {
  ApproachLimits lim;
  lim.speed_max_mps = 20.0;
  lim.floor_z_m = 3.0;
  lim.floor_accel_max_mps2 = 8.0;
  const Flown under = flyOnItself(lim, Vec3(0, 0, 10), Vec3::Zero(), Vec3(60, 0, -5), Vec3::Zero(), 30.0);
  const double settled = under.p.z() - 5.0;  // Flown::p is relative to the goal at z = -5
  EXPECT_GT(settled, 3.0 - 0.6) << settled;
  EXPECT_LT(settled, 3.0) << settled;
  EXPECT_LT(under.v.norm(), 0.05);  // at rest there
  double lowest = 1e9;
  Vec3 p(0, 0, 30), v(12, 0, 0), goal(150, 0, 25);
  for (double t = 0.0; t < 10.0; t += 0.1) {
    const Trajectory tr = approachTrajectory(lim, p, v, goal, Vec3(-8, 0, -6), 0.0, t);
    for (const TrajectoryPoint& pt : tr.points) lowest = std::min(lowest, pt.p_world.z());
    const TrajectoryPoint next = tr.sample(t + 0.1);
    p = next.p_world, v = next.v_world;
    goal += Vec3(-8, 0, -6) * 0.1;
  }
  EXPECT_GT(lowest, 1.0) << lowest;  // the goal went down to -35 m
  // Sinking at 12 m/s from 13 m: with accel_max (4 m/s²) alone it needs 18 m to stop.
  const Trajectory brake = approachTrajectory(lim, Vec3(0, 0, 13), Vec3(0, 0, -12), Vec3(0, 0, 6), Vec3::Zero(), 0.0, 0.0, 4.0);
  double low = 1e9, a_up = 0.0;
  for (const TrajectoryPoint& pt : brake.points) {
    low = std::min(low, pt.p_world.z());
    a_up = std::max(a_up, pt.a_world.z());
  }
  EXPECT_GT(low, 0.5) << low;
  EXPECT_GT(a_up, 4.0 + 1e-6);
  EXPECT_LE(a_up, 8.0 + 1e-9);
  lim.floor_z_m = -std::numeric_limits<double>::infinity();  // no floor: the old law, into the ground
  const Trajectory old = approachTrajectory(lim, Vec3(0, 0, 13), Vec3(0, 0, -12), Vec3(0, 0, 6), Vec3::Zero(), 0.0, 0.0, 4.0);
  low = 1e9;
  for (const TrajectoryPoint& pt : old.points) low = std::min(low, pt.p_world.z());
  EXPECT_LT(low, 0.0) << low;
}
