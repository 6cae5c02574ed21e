// Rotor failure in the closed loop (issue 10 item 6): the world cuts the rotor
// on the tick of at_s, the controller re-allocates over the rest, the pilot is
// told the reduced envelope, and the carrier stays up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rmpcatch/flight/flight.hpp"
#include "flight/flight_helpers.hpp"
#include "rmpcatch/flight/interceptor_pilot.hpp"
#include "rmpcatch/flight/metrics.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;
using namespace rmpcatch::flight_test;

namespace {

FlightParams hoverParams(double duration_s) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = duration_s;
  p.world.aero.enabled = true;
  return p;
}

}  // namespace

TEST(RotorFailure, EachRotorLostWhileHoveringTheCarrierStaysUpForTenSeconds) {
  for (int k = 0; k < sim::kNumRotors; ++k) {
    FlightParams p = hoverParams(12.0);
    p.rotor_failures = {{k, 2.0, 0.0}};
    Flight f(p);
    const FlightMetrics m = fly(f, 1);
    EXPECT_EQ(f.outcome(), Outcome::kFollowed) << "rotor " << k;
    EXPECT_EQ(f.world().rotorThrusts()[static_cast<std::size_t>(k)], 0.0) << "rotor " << k;
    // The degraded allocation's hover: the opposite rotor at 0, the other four at m g / 4.
    const double quarter = f.world().vehicle().mass_kg * f.world().vehicle().gravity_mps2 / 4.0;
    for (int i = 0; i < sim::kNumRotors; ++i) {
      if (i == k) continue;
      const double want = i == (k + 3) % sim::kNumRotors ? 0.0 : quarter;
      EXPECT_NEAR(f.world().rotorThrusts()[static_cast<std::size_t>(i)], want, 0.01) << "rotor " << i;
    }
    EXPECT_LT(m.failure_altitude_loss_m, 1.0) << "rotor " << k;
    EXPECT_LT(m.failure_max_tilt_deg, 30.0) << "rotor " << k;
    const double drift = (f.world().carrierState().p_world - p.carrier_start).norm();
    EXPECT_LT(drift, 1.0) << "rotor " << k << ": ended " << drift << " m from the hover point";
    std::printf("rotor %d lost at 2 s: altitude loss %.3f m, max tilt %.2f deg, max |yaw rate| %.2f rad/s, "
                "final offset %.3f m\n",
                k, m.failure_altitude_loss_m, m.failure_max_tilt_deg, m.failure_max_yaw_rate_radps, drift);
  }
}

TEST(RotorFailure, HalfEfficiencyRotorWhileHoveringHoldsThePointAndCapsThatRotor) {
  FlightParams p = hoverParams(8.0);
  p.rotor_failures = {{3, 1.0, 0.5}};
  Flight f(p);
  double max_rotor3 = 0.0;
  MetricsObserver m(false);
  f.attach(m);
  f.reset(1);
  while (f.step()) {
    if (f.time_s() > 1.0) max_rotor3 = std::max(max_rotor3, f.world().rotorThrusts()[3]);
  }
  EXPECT_EQ(f.outcome(), Outcome::kFollowed);
  EXPECT_LE(max_rotor3, 3.0 + 1e-12);
  EXPECT_LT(m.metrics().failure_altitude_loss_m, 0.5);
  EXPECT_LT((f.world().carrierState().p_world - p.carrier_start).norm(), 0.3);
}

TEST(RotorFailure, DetectedATenthOfASecondLateTheHoveringCarrierStillHolds) {
  // Until it knows, the controller allocates to the dead rotor: the carrier rolls
  // and sags a little, then recovers (measured: 24 mm, 4.3 degrees; docs/DYNAMICS.md).
  FlightParams p = hoverParams(8.0);
  p.rotor_failures = {{0, 2.0, 0.0}};
  p.rotor_failure_detect_delay_s = 0.1;
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(f.outcome(), Outcome::kFollowed);
  EXPECT_GT(m.failure_max_tilt_deg, 1.0) << "the undetected failure should be felt";
  EXPECT_LT(m.failure_max_tilt_deg, 10.0);
  EXPECT_LT(m.failure_altitude_loss_m, 0.1);
  EXPECT_LT((f.world().carrierState().p_world - p.carrier_start).norm(), 0.1);
}

TEST(RotorFailure, TheWorldAppliesItOnTheTickOfAtSAndTheControllerLearnsAfterTheDelay) {
  FlightParams p = hoverParams(1.5);
  p.rotor_failures = {{1, 1.0011, 0.0}};  // between ticks 500 and 501 (2 ms): tick 501
  p.rotor_failure_detect_delay_s = 0.1;   // 50 ticks later
  Flight f(p);
  ASSERT_EQ(f.rotorFailures().size(), 1u);
  EXPECT_EQ(f.rotorFailures()[0].tick, 501u);
  EXPECT_EQ(f.rotorFailures()[0].detected_tick, 551u);
  std::uint64_t first_cut = 0, first_known = 0;
  CallbackObserver watch([&](const Flight& fl) {
    if (!first_cut && fl.world().rotorEfficiency()[1] == 0.0) first_cut = fl.tick();
    if (!first_known && fl.controller().allocator().degraded()) first_known = fl.tick();
  });
  f.attach(watch);
  f.reset(1);
  f.run();
  EXPECT_EQ(first_cut, 501u);
  EXPECT_EQ(first_known, 551u);
  // Until the controller knows, it still commands rotor 1; the world gives nothing.
  EXPECT_EQ(f.world().rotorThrusts()[1], 0.0);
}

TEST(RotorFailure, PilotIsToldTheReducedEnvelopeOnceWhenTheFailureIsDetected) {
  FlightParams p = hoverParams(2.0);
  p.target_path.kind = sim::PathKind::kStationary;  // the recording pilot flies on the camera: keep the target in view
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.catch_enabled = false;
  p.rotor_failures = {{0, 1.0, 0.0}};
  auto owned = std::make_unique<RecordingPilot>();
  RecordingPilot* pilot = owned.get();
  Flight f(p, std::move(owned));
  f.reset(1);
  f.run();
  ASSERT_EQ(f.outcome(), Outcome::kFollowed);
  ASSERT_EQ(pilot->envelope_changes.size(), 1u);
  const AccelerationEnvelope& start = pilot->setup_.envelope;
  const AccelerationEnvelope& e = pilot->envelope_changes[0].envelope;
  // Pilot calls at 0, 0.1, ..., 0.9 s came before; the one at 1.0 s sees the new envelope.
  EXPECT_EQ(pilot->envelope_changes[0].calls_before, 10u);
  EXPECT_NEAR(start.thrust_max_n, 0.9 * 36.0, 1e-9);
  // Five rotors, yaw free: 6 N / (5/18) = 21.6 N of collective, 90 % of it usable.
  EXPECT_NEAR(e.thrust_max_n, 0.9 * 21.6, 1e-9);
  EXPECT_EQ(e.thrust_min_n, start.thrust_min_n);
  EXPECT_LT(e.up_max_mps2(), start.up_max_mps2());
  EXPECT_EQ(f.envelope().thrust_max_n, e.thrust_max_n);
  // After a reset every rotor is whole again.
  f.reset(1);
  EXPECT_EQ(f.envelope().thrust_max_n, start.thrust_max_n);
  EXPECT_FALSE(f.controller().allocator().degraded());
  EXPECT_EQ(f.world().rotorEfficiency()[0], 1.0);
}

TEST(RotorFailure, AFailureAfterTheTimeLimitChangesNothingBitForBit) {
  FlightParams p = hoverParams(2.0);
  p.carrier_start = Vec3(0.3, -0.2, 10.0);  // a step, so the flight is not trivial
  Flight plain(p);
  plain.reset(4);
  plain.run();
  p.rotor_failures = {{2, 100.0, 0.0}};
  Flight late(p);
  late.reset(4);
  late.run();
  const CarrierState a = plain.world().carrierState(), b = late.world().carrierState();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.p_world(i), b.p_world(i));
    EXPECT_EQ(a.v_world(i), b.v_world(i));
  }
}

TEST(RotorFailure, RejectsARotorSetTheAllocationCannotFly) {
  FlightParams p = hoverParams(2.0);
  // Rotor 0 alone is fine; with rotor 1 lost too (two neighbours) the rest
  // balance roll/pitch only on the line of rotors 2 and 5: not flyable. Each
  // set the controller would be told of is checked before the flight.
  p.rotor_failures = {{0, 1.0, 0.0}, {1, 1.5, 0.0}};
  try {
    Flight f(p);
    FAIL() << "two neighbouring rotors lost was accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "vehicle.rotor_failures");
    EXPECT_NE(std::string(e.what()).find("{0, 1}"), std::string::npos) << e.what();
  }
  p.rotor_failures = {{0, 1.0, 0.0}, {3, 1.5, 0.0}};  // opposite rotors: a quadrotor is left
  EXPECT_NO_THROW(Flight{p});
  p.rotor_failures = {{6, 1.0, 0.0}};
  EXPECT_THROW(Flight{p}, ParamError);
}

TEST(RotorFailure, FollowingWithTheInterceptorRotorZeroLostAtFiveSecondsKeepsTheTargetInView) {
  FlightParams p;
  p.duration_s = 25.0;
  p.pilot.kind = "interceptor";
  p.catch_enabled = false;  // following: the carrier must keep the target for the rest of the flight
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_path.kind = sim::PathKind::kLinear;
  p.target_path.speed_mps = 2.0;
  p.outcome.catch_rule = OutcomeParams::CatchRule::kNet;
  p.world.aero.enabled = true;
  p.rotor_failures = {{0, 5.0, 0.0}};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Flight f(p);
    const FlightMetrics m = fly(f, seed);
    EXPECT_EQ(f.outcome(), Outcome::kFollowed) << "seed " << seed << ": " << outcomeName(f.outcome());
    EXPECT_LT(m.failure_max_tilt_deg, 45.0) << "seed " << seed;
    EXPECT_LT(m.max_detection_gap_s, 0.1) << "seed " << seed << ": the target left the picture";
    // The planner plans inside the reduced envelope, with its own margin on top.
    const auto& planner = dynamic_cast<const InterceptorPilot&>(f.pilot()).planner();
    const double hover_n = f.envelope().mass_kg * f.envelope().gravity_mps2;
    EXPECT_NEAR(planner.planningEnvelope().thrust_max_n,
                hover_n + planner.params().envelope_margin * (0.9 * 21.6 - hover_n), 1e-9);
    EXPECT_EQ(m.planned_outside_envelope_fraction, 0.0) << "seed " << seed;
    std::printf("seed %d: %s, max detection gap %.2f s, mean distance %.2f m, altitude loss %.2f m, "
                "max tilt %.1f deg, max |yaw rate| %.2f rad/s\n",
                static_cast<int>(seed), outcomeName(f.outcome()), m.max_detection_gap_s, m.mean_distance_m,
                m.failure_altitude_loss_m, m.failure_max_tilt_deg, m.failure_max_yaw_rate_radps);
  }
}
