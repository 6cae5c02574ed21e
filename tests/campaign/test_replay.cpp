// The replay of a campaign flight (campaign/replay.hpp): flown again from the
// campaign's record (its file and --set), it must reproduce its results.csv
// row bit for bit; a row it does not reproduce is one line and no folder; the
// report's selection of flights to fly again; the command words round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/html_report.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/campaign/replay.hpp"
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;
using namespace rmpcatch;
using namespace rmpcatch::campaign;

namespace {

const std::string kSrc = RMPCATCH_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rmpcatch_replay_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  /// The smoke campaign with a --set (2 s flights) into root_/NAME, recorded
  /// as the launcher records it, so that the replay must read the --set back.
  fs::path flySmoke(const std::string& name) {
    const std::vector<std::string> sets = {"scenario.duration_s=2.0", "target.speed_mps=2.5"};
    const Campaign c = loadCampaign(kSrc + "/config/campaigns/smoke.yaml", sets);
    CampaignRunOptions o;
    o.out_dir = (root_ / name).string();
    o.jobs = 1;
    o.plots = false;
    o.html = false;
    o.quiet = true;
    CampaignRequest req;
    req.file = kSrc + "/config/campaigns/smoke.yaml";
    req.out = o.out_dir;
    req.sets = sets;
    o.command = campaignCommandLine(req);
    const auto r = runCampaign(c, o);
    EXPECT_EQ(r.progress.done, 4u);
    return root_ / name;
  }
  fs::path root_;
};

}  // namespace

TEST(ReplayWords, ShellWordsRoundTripThroughTheSplitter) {
  const std::vector<std::string> words = {"rmpcatch", "campaign", "a b.yaml", "--set", "x.y=[1, 2]", "it's",
                                          "--set", "k='q'", ""};
  std::string line;
  for (const auto& w : words) line += (line.empty() ? "" : " ") + shellWord(w);
  EXPECT_EQ(splitShellWords(line), words);
  EXPECT_EQ(splitShellWords("a \"b c\" d\\ e"), (std::vector<std::string>{"a", "b c", "d e"}));
}

TEST(ReplayWords, FlightIdsAreCellDotIndexAndAnythingElseIsOneLine) {
  EXPECT_EQ(parseFlightId("linear_2ms.3", "--flight"), std::make_pair(std::string("linear_2ms"), 3));
  EXPECT_EQ(parseFlightId("cam1280.linear.12", "--flight"), std::make_pair(std::string("cam1280.linear"), 12));
  for (const char* bad : {"linear", "linear.", ".3", "linear.x", "linear.-1", "linear.1234567890"}) {
    try {
      parseFlightId(bad, "--flight");
      ADD_FAILURE() << bad << " accepted";
    } catch (const config::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--flight"), std::string::npos) << m;
      EXPECT_NE(m.find("CELL.INDEX"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

TEST_F(Replay, AReflownFlightReproducesItsRowAndIsReusedTheSecondTime) {
  const fs::path dir = flySmoke("c");
  const ReplayResult r = replayCampaignFlight(dir.string(), "random.1");
  EXPECT_FALSE(r.reused);
  EXPECT_FALSE(r.hash_differs);  // the --set were read back from the recorded command
  EXPECT_GT(r.columns_compared, 50u);
  const fs::path out = dir / "replays" / "random.1";
  EXPECT_EQ(fs::path(r.dir), out);
  for (const char* f : {"summary.json", "log.csv", "replay.csv", kReplayRecordFile}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json rec = readJsonFile((out / kReplayRecordFile).string());
  EXPECT_EQ(rec.value("flight", ""), "random.1");
  EXPECT_TRUE(rec.value("row_reproduced", false));
  // Its summary is the row's flight: the same seed and the 2 s of the --set.
  const nlohmann::json s = readJsonFile((out / "summary.json").string());
  const CsvTable t = readCsv((dir / kResultsFile).string());
  for (const auto& row : t.rows) {
    if (row[0] == "random" && row[1] == "1") {
      EXPECT_EQ(std::to_string(s["seed"].get<std::uint64_t>()), row[2]);
    }
  }
  EXPECT_DOUBLE_EQ(s["config"]["scenario"]["duration_s"].get<double>(), 2.0);
  const auto again = replayCampaignFlight(dir.string(), "random.1");
  EXPECT_TRUE(again.reused);
  EXPECT_EQ(again.outcome, r.outcome);
  // Nothing staged or locked is left beside it.
  for (const auto& e : fs::directory_iterator(dir / "replays")) EXPECT_EQ(e.path().filename(), "random.1");
}

TEST_F(Replay, ARowTheFlightDoesNotReproduceIsOneLineAndNoFolder) {
  const fs::path dir = flySmoke("c");
  // Change one value of flight linear.0's row (as another code version would have written it).
  CsvTable t = readCsv((dir / kResultsFile).string());
  const int col = t.column("mean_distance_m");
  ASSERT_GE(col, 0);
  std::string text = csvLine(t.header);
  for (auto& row : t.rows) {
    if (row[0] == "linear" && row[1] == "0") row[static_cast<std::size_t>(col)] = "1234.5";
    text += csvLine(row);
  }
  runner::writeFileAtomic((dir / kResultsFile).string(), text);
  try {
    replayCampaignFlight(dir.string(), "linear.0");
    ADD_FAILURE() << "a changed row was reproduced";
  } catch (const ReplayMismatch& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("linear.0"), std::string::npos) << m;
    EXPECT_NE(m.find("mean_distance_m recorded 1234.5"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(dir / "replays" / "linear.0"));
  for (const auto& e : fs::directory_iterator(dir / "replays")) ADD_FAILURE() << "left behind: " << e.path();
  // No such flight, no such cell, not a campaign: one line each.
  EXPECT_THROW(replayCampaignFlight(dir.string(), "linear.7"), config::ConfigError);
  EXPECT_THROW(replayCampaignFlight(dir.string(), "nocell.0"), config::ConfigError);
  EXPECT_THROW(replayCampaignFlight((root_ / "nothing").string(), "linear.0"), config::ConfigError);
}

TEST_F(Replay, TheReportFliesTheAskedFlightsAndLinksEveryReplayOfTheCampaign) {
  const fs::path dir = flySmoke("c");
  HtmlReportOptions o;
  o.replay_failures = 3;  // the smoke flights all follow: no failure to fly
  o.replay_successes = 1;
  const HtmlReport r = writeHtmlReport({dir.string()}, (root_ / "site").string(), o);
  EXPECT_TRUE(r.replay_errors.empty());
  EXPECT_EQ(r.reflown, 1u);
  EXPECT_EQ(r.replays, 1u);
  // One success, from the worst cell first (both 2/2: the first cell).
  EXPECT_TRUE(fs::exists(dir / "replays" / "linear.0" / "log.csv"));
  const std::string index = read(root_ / "site" / "data" / "index.js");
  EXPECT_NE(index.find("\"replays\":[\"linear.0\"]"), std::string::npos);
  EXPECT_NE(index.find("rmpcatch replay "), std::string::npos);
  const std::string page = read(root_ / "site" / "data" / "flights" / "c0" / "linear.0.js");
  EXPECT_NE(page.find("\"kind\":\"log\""), std::string::npos);
  EXPECT_NE(page.find("\"campaign_flight\""), std::string::npos);
  // Without re-flights the report reuses what is there and flies nothing.
  const HtmlReport again = writeHtmlReport({dir.string()}, (root_ / "site").string());
  EXPECT_EQ(again.reflown, 0u);
  EXPECT_EQ(again.replays, 1u);
}

// The report's default (no replay_failures given): the first failed flight
// (by index) of each failing cell, worst cell first, at most
// kDefaultReplayFailures; replay_failures = 0 flies none.
TEST_F(Replay, TheDefaultFliesTheFirstFailureOfEachFailingCellUpToTheCap) {
  // Six cells of catching flights too short to catch (1 s): every flight fails (outcome timeout).
  const fs::path file = root_ / "fail.yaml";
  std::ofstream(file) << "name: fail\nscenario: " << kSrc << "/config/scenarios/catch_stationary.yaml\n"
                      << "seed: 7\nseeds_per_cell: 2\nsuccess: caught\n"
                      << "set: {planner.profile: thesis, world.profile: thesis, scenario.duration_s: 1.0, "
                         "detector.kind: analytic, planner.switches.catching_enabled: true}\n"
                      << "axes:\n  target.path: [linear, random]\n  target.speed_mps: [1.0, 2.0, 3.0]\n";
  const Campaign c = loadCampaign(file.string());
  ASSERT_EQ(c.info.cells.size(), 6u);
  ASSERT_GT(6u, kDefaultReplayFailures);
  CampaignRunOptions o;
  o.out_dir = (root_ / "c").string();
  o.jobs = 2;
  o.plots = false;
  o.html = false;
  o.quiet = true;
  CampaignRequest req;
  req.file = file.string();
  req.out = o.out_dir;
  o.command = campaignCommandLine(req);
  const auto run = runCampaign(c, o);
  ASSERT_EQ(run.progress.done, 12u);
  ASSERT_EQ(run.progress.successes, 0u);

  HtmlReportOptions none;
  none.replay_failures = 0;
  const HtmlReport r0 = writeHtmlReport({o.out_dir}, (root_ / "site").string(), none);
  EXPECT_EQ(r0.reflown, 0u);
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "replays"));

  const HtmlReport r = writeHtmlReport({o.out_dir}, (root_ / "site").string());
  EXPECT_TRUE(r.replay_errors.empty()) << (r.replay_errors.empty() ? "" : r.replay_errors[0]);
  EXPECT_EQ(r.reflown, kDefaultReplayFailures);
  // All cells 0/2: worst first is the campaign's order; each cell's flight 0.
  std::vector<std::string> want, got;
  for (std::size_t i = 0; i < kDefaultReplayFailures; ++i) want.push_back(c.info.cells[i].name + ".0");
  for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "replays")) got.push_back(e.path().filename().string());
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  const std::string index = read(root_ / "site" / "data" / "index.js");
  EXPECT_NE(index.find("\"replay_failures_asked\":null"), std::string::npos);
  // The end report of a campaign flies the same by default.
  CampaignRunOptions again = o;
  again.resume = true;
  again.html = true;
  const auto second = runCampaign(c, again);
  EXPECT_EQ(second.html_reflown, 0u);  // all five there already: reused
  EXPECT_TRUE(second.html_written);
  EXPECT_TRUE(second.html_warning.empty()) << second.html_warning;
}
