// Campaigns: the YAML schema and its errors, seeds that do not depend on
// --jobs or order, resume after an interruption, shards + merge, Wilson
// intervals. Flights are short (2 s) with the analytic detector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"

namespace fs = std::filesystem;
using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

namespace {

const std::string kSrc = RMPCATCH_SOURCE_DIR;

// 2 cells x 3 seeds of 2 s follow flights.
const std::string kTiny = R"(
name: tiny
scenario: config/scenarios/follow_linear_2ms.yaml
seed: 11
seeds_per_cell: 3
success: followed
set:
  scenario.duration_s: 2.0
  detector: {kind: analytic}
axes:
  target.path: [linear, random]
thesis:
  linear: "15/15"
)";

Campaign tiny(const std::vector<std::string>& sets = {}) { return loadCampaignText(kTiny, "tiny.yaml", kSrc, sets); }

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    loadCampaignText(text, "bad.yaml", kSrc, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// results.csv rows without wall_time_s (the only column that may differ
/// between identical flights), sorted.
std::vector<std::string> comparableRows(const fs::path& dir) {
  const CsvTable t = readCsv((dir / kResultsFile).string());
  const int wall = t.column("wall_time_s");
  std::vector<std::string> rows;
  for (auto r : t.rows) {
    if (wall >= 0) r.erase(r.begin() + wall);
    rows.push_back(csvLine(r));
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

std::vector<std::string> sortedSeries(const fs::path& dir) {
  const CsvTable t = readCsv((dir / kSeriesFile).string());
  std::vector<std::string> rows;
  for (const auto& r : t.rows) rows.push_back(csvLine(r));
  std::sort(rows.begin(), rows.end());
  return rows;
}

class CampaignRun : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rmpcatch_campaign_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  CampaignRunOptions opts(const std::string& sub, int jobs = 1) const {
    CampaignRunOptions o;
    o.out_dir = (root_ / sub).string();
    o.jobs = jobs;
    o.plots = false;
    o.quiet = true;
    o.command = "test";
    return o;
  }
  fs::path root_;
};

}  // namespace

// --- schema --------------------------------------------------------------------

TEST(CampaignFile, AxesExpandToNamedCellsWithKeyColumnsAndThesisFigures) {
  const Campaign c = tiny();
  ASSERT_EQ(c.info.cells.size(), 2u);
  EXPECT_EQ(c.info.cells[0].name, "linear");
  EXPECT_EQ(c.info.cells[1].name, "random");
  EXPECT_EQ(c.info.key_columns, std::vector<std::string>{"target.path"});
  EXPECT_EQ(c.info.cells[1].key_values, std::vector<std::string>{"random"});
  EXPECT_EQ(c.info.cells[0].thesis.success, "15/15");
  EXPECT_TRUE(c.info.cells[1].thesis.empty());
  EXPECT_EQ(c.info.flightCount(), 6u);
  EXPECT_EQ(c.scenarios[1].target_path.kind, sim::PathKind::kRandom);
  EXPECT_DOUBLE_EQ(c.scenarios[0].duration_s, 2.0);
  EXPECT_EQ(c.scenarios[0].perception.detector, flight::PerceptionParams::Detector::kAnalytic);
  EXPECT_FALSE(c.scenarios[0].catch_enabled);  // from the base scenario
}

TEST(CampaignFile, GridIsFirstAxisSlowestAndExplicitCellsCrossTheGrid) {
  const Campaign c = loadCampaignText(R"(
success: not_crashed
cells:
  - {name: a, set: {target.speed_mps: 1.0}}
  - {name: b, set: {target.speed_mps: 3.0}, seeds: 2}
axes:
  target.path: [linear, random]
  target.pixel_error_px: {values: [100, 300], labels: [e100, e300]}
)",
                                      "grid.yaml", kSrc);
  std::vector<std::string> names;
  for (const auto& cell : c.info.cells) names.push_back(cell.name);
  const std::vector<std::string> want = {"a_linear_e100", "a_linear_e300", "a_random_e100", "a_random_e300",
                                         "b_linear_e100", "b_linear_e300", "b_random_e100", "b_random_e300"};
  EXPECT_EQ(names, want);
  EXPECT_EQ(c.info.cells[5].group, "b_linear");
  EXPECT_EQ(c.info.cells[5].label, "e300");
  EXPECT_EQ(c.info.cells[5].flights, 2);
  EXPECT_EQ(c.info.cells[0].flights, 1);
  EXPECT_DOUBLE_EQ(c.scenarios[5].target_path.speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(c.scenarios[5].target_pixel_error_px, 300.0);
  const std::vector<std::string> cols = {"target.path", "target.pixel_error_px", "target.speed_mps"};
  EXPECT_EQ(c.info.key_columns, cols);
}

TEST(CampaignFile, PerCellScenarioAndSuccessOverrideTheCampaigns) {
  const Campaign c = loadCampaignText(R"(
scenario: config/scenarios/follow_linear_2ms.yaml
success: followed
cells:
  - {name: follow}
  - {name: catch, scenario: config/scenarios/catch_stationary.yaml, success: caught, thesis: {success: "≥12/15", note: x}}
)",
                                      "cells.yaml", kSrc);
  EXPECT_EQ(c.info.cells[0].success, SuccessCriterion::kFollowed);
  EXPECT_EQ(c.info.cells[1].success, SuccessCriterion::kCaught);
  EXPECT_EQ(c.scenarios[1].target_path.kind, sim::PathKind::kStationary);
  EXPECT_TRUE(c.scenarios[1].catch_enabled);
  EXPECT_EQ(c.info.cells[1].thesis.success, "≥12/15");
  EXPECT_EQ(c.info.cells[1].thesis.note, "x");
}

TEST(CampaignFile, CommandLineSetsApplyToEveryCellLastAndChangeTheHash) {
  const Campaign a = tiny();
  const Campaign b = tiny({"target.speed_mps=3"});
  EXPECT_DOUBLE_EQ(b.scenarios[0].target_path.speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(b.scenarios[1].target_path.speed_mps, 3.0);
  EXPECT_NE(a.info.hash, b.info.hash);
  EXPECT_EQ(a.info.hash, tiny().info.hash);  // deterministic
  // A value deep in a list.
  const Campaign c = tiny({"estimator.models=[{kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2.0, "
                           "initial_probability: 0.8}]"});
  const Campaign d = tiny({"estimator.models=[{kind: constant_velocity, process_noise_psd: 0.006, mean_sojourn_s: 2.0, "
                           "initial_probability: 0.8}]"});
  EXPECT_NE(c.info.hash, a.info.hash);
  EXPECT_NE(c.info.hash, d.info.hash);
}

TEST(CampaignFile, LandedNeedsThePadAndReturnAndPadCampaignsGetTheEngagementColumns) {
  EXPECT_NE(errorOf("success: landed\nscenario: config/scenarios/catch_stationary.yaml\n").find("'landed' needs"),
            std::string::npos);
  const Campaign e = loadCampaignText(R"(
scenario: config/scenarios/engagement_pad.yaml
success: landed
cells:
  - {name: near}
)",
                                      "pad.yaml", kSrc);
  EXPECT_EQ(e.info.cells[0].success, SuccessCriterion::kLanded);
  EXPECT_TRUE(e.info.engagement_columns);
  const auto h = resultsHeader(e.info);
  for (const char* k : {"touchdown_speed_mps", "capture_altitude_loss_m", "cue_designated_target_fraction",
                        "engagement_phase", "max_speed_mps"}) {
    EXPECT_NE(std::find(h.begin(), h.end(), k), h.end()) << k;
  }
  EXPECT_EQ(h.back(), "error");
  EXPECT_EQ(h[h.size() - 3], "detector");
  // campaign.json keeps the flag; a campaign without a pad neither has it nor the columns.
  EXPECT_TRUE(campaignInfoFromJson(campaignInfoJson(e.info)).engagement_columns);
  const Campaign t = tiny();
  EXPECT_FALSE(t.info.engagement_columns);
  EXPECT_FALSE(campaignInfoJson(t.info).contains("engagement_columns"));
  const auto th = resultsHeader(t.info);
  EXPECT_EQ(std::find(th.begin(), th.end(), "touchdown_speed_mps"), th.end());
  EXPECT_EQ(h.size() - e.info.modes.size() - e.info.key_columns.size(),
            th.size() - t.info.modes.size() - t.info.key_columns.size() + 24);  // the 24 engagement columns
  EXPECT_NE(std::find(h.begin(), h.end(), "release_rule"), h.end());
}

// Loading a campaign copies the whole configuration tree once per scenario
// file, not once per cell (cells derive from it: Config::derive), and compiles
// each distinct model once; a worker that adopts those scenes compiles none.
TEST(CampaignFile, LoadingCopiesTheTreeOncePerScenarioFileAndCompilesEachModelOnce) {
  const std::string grid = R"(
name: grid
scenario: config/scenarios/follow_linear_2ms.yaml
seeds_per_cell: 1
success: followed
set: {scenario.duration_s: 1.0, detector.kind: analytic, world.profile: thesis}
axes:
  target.path: [linear, random, zigzag, stationary]
  target.speed_mps: [1.0, 2.0, 3.0]
cells:
  - {name: a}
  - {name: b, set: {target.distance_max_m: 9.0}}
  - {name: c, scenario: config/scenarios/catch_stationary.yaml, success: caught}
)";
  const std::size_t before = Config::treeCopies();
  const Campaign c = loadCampaignText(grid, "grid.yaml", kSrc);
  ASSERT_EQ(c.info.cells.size(), 36u);
  EXPECT_EQ(Config::treeCopies() - before, 2u);  // two scenario files
  ASSERT_TRUE(c.scenes);
  std::set<std::string> models;
  for (const auto& sp : c.scenarios) models.insert(modelKey(sp));
  EXPECT_EQ(c.scenes->compilations(), models.size());
  EXPECT_EQ(c.scenes->size(), std::min(models.size(), kCampaignScenes));
  // Each cell is its own configuration: a cell's overlay shows in no other.
  EXPECT_EQ(c.scenarios[0].target_path.kind, sim::PathKind::kLinear);
  EXPECT_DOUBLE_EQ(c.scenarios[0].target_path.speed_mps, 1.0);
  EXPECT_EQ(c.scenarios[11].target_path.kind, sim::PathKind::kStationary);
  EXPECT_DOUBLE_EQ(c.scenarios[11].target_path.speed_mps, 3.0);
  EXPECT_EQ(c.scenarios[12].config.root().child("target").fileOf("distance_max_m"), "grid.yaml (cell b_linear_1.0): set");
  EXPECT_NE(c.scenarios[0].config.root().child("target").fileOf("distance_max_m"),
            c.scenarios[12].config.root().child("target").fileOf("distance_max_m"));
  EXPECT_EQ(loadCampaignText(grid, "grid.yaml", kSrc).info.hash, c.info.hash);

  FlightResources worker;
  worker.scenes.adopt(*c.scenes);
  ScenarioParams sp = c.scenarios[5];
  sp.seed = 3;
  runFlight(sp, FlightOptions{}, &worker);
  EXPECT_EQ(worker.scenes.compilations(), 0u);  // the checked scene, inherited
  // Under the net rule (the field world) a camera pilot's flight makes the
  // target collide: another scene than the one checked, compiled by the worker.
  ScenarioParams net = sp;
  net.outcome.catch_rule = flight::OutcomeParams::CatchRule::kNet;
  runFlight(net, FlightOptions{}, &worker);
  EXPECT_EQ(worker.scenes.compilations(), 1u);
}

TEST(CampaignFile, ShippedCampaignsLoad) {
  for (const char* f : {"smoke", "thesis_follow", "thesis_follow_rd", "thesis_catch"}) {
    SCOPED_TRACE(f);
    const Campaign c = loadCampaign(kSrc + "/config/campaigns/" + f + ".yaml");
    EXPECT_GT(c.info.flightCount(), 0u);
  }
  EXPECT_EQ(loadCampaign(kSrc + "/config/campaigns/thesis_follow.yaml").info.flightCount(), 180u);
  EXPECT_EQ(loadCampaign(kSrc + "/config/campaigns/thesis_catch.yaml").info.flightCount(), 75u);
  const Campaign rd = loadCampaign(kSrc + "/config/campaigns/thesis_follow_rd.yaml");
  EXPECT_TRUE(rd.scenarios[0].planner.recover_distance_enabled);
}

TEST(CampaignFile, ErrorsAreOneLineNamingFileKeyAndWhatIsAllowed) {
  const std::string unknown = errorOf("name: x\nsuccess: followed\nseeds: 3\n");
  EXPECT_NE(unknown.find("bad.yaml: seeds: unknown key (allowed here: name,"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find('\n'), std::string::npos);

  const std::string scen_key = errorOf(
      "success: not_crashed\nscenario: config/scenarios/follow_linear_2ms.yaml\ncells:\n  - {name: c1, set: "
      "{target.sped_mps: 2}}\n");
  EXPECT_NE(scen_key.find("(cell c1)"), std::string::npos) << scen_key;
  EXPECT_NE(scen_key.find("target.sped_mps: unknown key (allowed here:"), std::string::npos) << scen_key;

  const std::string range = errorOf("success: not_crashed\naxes:\n  target.speed_mps: [2, 45]\n");
  EXPECT_NE(range.find("target.speed_mps: must be in [0, 20], got 45"), std::string::npos) << range;

  EXPECT_NE(errorOf("success: nope\n").find("success: must be one of {followed, caught, not_crashed, landed}"),
            std::string::npos);
  EXPECT_NE(errorOf("success: caught\nscenario: config/scenarios/follow_linear_2ms.yaml\n").find("'caught' needs"),
            std::string::npos);
  EXPECT_NE(errorOf("success: followed\nscenario: config/scenarios/catch_stationary.yaml\n").find("'followed' needs"),
            std::string::npos);
  EXPECT_NE(errorOf("scenario: config/scenarios/hover.yaml\n").find("success: missing key"), std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\nscenario: nowhere.yaml\n").find("scenario: scenario file not found"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\ncells: [{name: a}, {name: a}]\n").find("'a' is used twice"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\ncells: [{name: 'a b'}]\n").find("cells[0].name: must be"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\naxes:\n  carrier.start: [[0, 0, 10]]\n").find("give labels"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\ncells: [{name: a}]\nthesis: {b: 1/2}\n").find("thesis.b: no such cell"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\ncells: [{name: a}]\nplots: {recover_u: [zz*]}\n").find("matches no cell"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\nplots: {fig99: all}\n").find("plots.fig99: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\nseeds_per_cell: 0\n").find("seeds_per_cell: must be in [1,"),
            std::string::npos);
  EXPECT_NE(errorOf("a: [1,\n").find("bad.yaml: malformed YAML at line"), std::string::npos);
  EXPECT_NE(errorOf("success: not_crashed\n", {"target.nope=1"}).find("unknown key"), std::string::npos);
}

TEST(CampaignFile, PlotsListCellsByPatternAndDefaultToEveryCell) {
  const Campaign c = loadCampaignText(R"(
success: not_crashed
cells: [{name: recover}, {name: recover_distance}, {name: other}]
plots: {recover_u: [recover], altitude_modes: ["recover*"], image_heatmap: []}
)",
                                      "p.yaml", kSrc);
  EXPECT_EQ(c.info.plots.at("recover_u"), std::vector<std::string>{"recover"});
  EXPECT_EQ(c.info.plots.at("altitude_modes"), (std::vector<std::string>{"recover", "recover_distance"}));
  EXPECT_TRUE(c.info.plots.at("image_heatmap").empty());
  EXPECT_EQ(c.info.plots.at("successes").size(), 3u);
  EXPECT_EQ(c.info.plots.count("recover_distance"), 0u);
}

// --- seeds and shards ------------------------------------------------------------

TEST(CampaignSeeds, FlightSeedDerivesFromCampaignSeedCellAndIndex) {
  const Campaign c = tiny();
  const auto flights = campaignFlights(c.info);
  ASSERT_EQ(flights.size(), 6u);
  std::set<std::uint64_t> seeds;
  for (const auto& f : flights) {
    EXPECT_EQ(f.seed, deriveSeed(deriveSeed(11, static_cast<std::uint64_t>(f.cell)), static_cast<std::uint64_t>(f.index)));
    EXPECT_EQ(f.global, static_cast<std::uint64_t>(f.cell * 3 + f.index));
    seeds.insert(f.seed);
  }
  EXPECT_EQ(seeds.size(), 6u);
  CampaignInfo common = c.info;
  common.common_seeds = true;
  EXPECT_EQ(campaignFlightSeed(common, 0, 2), campaignFlightSeed(common, 1, 2));
  EXPECT_EQ(campaignFlightSeed(common, 1, 2), deriveSeed(11, 2));
}

TEST(CampaignSeeds, ACellsOwnSeedReplacesTheCampaignsForThatCellsFlightsOnly) {
  const std::string two = R"(
name: own
scenario: config/scenarios/follow_linear_2ms.yaml
seed: 11
seeds_per_cell: 3
success: followed
set: {scenario.duration_s: 2.0, detector: {kind: analytic}}
cells:
  - {name: a}
  - {name: b)";
  const Campaign plain = loadCampaignText(two + "}\n", "own.yaml", kSrc);
  const Campaign own = loadCampaignText(two + ", seed: 99}\n", "own.yaml", kSrc);
  const auto fp = campaignFlights(plain.info), fo = campaignFlights(own.info);
  ASSERT_EQ(fo.size(), 6u);
  for (std::size_t k = 0; k < fo.size(); ++k) {
    const std::uint64_t base = fo[k].cell == 1 ? 99 : 11;
    EXPECT_EQ(fo[k].seed, deriveSeed(deriveSeed(base, static_cast<std::uint64_t>(fo[k].cell)),
                                     static_cast<std::uint64_t>(fo[k].index)));
    if (fo[k].cell == 0) EXPECT_EQ(fo[k].seed, fp[k].seed);  // the other cell keeps its flights
    if (fo[k].cell == 1) EXPECT_NE(fo[k].seed, fp[k].seed);
  }
  CampaignInfo common = own.info;
  common.common_seeds = true;
  EXPECT_EQ(campaignFlightSeed(common, 1, 2), deriveSeed(99, 2));
  EXPECT_EQ(campaignFlightSeed(common, 0, 2), deriveSeed(11, 2));
  // The hash covers it (and a file without it hashes as before); campaign.json keeps it.
  EXPECT_NE(own.info.hash, plain.info.hash);
  EXPECT_EQ(plain.info.hash, loadCampaignText(two + "}\n", "own.yaml", kSrc).info.hash);
  const CampaignInfo back = campaignInfoFromJson(campaignInfoJson(own.info));
  ASSERT_EQ(back.cells.size(), 2u);
  EXPECT_FALSE(back.cells[0].seed.has_value());
  ASSERT_TRUE(back.cells[1].seed.has_value());
  EXPECT_EQ(*back.cells[1].seed, 99u);
  EXPECT_FALSE(campaignInfoJson(plain.info)["cells"][1].contains("seed"));
  EXPECT_NE(errorOf(two + ", seed: -3}\n").find("cells[1].seed"), std::string::npos) << errorOf(two + ", seed: -3}\n");
}

TEST(CampaignSeeds, ShardsPartitionTheFlights) {
  const Campaign c = tiny();
  std::vector<int> count(6, 0);
  for (int k = 1; k <= 4; ++k) {
    const Shard s = parseShard(std::to_string(k) + "/4");
    for (const auto& f : campaignFlights(c.info)) count[f.global] += s.contains(f.global);
  }
  for (int n : count) EXPECT_EQ(n, 1);
  for (const char* bad : {"0/2", "3/2", "1", "a/b", "1/0", "/2", "1/2x", ""}) {
    EXPECT_THROW(parseShard(bad), ConfigError) << bad;
  }
}

// --- statistics --------------------------------------------------------------------

TEST(Wilson, MatchesHandComputedIntervals) {
  // Wilson score interval, z = 1.959964: all-success lower bound n / (n + z^2),
  // all-failure upper bound z^2 / (n + z^2); the rest from the closed form.
  const Interval all = wilsonInterval(15, 15);
  EXPECT_NEAR(all.lo, 0.796117, 1e-6);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  const Interval none = wilsonInterval(0, 15);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.203883, 1e-6);
  const Interval ten = wilsonInterval(10, 15);
  EXPECT_NEAR(ten.lo, 0.417135, 1e-6);
  EXPECT_NEAR(ten.hi, 0.848237, 1e-6);
  const Interval two = wilsonInterval(2, 15);
  EXPECT_NEAR(two.lo, 0.037361, 1e-6);
  EXPECT_NEAR(two.hi, 0.378820, 1e-6);
  const Interval half = wilsonInterval(1, 2);
  EXPECT_NEAR(half.lo, 0.094531, 1e-6);
  EXPECT_NEAR(half.hi, 0.905469, 1e-6);
  const Interval empty = wilsonInterval(0, 0);
  EXPECT_DOUBLE_EQ(empty.lo, 0.0);
  EXPECT_DOUBLE_EQ(empty.hi, 1.0);
}

TEST(CampaignResults, SuccessCriteriaFollowTheExperiment) {
  EXPECT_TRUE(flightSucceeded(SuccessCriterion::kFollowed, Outcome::kFollowed));
  EXPECT_FALSE(flightSucceeded(SuccessCriterion::kFollowed, Outcome::kLost));
  EXPECT_TRUE(flightSucceeded(SuccessCriterion::kCaught, Outcome::kCaught));
  EXPECT_FALSE(flightSucceeded(SuccessCriterion::kCaught, Outcome::kTimeout));
  EXPECT_TRUE(flightSucceeded(SuccessCriterion::kNotCrashed, Outcome::kLost));
  EXPECT_TRUE(flightSucceeded(SuccessCriterion::kNotCrashed, Outcome::kCaught));
  EXPECT_FALSE(flightSucceeded(SuccessCriterion::kNotCrashed, Outcome::kCrashed));
  EXPECT_FALSE(flightSucceeded(SuccessCriterion::kNotCrashed, Outcome::kDiverged));
  for (auto c : {SuccessCriterion::kFollowed, SuccessCriterion::kCaught, SuccessCriterion::kNotCrashed}) {
    EXPECT_FALSE(flightSucceeded(c, Outcome::kError)) << successName(c);
  }
}

TEST(CampaignResults, AnErrorRowHasNoMetricsAndItsMessageOnOneLineInTheLastColumn) {
  const Campaign c = tiny();
  const auto flights = campaignFlights(c.info);
  const auto header = resultsHeader(c.info);
  EXPECT_EQ(header.back(), "error");
  const auto row = errorRow(c.info, flights[4], "MuJoCo error: Stack overflow\nat step 7", 0.25);
  ASSERT_EQ(row.size(), header.size());
  std::map<std::string, std::string> v;
  for (std::size_t i = 0; i < header.size(); ++i) v[header[i]] = row[i];
  EXPECT_EQ(v["cell"], "random");
  EXPECT_EQ(v["index"], "1");
  EXPECT_EQ(v["seed"], std::to_string(flights[4].seed));
  EXPECT_EQ(v["target.path"], "random");
  EXPECT_EQ(v["outcome"], "error");
  EXPECT_EQ(v["success"], "0");
  for (const char* k : {"sim_time_s", "time_to_catch_s", "time_in_mode_s.approach", "mean_distance_m", "min_clearance_m",
                        "tracking_rms_vs_active_plan_m", "plan_error_1s_m"}) {
    EXPECT_EQ(v[k], "nan") << k;
  }
  EXPECT_EQ(v["wall_time_s"], "0.25");
  EXPECT_EQ(v["error"], "MuJoCo error: Stack overflow at step 7");
}

TEST(CampaignResults, ErrorRowsAreListedUnderOutcomesButLeftOutOfTheRates) {
  const Campaign c = tiny();
  const auto flights = campaignFlights(c.info);
  CsvTable t;
  t.header = resultsHeader(c.info);
  FlightMetrics followed;
  followed.outcome = Outcome::kFollowed;
  FlightMetrics lost;
  lost.outcome = Outcome::kLost;
  t.rows.push_back(resultsRow(c.info, flights[0], followed));
  t.rows.push_back(resultsRow(c.info, flights[1], lost));
  t.rows.push_back(errorRow(c.info, flights[2], "worker killed by signal 11 (Segmentation fault)", 1.0));
  const auto st = cellStats(c.info, t);
  EXPECT_EQ(st[0].n, 2u);
  EXPECT_EQ(st[0].successes, 1u);
  EXPECT_EQ(st[0].errors, 1u);
  EXPECT_DOUBLE_EQ(st[0].ci.lo, wilsonInterval(1, 2).lo);
  const std::vector<std::pair<std::string, int>> outcomes = {{"error", 1}, {"followed", 1}, {"lost", 1}};
  EXPECT_EQ(st[0].outcomes, outcomes);
  const std::string md = summaryMarkdown(c.info, nlohmann::json::array(), t, 6);
  EXPECT_NE(md.find("Flights recorded: 3 of 6."), std::string::npos) << md;
  EXPECT_NE(md.find("1 flight ended in error"), std::string::npos) << md;
  EXPECT_NE(md.find("| linear | linear | followed | 2 | 1 | 50 % |"), std::string::npos) << md;
}

TEST(CampaignResults, OfFeasibleCountsTheSuccessesOfFlightsTheBoundCallsFeasibleOnly) {
  const Campaign c = tiny();  // success = followed
  const auto flights = campaignFlights(c.info);
  CsvTable t;
  t.header = resultsHeader(c.info);
  auto metrics = [](Outcome o, int feasibility) {  // -1: unknown, 0: infeasible, 1: feasible
    FlightMetrics m;
    m.outcome = o;
    m.feasibility_known = feasibility >= 0;
    m.feasible = feasibility == 1;
    m.earliest_feasible_s = feasibility == 1 ? 1.5 : kNaN;
    return m;
  };
  t.rows.push_back(resultsRow(c.info, flights[0], metrics(Outcome::kFollowed, 1)));  // success, feasible
  t.rows.push_back(resultsRow(c.info, flights[1], metrics(Outcome::kLost, 1)));      // failure, feasible
  t.rows.push_back(resultsRow(c.info, flights[2], metrics(Outcome::kLost, 0)));      // failure, infeasible
  t.rows.push_back(resultsRow(c.info, flights[3], metrics(Outcome::kFollowed, -1))); // success, no bound
  const auto st = cellStats(c.info, t);
  EXPECT_EQ(st[0].n, 3u);
  EXPECT_EQ(st[0].feasible, 2u);
  EXPECT_EQ(st[0].successes_feasible, 1u);
  EXPECT_TRUE(st[0].has_feasibility);
  EXPECT_FALSE(st[1].has_feasibility) << "a cell whose flights have no bound";
  EXPECT_EQ(st[1].successes, 1u);
  const std::string md = summaryMarkdown(c.info, nlohmann::json::array(), t, 6);
  EXPECT_NE(md.find("| linear | linear | followed | 3 | 1 | 33 % | [6, 79] % | 1/2 |"), std::string::npos) << md;
}

TEST(CampaignResults, ResultsWrittenBeforeTheErrorColumnGetAnEmptyOne) {
  const Campaign c = tiny();
  CsvTable t;
  t.header = resultsHeader(c.info);
  t.header.pop_back();
  FlightMetrics m;
  auto row = resultsRow(c.info, campaignFlights(c.info)[0], m);
  row.pop_back();
  t.rows.push_back(row);
  EXPECT_TRUE(upgradeResultsTable(c.info, t));
  EXPECT_EQ(t.header, resultsHeader(c.info));
  ASSERT_EQ(t.rows[0].size(), t.header.size());
  EXPECT_EQ(t.rows[0].back(), "");
  EXPECT_FALSE(upgradeResultsTable(c.info, t));  // already current
}

TEST(CampaignResults, CsvQuotingRoundTripsAndATruncatedLastLineIsDropped) {
  const fs::path p = fs::temp_directory_path() / ("rmpcatch_csv_roundtrip_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(p);
    out << csvLine({"a", "b", "c"}) << csvLine({"[0, 0, 10]", "say \"hi\"", ""}) << "x,y";
  }
  const CsvTable t = readCsv(p.string());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][0], "[0, 0, 10]");
  EXPECT_EQ(t.rows[0][1], "say \"hi\"");
  EXPECT_EQ(t.rows[0][2], "");
  EXPECT_TRUE(t.truncated);
  EXPECT_EQ(t.complete_bytes, fs::file_size(p) - 3);
  {
    std::ofstream out(p);
    out << "a,b\n1,2,3\n4,5\n";
  }
  EXPECT_THROW(readCsv(p.string()), std::runtime_error);  // a malformed complete row is not silently dropped
  fs::remove(p);
}

// --- running -----------------------------------------------------------------------

TEST_F(CampaignRun, SmokeResultsDoNotDependOnJobs) {
  const Campaign c = loadCampaign(kSrc + "/config/campaigns/smoke.yaml");
  const auto r1 = runCampaign(c, opts("j1", 1));
  const auto r2 = runCampaign(c, opts("j2", 2));
  EXPECT_EQ(r1.progress.done, 4u);
  EXPECT_EQ(r2.progress.done, 4u);
  EXPECT_EQ(r1.progress.failed, 0u) << r1.first_error;
  const auto a = comparableRows(root_ / "j1");
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, comparableRows(root_ / "j2"));
  const auto s = sortedSeries(root_ / "j1");
  EXPECT_EQ(s.size(), 4u * 40u);  // 10 Hz x 4 s per flight
  EXPECT_EQ(s, sortedSeries(root_ / "j2"));
  // Every flight counted in the summary.
  const std::string summary = read(root_ / "j1" / kSummaryFile);
  EXPECT_NE(summary.find("Flights recorded: 4 of 4."), std::string::npos) << summary;
  EXPECT_NE(summary.find("| linear | linear | followed | 2 |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("15/15"), std::string::npos);
}

// A campaign cell from the pad (config/scenarios/engagement_pad.yaml, 60 m,
// ~45 s simulated): success `landed`, and the engagement columns filled.
TEST_F(CampaignRun, APadCellFliesToLandedAndFillsTheEngagementColumns) {
  const Campaign c = loadCampaignText(R"(
scenario: config/scenarios/engagement_pad.yaml
seed: 7
seeds_per_cell: 1
success: landed
cells:
  - {name: pad, set: {camera.gimbal.enabled: true}}
)",
                                      "pad.yaml", kSrc);
  const auto r = runCampaign(c, opts("pad", 1));
  EXPECT_EQ(r.progress.failed, 0u) << r.first_error;
  const CsvTable t = readCsv((root_ / "pad" / kResultsFile).string());
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& row = t.rows[0];
  auto col = [&](const char* k) { return row[static_cast<std::size_t>(t.column(k))]; };
  EXPECT_EQ(col("outcome"), "landed");
  EXPECT_EQ(col("success"), "1");
  EXPECT_EQ(col("engagement_phase"), "landed");
  const double td = std::stod(col("touchdown_speed_mps"));
  EXPECT_GT(td, 0.0);
  EXPECT_LT(td, 1.0);
  EXPECT_GT(std::stod(col("capture_s")), std::stod(col("handover_s")));
  EXPECT_GT(std::stod(col("time_to_land_s")), 0.0);
  EXPECT_GT(std::stod(col("max_speed_mps")), 2.0);
  EXPECT_LT(std::stod(col("max_speed_mps")), std::stod(col("top_speed_mps")) + 1.0);
  EXPECT_EQ(col("cue_target_at_handover"), "1");
  EXPECT_GT(std::stod(col("net_retention_s")), 1.0);
}

TEST_F(CampaignRun, ResumeAfterInterruptionFliesEachMissingFlightExactlyOnce) {
  const Campaign c = tiny();
  runCampaign(c, opts("ref", 2));

  // Interrupted after 2 flights, then a flight killed half-way through writing:
  // its series lines are there, its result row is cut off.
  CampaignRunOptions o = opts("run", 1);
  o.stop_after = 2;
  const auto first = runCampaign(c, o);
  EXPECT_EQ(first.progress.done, 2u);
  const fs::path res = root_ / "run" / kResultsFile;
  const fs::path ser = root_ / "run" / kSeriesFile;
  EXPECT_EQ(readCsv(res.string()).rows.size(), 2u);
  {
    std::ofstream(ser, std::ios::app) << "random,2,0,follow,1,2,3,4,5,6,7\nrandom,2,0.1,foll";
    std::ofstream(res, std::ios::app) << "random,2,1234,random,follo";
  }
  ASSERT_TRUE(readCsv(res.string()).truncated);

  CampaignRunOptions again = opts("run", 2);
  EXPECT_THROW(runCampaign(c, again), std::runtime_error);  // never overwrites without --resume
  again.resume = true;
  const auto second = runCampaign(c, again);
  EXPECT_EQ(second.progress.already_done, 2u);
  EXPECT_EQ(second.progress.done, 4u);

  const CsvTable t = readCsv(res.string());
  EXPECT_FALSE(t.truncated);
  std::set<std::pair<std::string, std::string>> keys;
  for (const auto& r : t.rows) keys.insert({r[0], r[1]});
  EXPECT_EQ(keys.size(), 6u);
  EXPECT_EQ(t.rows.size(), 6u);
  EXPECT_EQ(comparableRows(root_ / "run"), comparableRows(root_ / "ref"));
  EXPECT_EQ(sortedSeries(root_ / "run"), sortedSeries(root_ / "ref"));

  // A third resume has nothing left to fly.
  const auto third = runCampaign(c, again);
  EXPECT_EQ(third.progress.done, 0u);
  EXPECT_EQ(third.progress.already_done, 6u);
  // Both runs are recorded in campaign.json.
  const auto doc = readJsonFile((root_ / "run" / kCampaignFile).string());
  EXPECT_EQ(doc.at("runs").size(), 3u);
  // What is not part of the hash (description, plots) comes from the campaign
  // as it is at the resume; the flights stay.
  Campaign retold = tiny();
  retold.info.description = "told again";
  retold.info.plots["distance"] = {};
  ASSERT_EQ(retold.info.hash, c.info.hash);
  EXPECT_EQ(runCampaign(retold, again).progress.done, 0u);
  const auto doc2 = readJsonFile((root_ / "run" / kCampaignFile).string());
  EXPECT_EQ(doc2.at("campaign").at("description"), "told again");
  EXPECT_TRUE(doc2.at("campaign").at("plots").at("distance").empty());
  EXPECT_EQ(doc2.at("runs").size(), 4u);
  EXPECT_EQ(comparableRows(root_ / "run"), comparableRows(root_ / "ref"));
}

TEST_F(CampaignRun, ResumeFliesErrorRowsAgainAndUpgradesAnOlderResultsFile) {
  const Campaign c = tiny();
  runCampaign(c, opts("ref", 2));
  runCampaign(c, opts("run", 2));
  // Two flights recorded as errors, in a results.csv of the format before the
  // error column (as an older build wrote it).
  const fs::path res = root_ / "run" / kResultsFile;
  CsvTable t = readCsv(res.string());
  const auto flights = campaignFlights(c.info);
  std::string text;
  {
    auto h = t.header;
    h.pop_back();
    text = csvLine(h);
  }
  for (auto r : t.rows) {
    if ((r[0] == "linear" && r[1] == "1") || (r[0] == "random" && r[1] == "2")) {
      const int cell = c.info.cellIndex(r[0]);
      r = errorRow(c.info, flights[static_cast<std::size_t>(3 * cell + std::stoi(r[1]))], "test error", 0.0);
    }
    r.pop_back();
    text += csvLine(r);
  }
  std::ofstream(res, std::ios::trunc) << text;

  CampaignRunOptions again = opts("run", 2);
  again.resume = true;
  const auto r = runCampaign(c, again);
  EXPECT_EQ(r.retried, 2u);
  EXPECT_EQ(r.progress.already_done, 4u);
  EXPECT_EQ(r.progress.done, 2u);
  EXPECT_EQ(r.progress.failed, 0u) << r.first_error;
  EXPECT_EQ(readCsv(res.string()).header, resultsHeader(c.info));
  EXPECT_EQ(comparableRows(root_ / "run"), comparableRows(root_ / "ref"));
  EXPECT_EQ(sortedSeries(root_ / "run"), sortedSeries(root_ / "ref"));
}

TEST_F(CampaignRun, ResumeRefusesAFolderOfAnotherCampaign) {
  const Campaign c = tiny();
  CampaignRunOptions o = opts("x", 1);
  o.stop_after = 1;
  runCampaign(c, o);
  CampaignRunOptions r = opts("x", 1);
  r.resume = true;
  try {
    runCampaign(tiny({"target.speed_mps=3"}), r);
    FAIL() << "resumed another campaign";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("refusing to resume"), std::string::npos) << e.what();
  }
  r.shard = parseShard("1/2");
  EXPECT_THROW(runCampaign(c, r), std::runtime_error);  // written as 1/1
}

TEST_F(CampaignRun, ShardsMergeIntoTheUnshardedResult) {
  const Campaign c = tiny();
  runCampaign(c, opts("all", 2));
  CampaignRunOptions s1 = opts("s1", 1), s2 = opts("s2", 1);
  s1.shard = parseShard("1/2");
  s2.shard = parseShard("2/2");
  EXPECT_EQ(runCampaign(c, s1).progress.done, 3u);
  EXPECT_EQ(runCampaign(c, s2).progress.done, 3u);
  EXPECT_NE(read(root_ / "s1" / kSummaryFile).find("Flights recorded: 3 of 3 (this shard"), std::string::npos);

  const MergeReport m = mergeCampaignDirs((root_ / "merged").string(), {(root_ / "s2").string(), (root_ / "s1").string()});
  EXPECT_EQ(m.rows, 6u);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(comparableRows(root_ / "merged"), comparableRows(root_ / "all"));
  EXPECT_EQ(sortedSeries(root_ / "merged"), sortedSeries(root_ / "all"));
  EXPECT_NE(read(root_ / "merged" / kSummaryFile).find("Flights recorded: 6 of 6."), std::string::npos);

  // Duplicates, other campaigns and an existing output are refused; gaps are reported.
  EXPECT_THROW(mergeCampaignDirs((root_ / "dup").string(), {(root_ / "s1").string(), (root_ / "s1").string()}),
               std::runtime_error);
  EXPECT_THROW(mergeCampaignDirs((root_ / "merged").string(), {(root_ / "s1").string()}), std::runtime_error);
  CampaignRunOptions other = opts("other", 1);
  runCampaign(tiny({"target.speed_mps=3"}), other);
  EXPECT_THROW(mergeCampaignDirs((root_ / "mix").string(), {(root_ / "s1").string(), (root_ / "other").string()}),
               std::runtime_error);
  const MergeReport half = mergeCampaignDirs((root_ / "half").string(), {(root_ / "s1").string()});
  EXPECT_EQ(half.rows, 3u);
  EXPECT_EQ(half.missing.size(), 3u);
  // A merged folder with gaps can be completed with --resume.
  CampaignRunOptions fill = opts("half", 2);
  fill.resume = true;
  EXPECT_EQ(runCampaign(c, fill).progress.done, 3u);
  EXPECT_EQ(comparableRows(root_ / "half"), comparableRows(root_ / "all"));
}

TEST_F(CampaignRun, ReportPutsTheThesisFigureBesideOurs) {
  const Campaign c = tiny();
  runCampaign(c, opts("r", 2));
  const std::string md = resultsReport({(root_ / "r").string()}, (root_ / "RESULTS.md").string(), "rmpcatch report r", "");
  EXPECT_NE(md.find("Generated by `rmpcatch report r`"), std::string::npos);
  EXPECT_NE(md.find("## tiny"), std::string::npos);
  const auto st = cellStats(c.info, readCsv((root_ / "r" / kResultsFile).string()));
  const std::string row = "| linear | followed | 15/15 | " + std::to_string(st[0].successes) + "/3 |";
  EXPECT_NE(md.find(row), std::string::npos) << md;
}

TEST(Campaign, ADuplicateKeyInACampaignFileIsRefusedNotFirstWins) {
  EXPECT_EQ(errorOf("name: a\nseed: 1\nname: b\n"), "bad.yaml: line 3: name: duplicate key (first at line 1)");
  EXPECT_EQ(errorOf(kTiny + "---\nname: other\n"), "bad.yaml: line 14: a second YAML document ('---') is not allowed");
}

TEST(CampaignFile, EveryShippedCampaignLoadsUnderTheLoadersLimitsAndRules) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/config/campaigns")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Campaign c = loadCampaign(e.path().string());
    EXPECT_GT(c.info.flightCount(), 0u);
    ++n;
  }
  EXPECT_GE(n, 17);
}

// The commit recorded in campaign.json and summary.md: HEAD's hash, "-dirty"
// for a changed tracked file (staged or not), untracked files do not count, a
// folder outside any work tree falls through to the next, then "unknown".
TEST_F(CampaignRun, GitCommitIsHeadAndDirtyOnlyForChangedTrackedFiles) {
  const fs::path repo = root_ / "repo", plain = root_ / "plain";
  fs::create_directories(repo);
  fs::create_directories(plain);
  const std::string git = "git -C '" + repo.string() + "' -c user.name=t -c user.email=t@t ";
  EXPECT_EQ(gitCommitIn({repo.string()}), "unknown");  // not yet a work tree
  ASSERT_EQ(std::system((git + "init -q").c_str()), 0);
  EXPECT_EQ(gitCommitIn({repo.string()}), "unknown");  // no commit yet
  std::ofstream(repo / "a.txt") << "one\n";
  ASSERT_EQ(std::system((git + "add a.txt && " + git + "commit -qm one").c_str()), 0);
  std::string head;
  {
    FILE* p = ::popen((git + "rev-parse HEAD").c_str(), "r");
    char buf[64] = "";
    ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
    ::pclose(p);
    head = std::string(buf, 40);
  }
  EXPECT_EQ(gitCommitIn({repo.string()}), head);
  EXPECT_EQ(gitCommitIn({plain.string(), repo.string()}), head);
  std::ofstream(repo / "new.txt") << "untracked\n";
  EXPECT_EQ(gitCommitIn({repo.string()}), head);
  std::ofstream(repo / "a.txt") << "two\n";
  EXPECT_EQ(gitCommitIn({repo.string()}), head + "-dirty");
  ASSERT_EQ(std::system((git + "add a.txt").c_str()), 0);
  EXPECT_EQ(gitCommitIn({repo.string()}), head + "-dirty");  // staged
  EXPECT_EQ(gitCommitIn({plain.string()}), "unknown");
}
