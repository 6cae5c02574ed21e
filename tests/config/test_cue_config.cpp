// The cue: section (config/sim.yaml): the embedded defaults are the code's,
// every key is read with a one-line error naming it and its range, and the old
// designation keys fail with a migration message where they cannot work.
#include <gtest/gtest.h>

#include "util/config_error.hpp"

#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/scenario.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {
const auto& errorOf = test_util::configErrorOf;
}  // namespace

TEST(CueConfig, TheEmbeddedDefaultsAreTheCodesDefaults) {
  const flight::CueParams y = loadScenario("", {}).cue, c;
  EXPECT_EQ(y.enabled, c.enabled);
  EXPECT_EQ(y.site, c.site);
  EXPECT_EQ(y.rate_hz, c.rate_hz);
  EXPECT_EQ(y.latency_s, c.latency_s);
  EXPECT_EQ(y.detection_probability, c.detection_probability);
  EXPECT_EQ(y.max_range_m, c.max_range_m);
  EXPECT_EQ(y.range_std_m, c.range_std_m);
  EXPECT_EQ(y.range_std_per_km_m, c.range_std_per_km_m);
  EXPECT_DOUBLE_EQ(y.azimuth_std_rad, c.azimuth_std_rad);
  EXPECT_DOUBLE_EQ(y.azimuth_std_per_km_rad, c.azimuth_std_per_km_rad);
  EXPECT_DOUBLE_EQ(y.elevation_std_rad, c.elevation_std_rad);
  EXPECT_DOUBLE_EQ(y.elevation_std_per_km_rad, c.elevation_std_per_km_rad);
  EXPECT_EQ(y.false_targets, c.false_targets);
  EXPECT_EQ(y.false_distance_min_m, c.false_distance_min_m);
  EXPECT_EQ(y.false_distance_max_m, c.false_distance_max_m);
  EXPECT_EQ(y.false_speed_mps, c.false_speed_mps);
  EXPECT_DOUBLE_EQ(y.false_turn_std_rad_per_sqrt_s, c.false_turn_std_rad_per_sqrt_s);
  EXPECT_EQ(y.clutter_per_scan, c.clutter_per_scan);
  EXPECT_EQ(y.acquire_timeout_s, c.acquire_timeout_s);
  EXPECT_EQ(y.designate, c.designate);
  EXPECT_EQ(y.handover_std_m, c.handover_std_m);
  EXPECT_EQ(y.tracker.gate_probability, c.tracker.gate_probability);
  EXPECT_EQ(y.tracker.confirm_hits, c.tracker.confirm_hits);
  EXPECT_EQ(y.tracker.confirm_window, c.tracker.confirm_window);
  EXPECT_EQ(y.tracker.delete_after_misses, c.tracker.delete_after_misses);
  EXPECT_EQ(y.tracker.delete_position_std_m, c.tracker.delete_position_std_m);
  EXPECT_EQ(y.tracker.accel_std_mps2, c.tracker.accel_std_mps2);
  EXPECT_EQ(y.tracker.initial_speed_std_mps, c.tracker.initial_speed_std_mps);
  EXPECT_EQ(y.tracker.handover_radius_m, c.tracker.handover_radius_m);
  EXPECT_EQ(y.tracker.handover_speed_mps, c.tracker.handover_speed_mps);
  EXPECT_EQ(y.tracker.handover_ambiguity_ratio, c.tracker.handover_ambiguity_ratio);
}

TEST(CueConfig, KeysAreReadAndBadValuesNameTheKeyAndItsRange) {
  const flight::CueParams p = loadScenario("", {"cue.enabled=true", "cue.rate_hz=5", "cue.noise.azimuth_std_deg=1",
                                                "cue.false_targets.count=2", "cue.designate.rule=first"})
                                  .cue;
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(p.azimuth_std_rad, M_PI / 180.0);
  EXPECT_EQ(p.false_targets, 2);
  EXPECT_EQ(p.designate, flight::CueParams::Designate::kFirst);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"cue.rate_hz=0", "[0.1, 100]"},
      {"cue.latency_s=-1", "[0, 10]"},
      {"cue.detection_probability=1.5", "[0, 1]"},
      {"cue.max_range_m=0", "(0, 100000]"},
      {"cue.noise.range_std_m=-1", "[0, 1000]"},
      {"cue.noise.elevation_std_per_km_deg=31", "[0, 30]"},
      {"cue.false_targets.count=101", "[0, 100]"},
      {"cue.clutter_per_scan=-0.1", "[0, 100]"},
      {"cue.track.confirm_hits=6", "[1, 5]"},
      {"cue.track.gate_probability=1", "(0, 1)"},
      {"cue.designate.ambiguity_ratio=2", "[0, 1]"},
  };
  for (const auto& [set, range] : bad) {
    const std::string key = set.substr(0, set.find('='));
    const std::string e = errorOf([&] { loadScenario("", {set}); });
    EXPECT_NE(e.find(key), std::string::npos) << set << ": " << e;
    EXPECT_NE(e.find(range), std::string::npos) << set << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  std::string e = errorOf([] { loadScenario("", {"cue.false_targets.distance_min_m=50", "cue.false_targets.distance_max_m=20"}); });
  EXPECT_NE(e.find("cue.false_targets.distance_max_m"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"cue.designate.rule=nearest"}); });
  EXPECT_NE(e.find("cue.designate.rule"), std::string::npos) << e;
}

TEST(CueConfig, TheOldDesignationWhereItCannotWorkIsAOneLineMigrationMessage) {
  // Without decoys it used to be ignored silently; with the cue it would be a second designation.
  const ScenarioParams alone = loadScenario("", {"detector.kind=analytic", "decoys.designation_std_m=2"});
  std::string e = errorOf([&] { makeFlight(alone); });
  EXPECT_NE(e.find("decoys.designation_std_m"), std::string::npos) << e;
  EXPECT_NE(e.find("cue.enabled: true"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const ScenarioParams both =
      loadScenario("", {"detector.kind=analytic", "decoys.count=3", "decoys.designation_std_m=2", "cue.enabled=true"});
  e = errorOf([&] { makeFlight(both); });
  EXPECT_NE(e.find("cue.enabled"), std::string::npos) << e;
  EXPECT_NE(e.find("decoys.designation_std_m: 0"), std::string::npos) << e;
  // Among decoys the old keys fly as before.
  EXPECT_NO_THROW(makeFlight(loadScenario("", {"detector.kind=analytic", "decoys.count=3", "decoys.designation_std_m=2"})));
}
