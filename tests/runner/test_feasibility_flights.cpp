// The feasibility bound in real flights (flight/feasibility.hpp): an outer
// bound, so every flight that was caught must have been feasible, no later
// than it was caught; the bound's target future is the flight's own target
// (same seeds, wind drift included); and a target running away is caught up
// with at the hand-solved time, and not within a shorter time limit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/flight/feasibility.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

ScenarioParams scenario(const std::string& name, std::vector<std::string> sets, std::uint64_t seed) {
  sets.insert(sets.begin(), "detector.kind=analytic");
  ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
  s.seed = seed;
  return s;
}

}  // namespace

TEST(FeasibilityFlights, EveryCatchWasFeasibleNoLaterThanItHappened) {
  const std::vector<std::vector<std::string>> cells = {
      {"target.speed_mps=2"},
      {"target.speed_mps=5"},
      {"target.path=random", "target.speed_mps=3"},
      {"target.path=zigzag", "target.speed_mps=3"},
      {"target.path=turn", "target.speed_mps=4", "target.max_accel_mps2=5"},
      {"target.speed_mps=3", "wind.mean_mps=[3,0,0]"},
      {"planner.profile=thesis", "world.profile=thesis", "target.speed_mps=2"},  // the box rule, no drag
      {"pilot.kind=pn", "target.speed_mps=3"},
  };
  int caught = 0, feasible = 0;
  for (const auto& sets : cells) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const FlightMetrics m = runFlight(scenario("catch_linear_2ms", sets, seed));
      ASSERT_TRUE(m.feasibility_known) << sets.front();
      feasible += m.feasible;
      if (m.outcome != flight::Outcome::kCaught) continue;
      ++caught;
      EXPECT_TRUE(m.feasible) << sets.front() << " seed " << seed << ": caught, yet called infeasible";
      EXPECT_LE(m.earliest_feasible_s, m.time_to_catch_s + flight::kFeasibilityPeriod_s)
          << sets.front() << " seed " << seed;
    }
  }
  EXPECT_GE(caught, 20) << "too few catches to test the bound against";
  EXPECT_GE(feasible, caught);
}

TEST(FeasibilityFlights, TheBoundsTargetIsTheFlightsOwnTargetWindDriftIncluded) {
  // Fly the target's future as the bound does and compare with the flight's
  // target at the end of a follow flight (no catch: the whole duration).
  const ScenarioParams s =
      scenario("follow_linear_2ms", {"scenario.duration_s=6", "wind.mean_mps=[4,1,0]", "wind.turbulence.enabled=true"}, 3);
  auto flight = makeFlight(s);
  flight->reset(s.seed);
  const Vec3 start = flight->targetPosition();
  flight->run();
  const auto future = flight::targetFuture(s, start, s.seed, nullptr, flight::kFeasibilityPeriod_s);
  ASSERT_FALSE(future.empty());
  EXPECT_NEAR(future.back().t_s, flight->simTime_s(), 1e-9);
  EXPECT_LT((future.back().p_world - flight->targetPosition()).norm(), 1e-9)
      << "the bound's target at " << future.back().t_s << " s is not the flight's";
}

TEST(FeasibilityFlights, ATargetRunningAwayIsFeasibleAtTheHandSolvedCatchUpTime) {
  // 60 m ahead at the carrier's height (0.12 m above: the net plane), flying
  // away at 20 m/s. Along x the furthest profile accelerates at H to the top
  // speed V and brakes to 23 m/s (20 + the 3 m/s window) at the end:
  // x(T) = V T - V²/2H - (V - 23)²/2H, caught up when x(T) = 60 - 0.32 + 20 T.
  // The flight itself is lost at once (the target is outside the camera); the
  // bound looks to the time limit.
  const std::vector<std::string> sets = {"target.start=absolute", "target.position=[60,0,10.12]",
                                         "target.speed_mps=20", "target.phi_min_deg=0", "target.phi_max_deg=0",
                                         "target.theta_min_deg=90", "target.theta_max_deg=90"};
  std::vector<std::string> short_sets = sets, long_sets = sets;
  short_sets.push_back("scenario.duration_s=10");
  long_sets.push_back("scenario.duration_s=30");
  const ScenarioParams s = scenario("catch_linear_2ms", long_sets, 1);
  auto f = makeFlight(s);
  const double V = flight::boundTopSpeed_mps(s, f->world().vehicle(), f->envelope());
  const double H = f->envelope().thrust_max_n / f->envelope().mass_kg * std::sin(f->envelope().max_tilt_rad);
  ASSERT_GT(V, 23.0);
  const double t_star = (60.0 - 0.32 + V * V / (2 * H) + (V - 23.0) * (V - 23.0) / (2 * H)) / (V - 20.0);
  ASSERT_GT(t_star, 10.0) << "the short flight must end before the catch-up time";
  const FlightMetrics long_flight = runFlight(s);
  ASSERT_TRUE(long_flight.feasible);
  EXPECT_GE(long_flight.earliest_feasible_s, t_star - 1e-9);
  EXPECT_LE(long_flight.earliest_feasible_s, t_star + flight::kFeasibilityPeriod_s + 1e-9);
  const FlightMetrics short_flight = runFlight(scenario("catch_linear_2ms", short_sets, 1));
  ASSERT_TRUE(short_flight.feasibility_known);
  EXPECT_FALSE(short_flight.feasible);
  EXPECT_TRUE(std::isnan(short_flight.earliest_feasible_s));
}
