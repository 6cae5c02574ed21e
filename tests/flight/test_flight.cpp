// The Flight object: determinism across reset, stepping, the order of events in
// a tick, pilots (registry, custom, the pursuit example), camera latency, and
// the tracking metrics against physical sense.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rmpcatch/control/rotor_power.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"
#include "rmpcatch/flight/rmp_pilot.hpp"
#include "flight/flight_helpers.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;
using namespace rmpcatch::flight_test;

namespace {

// The demo's flight (linear 2 m/s target, catching on) with the analytic detector.
FlightParams demoParams(double duration_s = 20.0) {
  FlightParams p;
  p.duration_s = duration_s;
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_path.kind = sim::PathKind::kLinear;
  p.target_path.speed_mps = 2.0;
  p.planner.target_speed_mps = 2.0;
  return p;
}

struct CountingObserver : FlightObserver {
  int starts = 0, ends = 0, frames = 0, pilot_calls = 0, controls = 0;
  std::uint64_t ticks = 0;
  std::vector<std::uint64_t> frame_ticks;
  bool order_ok = true;
  std::uint64_t last_tick = 0;
  void onStart(const Flight&) override { ++starts; }
  void onCameraFrame(const Flight& f, const Detection&, const Detection&) override {
    ++frames;
    frame_ticks.push_back(f.tick());
  }
  void onPilotCall(const Flight&, const PilotCall&) override { ++pilot_calls; }
  void onControl(const Flight&, const control::ControlOutput&) override { ++controls; }
  void onTick(const Flight& f) override {
    if (ticks > 0 && f.tick() != last_tick + 1) order_ok = false;
    last_tick = f.tick();
    ++ticks;
  }
  void onEnd(const Flight&) override { ++ends; }
};

}  // namespace

TEST(Flight, SameSeedGivesTheSameFlightAfterResetAndInANewObject) {
  Flight a(demoParams());
  const FlightMetrics m1 = fly(a, 11);
  const FlightMetrics m2 = fly(a, 11);  // the same object, reset
  Flight b(demoParams());
  const FlightMetrics m3 = fly(b, 11);
  for (const FlightMetrics* m : {&m2, &m3}) {
    EXPECT_EQ(m->outcome, m1.outcome);
    EXPECT_EQ(m->physics_steps, m1.physics_steps);
    EXPECT_EQ(m->final_distance_m, m1.final_distance_m);
    EXPECT_EQ(m->mean_distance_m, m1.mean_distance_m);
    EXPECT_EQ(m->plan_error_1s_m, m1.plan_error_1s_m);
  }
  const FlightMetrics other = fly(a, 12);
  EXPECT_NE(other.mean_distance_m, m1.mean_distance_m);
}

TEST(Flight, SteppingByHandEqualsRun) {
  Flight a(demoParams(5.0)), b(demoParams(5.0));
  a.reset(3);
  a.run();
  b.reset(3);
  int steps = 0;
  while (b.step()) ++steps;
  EXPECT_EQ(static_cast<std::uint64_t>(steps + 1), b.physicsSteps());
  EXPECT_EQ(a.physicsSteps(), b.physicsSteps());
  EXPECT_EQ(a.world().carrierState().p_world, b.world().carrierState().p_world);
  EXPECT_FALSE(b.step());  // ended stays ended
}

TEST(Flight, ObserversSeeEveryTickOnceAndCameraFramesAt30Hz) {
  FlightParams p = demoParams(2.0);
  p.catch_enabled = false;
  Flight f(p);
  CountingObserver c;
  f.attach(c);
  f.reset(5);
  f.run();
  EXPECT_EQ(c.starts, 1);
  EXPECT_EQ(c.ends, 1);
  EXPECT_TRUE(c.order_ok);
  EXPECT_EQ(c.ticks, 1000u);          // 2 s at 500 Hz
  EXPECT_EQ(c.pilot_calls, 20);       // 10 Hz
  EXPECT_EQ(c.controls, 1000);        // 500 Hz controller
  ASSERT_EQ(c.frames, 60);            // 30 Hz: t = 0, 1/30, ..., 59/30
  for (std::size_t i = 0; i < c.frame_ticks.size(); ++i) EXPECT_EQ(c.frame_ticks[i], (i * 500 + 29) / 30);
  EXPECT_EQ(f.outcome(), Outcome::kFollowed);
}

TEST(Flight, CameraLatencyDelaysDeliveryToThePilotByWholeTicks) {
  FlightParams p = demoParams(1.0);
  p.catch_enabled = false;
  p.perception.timing.latency_s = 0.05;  // 25 ticks
  auto pilot = std::make_unique<RecordingPilot>();
  RecordingPilot* rec = pilot.get();
  Flight f(p, std::move(pilot));
  f.reset(1);
  f.run();
  ASSERT_GE(rec->calls.size(), 3u);
  // t = 0: the frame at 0 is not yet delivered; t = 0.1: frames up to 0.05 are,
  // the newest of them (t = 1/30 s: 0.0333 + 0.05 <= 0.1; 2/30 + 0.05 > 0.1).
  EXPECT_FALSE(rec->calls[0].has_detection);
  EXPECT_TRUE(rec->calls[1].has_detection);
  EXPECT_NEAR(rec->calls[1].frame_t_s, 1.0 / 30.0, 0.0021);
  for (std::size_t i = 1; i < rec->calls.size(); ++i) {
    EXPECT_GE(rec->calls[i].t_s - rec->calls[i].frame_t_s, 0.05 - 1e-12) << i;
  }
}

TEST(Flight, TheTargetLostForOneSecondEndsTheFlightAsLost) {
  FlightParams p = demoParams(10.0);
  p.perception.analytic.validity.max_range_m = 1.0;  // the target (5-15 m away) is never detected
  Flight f(p);
  const FlightMetrics m = fly(f, 2);
  EXPECT_EQ(m.outcome, Outcome::kLost);
  EXPECT_NEAR(m.sim_time_s, 1.0, 1e-9);
  EXPECT_NEAR(m.max_detection_gap_s, 1.0, 1e-9);
}

TEST(Pilots, TheRegistryListsEveryPilotAndRejectsUnknownNames) {
  const std::vector<std::string> kinds = pilotKinds();
  for (const char* k : {"rmp", "interceptor", "waypoints", "hover", "pursuit", "pn", "learned"}) {
    EXPECT_TRUE(isPilotKind(k)) << k;
  }
  EXPECT_EQ(kinds.front(), "rmp");
  FlightParams p;
  p.pilot.kind = "autopilot";
  try {
    makePilot(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("registered: rmp, interceptor, waypoints, hover, pursuit, pn, learned, ambush, python"), std::string::npos) << e.what();
  }
}

TEST(Pilots, KindPythonIsMadeByTheHostsFactoryAndRefusedWithoutOne) {
  FlightParams p;
  p.pilot.kind = kHostedPilotKind;
  p.pilot.python = "my_pilots:Chase";
  try {
    makePilot(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("pilot.kind: python (pilot.python: my_pilots:Chase) flies only inside a Python interpreter"),
              std::string::npos) << what;
    EXPECT_NE(what.find("python3 -m rmpcatch"), std::string::npos) << what;
  }
  std::string asked;
  setHostedPilotFactory([&asked](const FlightParams& params) -> std::unique_ptr<Pilot> {
    asked = params.pilot.python;
    FlightParams hover = params;
    hover.pilot.kind = "hover";
    return makePilot(hover);
  });
  const std::unique_ptr<Pilot> made = makePilot(p);
  setHostedPilotFactory({});
  EXPECT_EQ(asked, "my_pilots:Chase");
  EXPECT_EQ(made->kind(), "hover");
  EXPECT_THROW(makePilot(p), std::invalid_argument);  // removed again
}

TEST(Pilots, RmpPilotIsTheThesisPlannerAndReportsItsModes) {
  Flight f(demoParams());
  const FlightMetrics m = fly(f, 4);
  const auto& rmp = dynamic_cast<const RmpPilot&>(f.pilot());
  EXPECT_EQ(m.outcome, Outcome::kCaught);
  EXPECT_EQ(rmp.modeName(), "catch");
  EXPECT_GT(m.time_in_mode_s[static_cast<std::size_t>(planner::Mode::kCatch)], 0.0);
}

TEST(Pilots, HoverHoldsTheStartWithNegligibleErrors) {
  FlightParams p = demoParams(5.0);
  p.pilot.kind = "hover";
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kFollowed);
  EXPECT_EQ(m.camera_frames, 0);
  EXPECT_LT(m.plan_error_1s_m, 1e-3);
  EXPECT_LT(m.accel_cmd_vs_achieved_rms_mps2, 0.05);
  EXPECT_EQ(m.time_at_limit_s, 0.0);
  EXPECT_LT((f.world().carrierState().p_world - p.carrier_start).norm(), 1e-3);
}

// Rotor energy (METRICS.md): hovering, each rotor gives mg/6, so the energy
// is 6 P(mg/6) t by the power model, to the hover's small thrust wobble.
TEST(Pilots, HoverRotorEnergyIsTheHoverPowerTimesTheFlightsDuration) {
  FlightParams p = demoParams(5.0);
  p.pilot.kind = "hover";
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  const double weight_n = f.world().vehicle().mass_kg * f.world().vehicle().gravity_mps2;
  const double hover_w = 6.0 * control::RotorPowerModel{}.power_w(weight_n / 6.0);
  EXPECT_NEAR(m.rotor_energy_j, hover_w * m.sim_time_s, 0.01 * hover_w * m.sim_time_s);
  EXPECT_NEAR(m.peak_rotor_power_w, hover_w, 0.02 * hover_w);
  EXPECT_GT(m.rotor_energy_j, 0.0);
}

TEST(Pilots, PursuitExampleCatchesAStationaryTarget) {
  FlightParams p = demoParams(30.0);
  p.pilot.kind = "pursuit";
  p.target_path.kind = sim::PathKind::kStationary;
  int caught = 0;
  for (std::uint64_t seed = 1000; seed < 1005; ++seed) {  // tuning seeds (SPEC)
    Flight f(p);
    const FlightMetrics m = fly(f, seed);
    caught += m.outcome == Outcome::kCaught;
    EXPECT_NE(m.outcome, Outcome::kCrashed) << seed;
  }
  EXPECT_EQ(caught, 5);
}

TEST(Pilots, PursuitExampleFollowsALinear2mpsTargetWithoutLosingIt) {
  FlightParams p = demoParams(20.0);
  p.pilot.kind = "pursuit";
  p.catch_enabled = false;
  for (std::uint64_t seed = 1000; seed < 1003; ++seed) {  // tuning seeds (SPEC)
    Flight f(p);
    const FlightMetrics m = fly(f, seed);
    EXPECT_EQ(m.outcome, Outcome::kFollowed) << seed;
  }
}

TEST(Metrics, OnOnePlanThePlanErrorIsTheTrackingError) {
  // A waypoint mission is one plan issued at t = 0: what it said 1 s ago and
  // what the controller follows now are the same trajectory.
  FlightParams p = demoParams(12.0);
  p.pilot.kind = "waypoints";
  p.carrier_waypoints = {Vec3(5, 0, 10), Vec3(5, 5, 12)};
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_GT(m.tracking_rms_vs_active_plan_m, 0.005);
  EXPECT_NEAR(m.plan_error_1s_m, m.tracking_rms_vs_active_plan_m, 0.1 * m.tracking_rms_vs_active_plan_m);
  EXPECT_NEAR(m.plan_error_0p5s_m, m.tracking_rms_vs_active_plan_m, 0.1 * m.tracking_rms_vs_active_plan_m);
}

TEST(Metrics, ReplanningHidesTheErrorAgainstTheActivePlanButNotAgainstOlderPlans) {
  // The thesis planner replans every 0.1 s from the measured state: the error
  // against the active plan restarts near zero, the error against what the plan
  // said 0.5 s / 1 s earlier does not (and grows with the look-back).
  FlightParams p = demoParams(20.0);
  p.catch_enabled = false;
  Flight f(p);
  const FlightMetrics m = fly(f, 6);
  EXPECT_LT(m.tracking_rms_vs_active_plan_m, 0.02);
  EXPECT_GT(m.plan_error_0p5s_m, 5.0 * m.tracking_rms_vs_active_plan_m);
  EXPECT_GT(m.plan_error_1s_m, m.plan_error_0p5s_m);
}

TEST(Metrics, PlansAreComparedWithTheAirframeEnvelope) {
  Flight f(demoParams());
  const FlightMetrics m = fly(f, 4);
  const AccelerationEnvelope& e = f.envelope();
  // Firefly: 6 x 6 N, 90 % usable, 1.53 kg.
  EXPECT_NEAR(e.up_max_mps2(), 0.9 * 36.0 / 1.53 - 9.81, 1e-9);
  EXPECT_NEAR(m.envelope_up_accel_mps2, e.up_max_mps2(), 1e-12);
  EXPECT_GT(m.max_planned_accel_mps2, 0.0);
  EXPECT_GE(m.planned_outside_envelope_fraction, 0.0);
  EXPECT_LE(m.planned_outside_envelope_fraction, 1.0);
  EXPECT_TRUE(e.contains(Vec3::Zero()));
  EXPECT_FALSE(e.contains(Vec3(0, 0, e.up_max_mps2() + 0.1)));
  EXPECT_TRUE(e.contains(Vec3(0, 0, e.up_max_mps2() - 0.1)));
  EXPECT_FALSE(e.contains(Vec3(e.horizontal_max_mps2() + 0.1, 0, 0)));
  EXPECT_TRUE(e.contains(Vec3(e.horizontal_max_mps2() - 0.1, 0, 0)));
}
