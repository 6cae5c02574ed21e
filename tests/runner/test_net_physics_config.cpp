// Net physics from the configuration (issue 24 item 3): net.* and the target
// body's target.* keys, their one-line errors, the default that leaves every
// committed world as it was, and the example scenario flown by the interceptor.
#include <gtest/gtest.h>

#include <string>

#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "util/config_error.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using test_util::configErrorOf;

TEST(NetPhysicsConfig, OffByDefaultWithTheDocumentedDefaults) {
  const ScenarioParams s = loadScenario("", {});
  EXPECT_FALSE(s.world.net_physics.enabled);
  EXPECT_DOUBLE_EQ(s.world.net_physics.target_mass_kg, 1.0);
  EXPECT_DOUBLE_EQ(s.world.net_physics.target_thrust_max_n, 25.0);
  EXPECT_EQ(s.target_after_capture, sim::TargetBehaviour::kCut);
  EXPECT_DOUBLE_EQ(s.outcome.net_hold_s, 1.0);
  EXPECT_DOUBLE_EQ(s.world.net_physics.ring_height_m, 0.40);
}

TEST(NetPhysicsConfig, KeysAreReadAndBadValuesGiveOneLineErrors) {
  const ScenarioParams s = loadScenario("", {"net.physics=true", "target.mass_kg=1.5", "target.after_capture=fight",
                                             "net.hold_s=2", "net.pocket_stiffness_n_per_m=800"});
  EXPECT_TRUE(s.world.net_physics.enabled);
  EXPECT_DOUBLE_EQ(s.world.net_physics.target_mass_kg, 1.5);
  EXPECT_EQ(s.target_after_capture, sim::TargetBehaviour::kFight);
  EXPECT_DOUBLE_EQ(s.outcome.net_hold_s, 2.0);
  EXPECT_DOUBLE_EQ(s.world.net_physics.pocket_stiffness_n_per_m, 800.0);
  const std::pair<std::string, std::string> bad[] = {
      {"target.mass_kg=0", "[0.1, 10]"},
      {"target.mass_kg=20", "[0.1, 10]"},
      {"target.thrust_max_n=0", "(0, 500]"},
      {"net.hold_s=-1", "[0, 60]"},
      {"net.ring_height_m=0.1", "[0.25, 1]"},
      {"target.after_capture=flee", "fly"},
  };
  for (const auto& [set, range] : bad) {
    const std::string key = set.substr(0, set.find('='));
    const std::string e = configErrorOf([&] { loadScenario("", {set}); });
    EXPECT_NE(e.find(key), std::string::npos) << set << ": " << e;
    EXPECT_NE(e.find(range), std::string::npos) << set << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  const std::string e = configErrorOf([] { loadScenario("", {"net.physics=true", "target.mass_kg=3"}); });
  EXPECT_NE(e.find("target.thrust_max_n"), std::string::npos) << e;
  EXPECT_NE(e.find("29.43"), std::string::npos) << e;
  // Off, the same keys are not checked against each other.
  EXPECT_EQ(configErrorOf([] { loadScenario("", {"target.mass_kg=3"}); }), "");
}

TEST(NetPhysicsConfig, TheExampleScenarioEndsCaughtWithTheTargetInThePocket) {
  const ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/net_physics.yaml",
                                        {"detector.kind=analytic"});
  ASSERT_TRUE(s.world.net_physics.enabled);
  const flight::FlightMetrics m = runFlight(s);
  ASSERT_EQ(m.outcome, flight::Outcome::kCaught) << flight::outcomeName(m.outcome);
  EXPECT_GE(m.net_retention_s, s.outcome.net_hold_s - 1e-9);
  EXPECT_LT(m.capture_relative_speed_mps, 3.0);
  EXPECT_GT(m.capture_impulse_ns, 0.0);
  EXPECT_LE(m.capture_altitude_loss_m, 1.5);
  EXPECT_LE(m.capture_peak_tilt_deg, 35.0);
}
