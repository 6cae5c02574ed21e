// Closed-loop flights through the whole pipeline (physics, camera, planner,
// controller), asserting the outcome and a physical figure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "rmpcatch/runner/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
namespace fs = std::filesystem;

namespace {

ScenarioParams scenario(const std::string& name, const std::vector<std::string>& sets = {}) {
  return loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Flight, StationaryTargetIsCaughtWithAnalyticDetector) {
  const FlightMetrics m = runFlight(scenario("catch_stationary", {"detector.kind=analytic"}));
  EXPECT_EQ(outcomeName(m.outcome), std::string("caught")) << "after " << m.sim_time_s << " s";
  EXPECT_GT(m.min_ground_clearance_m, 2.0);
  EXPECT_NEAR(m.detection_rate_hz, 30.0, 0.5);
}

TEST(Flight, StationaryTargetIsCaughtWithRenderedDetectorFromTheSameSeed) {
  const FlightMetrics m = runFlight(scenario("catch_stationary", {"detector.kind=rendered"}));
  EXPECT_EQ(outcomeName(m.outcome), std::string("caught")) << "after " << m.sim_time_s << " s";
  EXPECT_EQ(m.detector, "rendered");
  // The rendered detector agrees with the pinhole projection of the truth.
  EXPECT_LT(m.mean_render_analytic_diff_px, 1.0);
  EXPECT_GT(m.valid_detection_fraction, 0.9);
}

TEST(Flight, LinearTargetIsFollowedAtFiveMetres) {
  // 2 m/s linear, catching disabled: followed 20 s, mean distance over the last
  // 10 s within 5 ± 1.5 m.
  FlightOptions o;
  o.keep_series = true;
  const FlightMetrics m = runFlight(scenario("follow_linear_2ms", {"detector.kind=analytic"}), o);
  EXPECT_EQ(outcomeName(m.outcome), std::string("followed"));
  double sum = 0;
  int n = 0;
  for (const auto& s : m.series) {
    if (s.t_s >= 10.0) sum += s.distance_m, ++n;
  }
  ASSERT_GT(n, 90);
  EXPECT_NEAR(sum / n, 5.0, 1.5) << "mean distance over the last 10 s";
}

TEST(Flight, SameSeedGivesIdenticalLogs) {
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_determinism_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const ScenarioParams s = scenario("catch_random_2ms", {"detector.kind=analytic", "scenario.duration_s=8"});
  FlightOptions a, b;
  a.out_dir = (dir / "a").string();
  b.out_dir = (dir / "b").string();
  runFlight(s, a);
  runFlight(s, b);
  const std::string la = slurp(dir / "a" / "log.csv"), lb = slurp(dir / "b" / "log.csv");
  EXPECT_GT(la.size(), 10000u);
  EXPECT_EQ(la, lb);
  // A different seed flies differently.
  ScenarioParams s2 = s;
  s2.seed = s.seed + 1;
  FlightOptions c;
  c.out_dir = (dir / "c").string();
  runFlight(s2, c);
  EXPECT_NE(slurp(dir / "c" / "log.csv"), la);
  fs::remove_all(dir);
}

TEST(Flight, DetectionLossEndsTheFlightAsLost) {
  // A target far beyond the 30 m range is never detected: lost after 1 s.
  const FlightMetrics m = runFlight(scenario("catch_stationary", {"detector.kind=analytic", "target.start=absolute",
                                                                  "target.position=[0,0,60]"}));
  EXPECT_EQ(outcomeName(m.outcome), std::string("lost"));
  EXPECT_NEAR(m.sim_time_s, 1.0, 0.01);
}
