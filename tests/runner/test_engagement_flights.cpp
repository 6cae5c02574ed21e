// The engagement from a pad (issue 24 item 2) from the configuration: the pad
// in the scene, carrier.start: pad, pad.* and mission.* with their one-line
// errors, and config/scenarios/engagement_pad.yaml flown to `landed`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "util/config_error.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using test_util::configErrorOf;

namespace {

const std::string kPadScenario = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/engagement_pad.yaml";

}  // namespace

TEST(EngagementConfig, OffByDefaultAndThePadIsNotInTheDefaultScene) {
  const ScenarioParams s = loadScenario("", {});
  EXPECT_FALSE(s.mission.start_on_pad);
  EXPECT_FALSE(s.mission.return_home);
  EXPECT_FALSE(s.world.pad.enabled);
  EXPECT_EQ(modelKey(s).find("pad="), std::string::npos);
  EXPECT_EQ(s.carrier_start, Vec3(0, 0, 10));
}

TEST(EngagementConfig, KeysAreReadAndBadValuesGiveOneLineErrors) {
  const ScenarioParams s = loadScenario("", {"carrier.start=pad", "pad.position=[3,4,0]", "pad.radius_m=1",
                                             "mission.launch_at_s=2", "mission.return=true", "mission.cruise_speed_mps=9"});
  EXPECT_TRUE(s.mission.start_on_pad);
  EXPECT_TRUE(s.world.pad.enabled);
  EXPECT_EQ(s.world.pad.position, Vec3(3, 4, 0));
  EXPECT_DOUBLE_EQ(s.world.pad.radius_m, 1.0);
  EXPECT_DOUBLE_EQ(s.mission.launch_at_s, 2.0);
  EXPECT_TRUE(s.mission.return_home);
  EXPECT_DOUBLE_EQ(s.mission.cruise_speed_mps, 9.0);
  EXPECT_EQ(s.config.resolved()["carrier"]["start"], "pad");
  EXPECT_NE(modelKey(s).find("pad="), std::string::npos);
  const std::pair<std::string, std::string> bad[] = {
      {"carrier.start=home", "or pad"},
      {"carrier.start=[0,0]", "carrier.start"},
      {"pad.radius_m=0.1", "[0.3, 10]"},
      {"pad.height_m=0", "[0.01, 10]"},
      {"pad.position=[0,0,2e4]", "[-10000, 10000]"},
      {"mission.launch_at_s=-2", "[-1, 3600]"},
      {"mission.cruise_speed_mps=60", "[0, 50]"},
      {"mission.landing_speed_mps=5", "[0.1, 3]"},
      {"mission.return=maybe", "mission.return"},
      {"mission.takeof_height_m=3", "unknown key"},
  };
  for (const auto& [set, what] : bad) {
    const std::string key = set.substr(0, set.find('='));
    const std::string e = configErrorOf([&] { loadScenario("", {set}); });
    EXPECT_NE(e.find(key), std::string::npos) << set << ": " << e;
    EXPECT_NE(e.find(what), std::string::npos) << set << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(EngagementConfig, RulesAcrossKeysAreOneLineErrorsWhenTheFlightIsMade) {
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"carrier.start=pad", "pilot.kind=interceptor"}, "cue.enabled"},        // no cue, no launch time
      {{"carrier.start=pad", "pilot.kind=hover"}, "uses the camera"},          // a pilot without the camera
      {{"carrier.start=pad", "cue.enabled=true", "pilot.kind=interceptor", "mission.return=true"}, "net.physics"},
      {{"mission.return=true", "pilot.kind=interceptor"}, "carrier.start: pad"},
  };
  for (const auto& [sets, what] : bad) {
    const std::string e = configErrorOf([&] {
      const ScenarioParams s = loadScenario("", sets);
      makeFlight(s, false, nullptr, nullptr);
    });
    EXPECT_NE(e.find(what), std::string::npos) << sets.back() << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(EngagementFlight, TheCarrierRestsOnThePadWithItsMotorsIdleUntilTheCue) {
  const ScenarioParams s = loadScenario(kPadScenario, {"scenario.duration_s=1"});
  const auto f = makeFlight(s, false, nullptr, nullptr);
  f->reset(1);
  ASSERT_NE(f->engagement(), nullptr);
  const double z0 = f->trueCarrier().p_world.z();
  EXPECT_NEAR(z0, s.world.pad.topZ() + 0.16, 1e-9);  // the skids' depth under the origin
  while (f->step()) {
    EXPECT_TRUE(f->engagement()->onPad());
    EXPECT_NEAR(f->trueCarrier().p_world.z(), z0, 0.01);
    EXPECT_LT(f->trueCarrier().v_world.norm(), 0.05);
  }
  for (double t : f->world().rotorThrusts()) EXPECT_EQ(t, 0.0);
  EXPECT_EQ(f->outcome(), flight::Outcome::kTimeout);  // the cue confirms its track at 1.2 s
}

TEST(EngagementFlight, TakesOffOnTheCueCatchesASlowTargetAndLandsOnThePad) {
  const ScenarioParams s = loadScenario(kPadScenario, {});
  const flight::FlightMetrics m = runFlight(s);
  ASSERT_EQ(m.outcome, flight::Outcome::kLanded) << flight::outcomeName(m.outcome);
  ASSERT_TRUE(m.engagement);
  const flight::EngagementRecord& e = m.engagement_record;
  EXPECT_EQ(m.engagement_phase, "landed");
  EXPECT_NEAR(e.launch_s, e.first_designation_s, 0.1 + 1e-9);  // at the pilot period after the designation
  EXPECT_GT(e.handover_s, e.launch_s);
  EXPECT_GT(e.capture_s, e.handover_s);
  EXPECT_GT(e.touchdown_s, e.capture_s);
  EXPECT_LT(e.touchdown_speed_mps, 1.0);
  EXPECT_LT(e.pad_error_m, 0.5);
  EXPECT_DOUBLE_EQ(m.time_to_catch_s, e.capture_s);
  EXPECT_GT(m.net_retention_s, e.touchdown_s - e.capture_s);  // held in the pocket all the way home
  EXPECT_NEAR(e.top_speed_mps, 20.86, 0.01);  // the airframe with the net's pocket, 1.63 kg
}
