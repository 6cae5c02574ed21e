// The ambush pilot (pilot.kind: ambush; docs/PLANNER.md "The ambush pilot")
// through the whole pipeline with the analytic detector, on fixed seeds
// 1-5 (chosen before any was flown): a hovering target struck from below
// inside the net ring (with and without the strike's terminal phase), a slow
// linear target handed to the interceptor's chase when chase_below_mps says
// so and never otherwise. Its numbers on the
// recorded flights come from config/campaigns/recorded_ambush.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "rmpcatch/runner/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

ScenarioParams ambushScenario(const std::string& name, std::vector<std::string> sets, std::uint64_t seed) {
  sets.insert(sets.begin(), {"pilot.kind=ambush", "detector.kind=analytic", "sim.planner_rate_hz=50",
                             "world.profile=field"});
  ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
  s.seed = seed;
  return s;
}

double timeIn(const FlightMetrics& m, const std::string& mode) {
  const auto it = std::find(m.mode_names.begin(), m.mode_names.end(), mode);
  return it == m.mode_names.end() ? -1.0 : m.time_in_mode_s[static_cast<std::size_t>(it - m.mode_names.begin())];
}

}  // namespace

TEST(AmbushFlights, StrikesAHoveringTargetFromBelowInsideTheRing) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FlightMetrics m = runFlight(ambushScenario("catch_stationary", {"scenario.duration_s=30"}, seed));
    ASSERT_EQ(m.outcome, flight::Outcome::kCaught) << "seed " << seed;
    EXPECT_LT(m.capture_relative_speed_mps, 3.0) << "seed " << seed;  // the net rule's bound
    EXPECT_LT(m.capture_horizontal_miss_m, 0.32) << "seed " << seed;  // inside the ring
    EXPECT_GT(timeIn(m, "strike"), 0.0) << "seed " << seed;
    EXPECT_EQ(timeIn(m, "chase"), 0.0) << "seed " << seed;
  }
}

TEST(AmbushFlights, WithTheTerminalPhaseEndsItsStrikeInTheTrackerInsideTheRing) {
  // recorded_ambush.yaml's strike settings: the strike's last 0.4 s flown by
  // the tracker under the target (mode terminal), the capture inside the ring.
  const std::vector<std::string> terminal = {
      "scenario.duration_s=30",        "pilot.ambush.terminal_s=0.4",     "pilot.ambush.terminal_align_m=0.4",
      "pilot.ambush.terminal_hold_m=0.3", "pilot.ambush.end_accel_scale=0.6", "pilot.ambush.rise_mps=1.25",
      "pilot.ambush.horizon_s=4",      "pilot.ambush.horizon_free_s=2.5"};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FlightMetrics m = runFlight(ambushScenario("catch_stationary", terminal, seed));
    ASSERT_EQ(m.outcome, flight::Outcome::kCaught) << "seed " << seed;
    EXPECT_LT(m.capture_relative_speed_mps, 3.0) << "seed " << seed;
    EXPECT_LT(m.capture_horizontal_miss_m, 0.32) << "seed " << seed;
    EXPECT_GT(timeIn(m, "terminal"), 0.0) << "seed " << seed;
    EXPECT_LE(timeIn(m, "terminal"), 1.5) << "seed " << seed;  // terminal_max_s
  }
}

TEST(AmbushFlights, ChasesASlowTargetOnlyWhenToldTo) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FlightMetrics chased = runFlight(ambushScenario(
        "catch_linear_2ms", {"scenario.duration_s=40", "pilot.ambush.chase_below_mps=4"}, seed));
    EXPECT_EQ(chased.outcome, flight::Outcome::kCaught) << "seed " << seed;
    EXPECT_GT(timeIn(chased, "chase"), 0.5 * chased.sim_time_s) << "seed " << seed;
    const FlightMetrics alone = runFlight(ambushScenario("catch_linear_2ms", {"scenario.duration_s=40"}, seed));
    EXPECT_EQ(timeIn(alone, "chase"), 0.0) << "seed " << seed;
    EXPECT_GT(timeIn(alone, "strike") + timeIn(alone, "loiter"), 0.0) << "seed " << seed;
  }
}

TEST(AmbushFlights, PredictsFromTheTruthOnlyForATargetThatDoesNotReact) {
  // pilot.ambush.prediction: truth (a diagnostic) strikes a hovering target
  // from below as the estimate does; an evader's future is not known: a
  // one-line error naming the pilot and the path.
  const FlightMetrics m =
      runFlight(ambushScenario("catch_stationary", {"scenario.duration_s=30", "pilot.ambush.prediction=truth"}, 1));
  EXPECT_EQ(m.outcome, flight::Outcome::kCaught);
  EXPECT_LT(m.capture_horizontal_miss_m, 0.32);
  try {
    runFlight(ambushScenario("catch_stationary", {"pilot.ambush.prediction=truth", "target.path=evader"}, 1));
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("target.path: evader"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ambushScenario("catch_stationary", {"pilot.ambush.prediction=tru"}, 1), std::exception);
}
