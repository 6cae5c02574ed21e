// Issue 9's headline tests of the interceptor on fixed seeds (1-10, chosen
// before any of them was flown), through the whole pipeline with the analytic
// detector. Evaluation numbers come from config/campaigns/interceptor.yaml.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/runner/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

ScenarioParams interceptorScenario(const std::string& name, std::vector<std::string> sets, std::uint64_t seed) {
  sets.insert(sets.begin(), {"pilot.kind=interceptor", "detector.kind=analytic"});
  ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
  s.seed = seed;
  return s;
}

}  // namespace

TEST(InterceptorFlights, CatchesLinearFourMetresPerSecondSlowly) {
  int caught = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const FlightMetrics m = runFlight(interceptorScenario(
        "catch_linear_2ms", {"target.speed_mps=4.0", "scenario.duration_s=40"}, seed));
    if (m.outcome != flight::Outcome::kCaught) continue;
    ++caught;
    EXPECT_LT(m.capture_relative_speed_mps, 2.0) << "seed " << seed;
    EXPECT_LT(m.capture_horizontal_miss_m, 0.32) << "seed " << seed;  // inside the net ring
  }
  EXPECT_GE(caught, 9);
}

// The thesis planner's recover mode dives on this case (a 4 m/s follow flight
// with a 600 px initial image error); the interceptor must not crash.
TEST(InterceptorFlights, NoCrashOnTheRecoverDiveCase) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FlightMetrics m = runFlight(interceptorScenario(
        "follow_linear_2ms", {"target.speed_mps=4.0", "target.pixel_error_px=600"}, seed));
    EXPECT_NE(m.outcome, flight::Outcome::kCrashed) << "seed " << seed;
    EXPECT_GT(m.min_ground_clearance_m, 2.0) << "seed " << seed;
  }
}

TEST(InterceptorFlights, SameOutcomesOnTwoCameras) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FlightMetrics a = runFlight(interceptorScenario("catch_linear_2ms", {}, seed));
    const FlightMetrics b = runFlight(interceptorScenario(
        "catch_linear_2ms",
        {"camera.width_px=1280", "camera.height_px=960", "camera.fx_px=900", "camera.fy_px=900"}, seed));
    EXPECT_EQ(a.outcome, b.outcome) << "seed " << seed;
    EXPECT_EQ(a.outcome, flight::Outcome::kCaught) << "seed " << seed;
  }
}
