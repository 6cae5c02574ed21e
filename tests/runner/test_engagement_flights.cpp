// The engagement from a pad (issue 24 item 2) from the configuration: the pad
// in the scene, carrier.start: pad, pad.* and mission.* with their one-line
// errors, and config/scenarios/engagement_pad.yaml flown to `landed`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "util/config_error.hpp"
#include "util/temp_dir.hpp"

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

// A recorded target that ends while the carrier is carrying it home: the
// recording's end is no escape once the target is in the net (it was, before
// 2026-12-25: a caught target's flight ended `escaped` with the recording).
class RecordedEngagement : public test_util::TempDirTest {
 protected:
  RecordedEngagement() : TempDirTest("rmpcatch_recorded_engagement_") {}
};

TEST_F(RecordedEngagement, ARecordingThatEndsWhileTheTargetIsCarriedHomeStillLands) {
  // The pad scenario's target (2 m/s, level, towards the pad) as a recording
  // of 25 s: the capture comes at ~15 s, the landing at ~45 s.
  std::string csv = "timestamp,tx,ty,tz\n";
  for (int i = 0; i <= 250; ++i) {
    const double t = 0.1 * i;
    csv += std::to_string(t) + "," + std::to_string(-2.0 * t) + ",0,0\n";
  }
  const std::string file = write("line.csv", csv);
  const ScenarioParams s = loadScenario(kPadScenario, {"target.path=recorded", "target.recorded.file=" + file});
  const flight::FlightMetrics m = runFlight(s);
  ASSERT_TRUE(m.engagement);
  const flight::EngagementRecord& e = m.engagement_record;
  EXPECT_LT(e.capture_s, 25.0);  // caught before the recording ends ...
  EXPECT_GT(e.touchdown_s, 25.0);  // ... and landed after it
  EXPECT_EQ(m.outcome, flight::Outcome::kLanded) << flight::outcomeName(m.outcome);
  EXPECT_GT(m.net_retention_s, e.touchdown_s - e.capture_s);  // held in the pocket all the way home
}

namespace {

/// A log.csv column's values from time `from_s` on (by name; empty when absent).
std::vector<double> logColumn(const std::string& csv, const std::string& name, double from_s) {
  std::vector<double> out;
  std::size_t eol = csv.find('\n');
  const std::string header = csv.substr(0, eol);
  int col = -1, i = 0;
  for (std::size_t a = 0; a <= header.size(); ++i) {
    std::size_t b = header.find(',', a);
    if (b == std::string::npos) b = header.size();
    if (header.compare(a, b - a, name) == 0) col = i;
    a = b + 1;
  }
  if (col < 0) return out;
  for (std::size_t row = eol + 1; row < csv.size(); row = eol + 1) {
    eol = csv.find('\n', row);
    if (eol == std::string::npos) eol = csv.size();
    const std::string line = csv.substr(row, eol - row);
    std::size_t a = 0;
    for (int k = 0; k < col; ++k) a = line.find(',', a) + 1;
    if (std::stod(line.substr(0, line.find(','))) >= from_s) out.push_back(std::stod(line.substr(a)));
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? std::nan("") : v[v.size() / 2];
}

// The campaign's v12 cell (config/campaigns/engagement.yaml): 200 m out, 40 m up, 12 m/s.
std::vector<std::string> v12Cell(std::uint64_t seed, const std::string& friction, bool distress = false) {
  return {"scenario.duration_s=180", "scenario.seed=" + std::to_string(seed), "camera.gimbal.enabled=true",
          "target.position=[200,0,40]", "target.speed_mps=12", "target.phi_min_deg=135",
          "target.phi_max_deg=225", "target.mass_kg=1", "net.friction=" + friction,
          std::string("net.release_distress=") + (distress ? "true" : "false")};
}

}  // namespace

TEST(EngagementFlight, LogsTheCarriedTargetsPlaceInThePocketOnlyWithNetPhysics) {
  std::string without;
  FlightOptions o;
  o.log_csv = &without;
  runFlight(loadScenario("", {"scenario.duration_s=0.2"}), o);
  EXPECT_EQ(without.find("net_target"), std::string::npos);
  EXPECT_EQ(without.find("roll_pitch_scale"), std::string::npos);
  std::string with;
  o.log_csv = &with;
  runFlight(loadScenario(kPadScenario, {"scenario.duration_s=0.2"}), o);
  for (const char* c : {"net_target_x_m", "net_target_y_m", "net_target_z_m", "net_target_off_axis_m",
                        "net_target_arm_m", "collective_demand_n", "torque_x_nm", "torque_y_nm", "roll_pitch_scale"}) {
    EXPECT_EQ(logColumn(with, c, 0.0).size(), 20u) << c;
  }
}

// The way home (docs/FLIGHT.md "The way home"), tuning seed 1013 of the v12 cell:
// with the net's default friction (0.8) the 1 kg target stays wedged ~0.14 m off the
// pocket's centre after the capture (the median from `caught` on), the roll/pitch torque it asks takes the rotors'
// collective and the carrier sinks to the ground; in the engagement's slippery pocket
// (engagement_pad.yaml: 0.3) it slides to the bottom and the carrier lands with it.
TEST(EngagementFlight, ATargetWedgedOffThePocketsCentreCrashesOnTheWayHomeAndASlipperyPocketLandsIt) {
  for (const char* friction : {"0.8", "0.3"}) {
    std::string log;
    FlightOptions o;
    o.log_csv = &log;
    const flight::FlightMetrics m = runFlight(loadScenario(kPadScenario, v12Cell(1013, friction)), o);
    ASSERT_TRUE(m.engagement);
    const double caught = m.engagement_record.capture_s;
    ASSERT_TRUE(std::isfinite(caught)) << friction;
    const std::vector<double> off = logColumn(log, "net_target_off_axis_m", caught);
    ASSERT_GT(off.size(), 100u);
    // where the target lay from `caught` to the end (the crash or the touchdown)
    const double settled = median(off);
    if (std::string(friction) == "0.8") {
      EXPECT_EQ(m.outcome, flight::Outcome::kCrashed) << flight::outcomeName(m.outcome);
      EXPECT_GT(settled, 0.1);
    } else {
      EXPECT_EQ(m.outcome, flight::Outcome::kLanded) << flight::outcomeName(m.outcome);
      EXPECT_LT(settled, 0.07);
      EXPECT_LT(m.engagement_record.touchdown_speed_mps, 1.0);
    }
  }
}

namespace {

// The campaign's m2 cell (config/campaigns/engagement.yaml: nominal, 200 m out, 40 m
// up, 8 m/s) at target.mass_kg `mass`.
std::vector<std::string> massCell(const std::string& mass, const std::string& release) {
  return {"scenario.duration_s=180", "camera.gimbal.enabled=true", "target.position=[200,0,40]",
          "target.speed_mps=8", "target.phi_min_deg=135", "target.phi_max_deg=225",
          "target.mass_kg=" + mass, "net.release=" + release};
}

struct Flown {
  flight::Outcome outcome = flight::Outcome::kRunning;
  flight::EngagementRecord record;
  bool touched_terrain = false;
  double target_z_end = 0.0;
};

Flown flyStepwise(flight::Flight& f, std::uint64_t seed) {
  Flown out;
  f.reset(seed);
  while (f.step()) out.touched_terrain = out.touched_terrain || f.world().carrierTouchesTerrain();
  out.outcome = f.outcome();
  out.record = f.engagement()->record();
  out.target_z_end = f.world().targetPosition().z();
  return out;
}

}  // namespace

// The release (docs/FLIGHT.md "Release"), tuning seed 1000 of the m2 cell: carrier
// 1.53 kg + pocket 0.1 kg + target 2 kg weigh 35.6 N, more than the collective limit
// (32.4 N). Without the release the carrier comes down with the target and crashes;
// with it the estimated carried mass (3.63 kg true) passes 0.9 x 3.30 kg a window
// after `caught`, the target falls out of the pocket to the ground, and the carrier
// lands on the pad alone (`released`), never touching the ground. Flown twice by one
// Flight: the reset restores the target's contacts (the same flight bit for bit).
// The same seed at 1 kg (2.63 kg carried) releases nothing and lands with it.
// The distress rule (docs/FLIGHT.md "Release"): the wedged target above (tuning
// seed 1013 of the v12 cell, friction 0.8) weighs 2.61 kg with the carrier,
// below the mass rule's 0.9 x 3.30 kg, but its torque leaves the collective
// short and the carrier sinks: without the rule it crashes; with it the net lets
// the target go once the carrier has sunk faster than 4 m/s with its controller
// saturated for 0.5 s, and the carrier lands alone, never touching the ground.
TEST(EngagementFlight, ACarrierSinkingWithAWedgedTargetReleasesItAndLandsAlone) {
  std::uint64_t touched = 0;
  for (bool distress : {false, true}) {
    const auto f = makeFlight(loadScenario(kPadScenario, v12Cell(1013, "0.8", distress)), false, nullptr, nullptr);
    f->reset(1013);
    bool terrain = false;
    while (f->step()) terrain = terrain || f->world().carrierTouchesTerrain();
    const flight::EngagementRecord& e = f->engagement()->record();
    ASSERT_TRUE(std::isfinite(e.capture_s));
    if (!distress) {
      EXPECT_EQ(f->outcome(), flight::Outcome::kCrashed) << flight::outcomeName(f->outcome());
      EXPECT_TRUE(std::isnan(e.released_s));
      continue;
    }
    EXPECT_EQ(f->outcome(), flight::Outcome::kReleased) << flight::outcomeName(f->outcome());
    EXPECT_EQ(e.release_rule, flight::ReleaseRule::kDistress);
    EXPECT_GT(e.released_s, e.capture_s);
    EXPECT_LT(e.release_mass_estimate_kg, 0.9 * 32.4 / 9.81);  // the mass rule would not have let go
    EXPECT_LT(e.touchdown_speed_mps, 1.0);
    EXPECT_LT(e.pad_error_m, 0.5);
    EXPECT_LT(f->world().targetPosition().z(), 0.5);  // it fell out of the pocket
    touched += terrain ? 1 : 0;
  }
  EXPECT_EQ(touched, 0u);
}

TEST(EngagementFlight, ACarrierThatCannotCarryItsCatchReleasesItAndLandsAlone) {
  const auto off = makeFlight(loadScenario(kPadScenario, massCell("2", "false")), false, nullptr, nullptr);
  const Flown kept = flyStepwise(*off, 1000);
  EXPECT_EQ(kept.outcome, flight::Outcome::kCrashed) << flight::outcomeName(kept.outcome);
  EXPECT_TRUE(std::isfinite(kept.record.capture_s));

  const auto f = makeFlight(loadScenario(kPadScenario, massCell("2", "true")), false, nullptr, nullptr);
  Flown first;
  for (int run = 0; run < 2; ++run) {
    const Flown r = flyStepwise(*f, 1000);
    ASSERT_EQ(r.outcome, flight::Outcome::kReleased) << flight::outcomeName(r.outcome);
    EXPECT_FALSE(r.touched_terrain);
    const flight::EngagementRecord& e = r.record;
    EXPECT_NEAR(e.released_s - e.capture_s, 1.0, 0.01);  // one window after `caught`
    EXPECT_EQ(e.release_rule, flight::ReleaseRule::kMass);
    EXPECT_GT(e.release_mass_estimate_kg, 0.9 * 32.4 / 9.81);
    EXPECT_NEAR(e.release_mass_estimate_kg, 1.63 + 2.0, 0.15);
    EXPECT_GT(e.touchdown_s, e.released_s);
    EXPECT_LT(e.touchdown_speed_mps, 1.0);
    EXPECT_LT(e.pad_error_m, 0.5);
    EXPECT_LT(r.target_z_end, 0.5);  // it fell out of the pocket and lies on the ground
    if (run == 0) {
      first = r;
    } else {  // bit for bit after the reset
      EXPECT_EQ(e.released_s, first.record.released_s);
      EXPECT_EQ(e.release_mass_estimate_kg, first.record.release_mass_estimate_kg);
      EXPECT_EQ(e.touchdown_s, first.record.touchdown_s);
      EXPECT_EQ(r.target_z_end, first.target_z_end);
    }
  }
  EXPECT_EQ(flight::outcomeName(flight::Outcome::kReleased), std::string("released"));

  const flight::FlightMetrics one = runFlight(loadScenario(kPadScenario, [] {
    auto s = massCell("1", "true");
    s.push_back("scenario.seed=1000");
    return s;
  }()));
  EXPECT_EQ(one.outcome, flight::Outcome::kLanded) << flight::outcomeName(one.outcome);
  EXPECT_TRUE(std::isnan(one.engagement_record.released_s));
  EXPECT_GT(one.net_retention_s, one.engagement_record.touchdown_s - one.engagement_record.capture_s);
}

TEST(EngagementConfig, TheReleaseKeysAreReadAndBadValuesGiveOneLineErrors) {
  const ScenarioParams s = loadScenario("", {"net.release=false", "net.release_window_s=2", "net.release_mass_ratio=1.1",
                                             "net.release_distress=false", "net.release_sink_mps=3",
                                             "net.release_tilt_deg=50", "net.release_distress_s=1", "mission.floor_m=5"});
  EXPECT_FALSE(s.mission.release.enabled);
  EXPECT_DOUBLE_EQ(s.mission.release.window_s, 2.0);
  EXPECT_DOUBLE_EQ(s.mission.release.mass_ratio, 1.1);
  EXPECT_FALSE(s.mission.release.distress);
  EXPECT_DOUBLE_EQ(s.mission.release.sink_mps, 3.0);
  EXPECT_DOUBLE_EQ(s.mission.release.tilt_deg, 50.0);
  EXPECT_DOUBLE_EQ(s.mission.release.distress_s, 1.0);
  EXPECT_DOUBLE_EQ(s.mission.floor_m, 5.0);
  const ScenarioParams d = loadScenario("", {});
  EXPECT_TRUE(d.mission.release.enabled);
  EXPECT_DOUBLE_EQ(d.mission.release.window_s, 1.0);
  EXPECT_DOUBLE_EQ(d.mission.release.mass_ratio, 0.9);
  EXPECT_TRUE(d.mission.release.distress);
  EXPECT_DOUBLE_EQ(d.mission.release.sink_mps, 4.0);
  EXPECT_DOUBLE_EQ(d.mission.release.tilt_deg, 60.0);
  EXPECT_DOUBLE_EQ(d.mission.release.distress_s, 0.5);
  EXPECT_DOUBLE_EQ(d.mission.floor_m, 3.0);
  for (const auto& [set, what] : std::vector<std::pair<std::string, std::string>>{
           {"net.release_window_s=0.05", "[0.1, 10]"}, {"net.release_mass_ratio=3", "[0.5, 2]"},
           {"net.release=sometimes", "net.release"}, {"net.release_sink_mps=0.1", "[0.5, 20]"},
           {"net.release_tilt_deg=200", "[10, 180]"}, {"net.release_distress_s=11", "[0, 10]"},
           {"net.release_distress=maybe", "net.release_distress"}, {"mission.floor_m=-1", "[0, 500]"}}) {
    const std::string e = configErrorOf([&] { loadScenario("", {set}); });
    EXPECT_NE(e.find(set.substr(0, set.find('='))), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}
