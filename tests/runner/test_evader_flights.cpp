// Evaders in real flights (target.path: evader, sim/evader.hpp): the keys load
// with one-line errors, a flight against an evader has no feasibility bound
// (its future depends on the carrier) and flies the same for the same seed, the
// target really reacts to the carrier, and the interceptor catches a slow
// fleeing one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/flight/feasibility.hpp"
#include "rmpcatch/flight/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

ScenarioParams evaderScenario(std::vector<std::string> sets, std::uint64_t seed) {
  sets.insert(sets.begin(), {"detector.kind=analytic", "target.path=evader", "target.speed_mps=2",
                             "planner.switches.catching_enabled=true"});
  ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/catch_stationary.yaml", sets);
  s.seed = seed;
  return s;
}

std::string loadError(const std::vector<std::string>& sets) {
  try {
    (void)evaderScenario(sets, 1);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EvaderFlights, KeysAreCheckedWithOneLineErrors) {
  const std::string strategy = loadError({"target.evader.strategy=hide"});
  EXPECT_NE(strategy.find("target.evader.strategy"), std::string::npos) << strategy;
  EXPECT_NE(strategy.find("flee"), std::string::npos) << strategy;
  const std::string slow = loadError({"target.speed_mps=4", "target.evader.speed_max_mps=3"});
  EXPECT_NE(slow.find("target.evader.speed_max_mps"), std::string::npos) << slow;
  EXPECT_NE(slow.find("target.speed_mps"), std::string::npos) << slow;
  const std::string jink = loadError({"target.evader.jink_far_m=1"});
  EXPECT_NE(jink.find("target.evader.jink_far_m"), std::string::npos) << jink;
  const std::string range = loadError({"target.evader.accel_max_mps2=0"});
  EXPECT_NE(range.find("target.evader.accel_max_mps2"), std::string::npos) << range;
  EXPECT_NE(range.find("(0, 100]"), std::string::npos) << range;
  for (const std::string& e : {strategy, slow, jink, range}) EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // A non-evader path does not check the evader against its speed.
  EXPECT_EQ(loadError({"target.path=linear", "target.speed_mps=4", "target.evader.speed_max_mps=3"}), "");
}

TEST(EvaderFlights, NoFeasibilityBoundAndTheSameSeedFliesTheSame) {
  const ScenarioParams s = evaderScenario({"pilot.kind=interceptor", "target.evader.strategy=jink"}, 1000);
  const FlightMetrics a = runFlight(s), b = runFlight(s);
  EXPECT_FALSE(a.feasibility_known);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_THROW(flight::targetFuture(s, Vec3(0, 0, 20), s.seed, nullptr, flight::kFeasibilityPeriod_s),
               std::logic_error);
}

TEST(EvaderFlights, TheTargetReactsToTheCarrier) {
  // The same seed, with an evader that never notices the carrier (1 cm range)
  // and one that notices it within 15 m: the first cruises on a straight line
  // at 2 m/s, the second leaves that line within a second.
  auto fly = [](double range_m) {
    ScenarioParams s = evaderScenario({"pilot.kind=hover", "planner.switches.catching_enabled=false",
                                       "target.evader.sense_range_m=" + std::to_string(range_m)},
                                      1000);
    s.duration_s = 1.0;
    flight::Flight f(s);
    f.reset(s.seed);
    const Vec3 p0 = f.targetPosition();
    while (f.step()) {
    }
    return std::make_pair(p0, f.targetPosition());
  };
  const auto [p0, blind] = fly(0.01);
  const auto [q0, seeing] = fly(15.0);
  EXPECT_EQ(p0, q0);
  EXPECT_NEAR((blind - p0).norm(), 2.0, 1e-6);         // 1 s at its cruise speed
  EXPECT_GT((seeing - blind).norm(), 0.5);             // it fled
}

TEST(EvaderFlights, TheInterceptorCatchesASlowFleeingEvader) {
  // Tuning seeds 1000-1003 (the evasive campaign flies fresh ones): top speed
  // 3 m/s, 3 m/s², flee; the field world's net rule.
  int caught = 0;
  for (std::uint64_t seed = 1000; seed < 1004; ++seed) {
    const FlightMetrics m = runFlight(evaderScenario(
        {"pilot.kind=interceptor", "target.evader.speed_max_mps=3", "target.evader.accel_max_mps2=3"}, seed));
    caught += m.outcome == flight::Outcome::kCaught;
    if (m.outcome == flight::Outcome::kCaught) {
      EXPECT_LE(m.capture_relative_speed_mps, 3.0);  // the net rule's bound
    }
  }
  EXPECT_EQ(caught, 4);
}
