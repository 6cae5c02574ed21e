// Pilots own their settings (their section pilot.<kind>, loaded by their own
// loader) and their modes (the results columns time_in_mode_s.<mode>).
#include <gtest/gtest.h>

#include "util/config_error.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/load_pilot.hpp"
#include "rmpcatch/config/scenario.hpp"

namespace fs = std::filesystem;
using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

namespace {

const auto& errorOf = test_util::configErrorOf;
const std::string kSrc = RMPCATCH_SOURCE_DIR;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string loadError(const std::string& yaml) {
  Config c = Config::defaults();
  c.overlayText(yaml, "my.yaml");
  return errorOf([&] { loadScenario(c); });
}

// A campaign of one seed a cell from config/scenarios/SCENARIO.yaml; `rest` is
// its set/axes block.
Campaign oneSeedEach(const std::string& scenario, const std::string& success, const std::string& rest) {
  return loadCampaignText("name: t\nscenario: config/scenarios/" + scenario + ".yaml\nseed: 5\nseeds_per_cell: 1\n"
                          "success: " + success + "\n" + rest,
                          "t.yaml", kSrc);
}

void flyInto(const Campaign& c, const fs::path& dir, bool resume = false) {
  CampaignRunOptions o;
  o.out_dir = dir.string();
  o.resume = resume;
  o.plots = false;
  o.quiet = true;
  runCampaign(c, o);
}

/// The message of what `f` throws, or "<no exception>".
std::string whatOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no exception>";
}

}  // namespace

TEST(PilotSettings, EachSectionsDefaultsAreThePilotsOwnWrittenAsAFileWouldBe) {
  const Config c = Config::defaults();
  const YAML::Node pursuit = c.tree()["pilot"]["pursuit"];
  std::string keys;
  for (auto it = pursuit.begin(); it != pursuit.end(); ++it) keys += it->first.as<std::string>() + "=" + it->second.Scalar() + " ";
  // The order and text config/sim.yaml had: the campaign hash is unchanged.
  EXPECT_EQ(keys, "standoff_m=5.0 catch_radius_m=0.5 gain_per_s2=1.5 damping_per_s=2.5 max_accel_mps2=6.0 "
                  "velocity_filter=0.2 ");
  EXPECT_EQ(c.tree()["pilot"]["pn"]["navigation_constant"].Scalar(), "3.0");
  EXPECT_EQ(c.root().child("pilot").child("pn").fileOf("standoff_m"), "<defaults>");
  EXPECT_EQ(c.root().child("pilot").fileOf("kind"), "config/sim.yaml");
}

TEST(PilotSettings, ABadValueNamesFileKeyAndAllowedRange) {
  EXPECT_EQ(loadError("pilot:\n  pursuit:\n    velocity_filter: 0\n"),
            "my.yaml: pilot.pursuit.velocity_filter: must be in (0, 1], got 0");
  EXPECT_EQ(loadError("pilot:\n  pn:\n    closing_speed_mps: 31\n"),
            "my.yaml: pilot.pn.closing_speed_mps: must be in (0, 30], got 31");
  EXPECT_EQ(loadError("pilot:\n  pn:\n    standoff_m: far\n"),
            "my.yaml: pilot.pn.standoff_m: must be a number in [0, 100], got 'far'");
}

TEST(PilotSettings, AnUnknownKeyOfASectionListsThePilotsKeys) {
  Config c = Config::defaults();
  const std::string e = errorOf([&] { c.overlaySet("pilot.pursuit.gain=2"); });
  EXPECT_EQ(e, "--set: pilot.pursuit.gain: unknown key (allowed here: standoff_m, catch_radius_m, gain_per_s2, "
               "damping_per_s, max_accel_mps2, velocity_filter)");
}

TEST(PilotSettings, EverySectionIsReadAndRecordedWhicheverPilotFlies) {
  const ScenarioParams s = loadScenario("", {"pilot.kind=hover", "pilot.pn.standoff_m=7"});
  EXPECT_EQ(s.pilot.settings.count("pursuit"), 1u);
  EXPECT_EQ(s.pilot.settings.count("pn"), 1u);
  EXPECT_EQ(s.pilot.settings.count("hover"), 0u);  // no section
  EXPECT_EQ(s.config.resolved()["pilot"]["pn"]["standoff_m"], 7.0);
}

TEST(PilotSettings, ASectionValueReachesItsPilot) {
  auto meanDistance = [](const std::string& standoff) {
    const ScenarioParams s =
        loadScenario(kSrc + "/config/scenarios/follow_linear_2ms.yaml",
                     {"pilot.kind=pursuit", "pilot.pursuit.standoff_m=" + standoff, "detector.kind=analytic",
                      "scenario.duration_s=6"});
    return runFlight(s).mean_distance_m;
  };
  const double near = meanDistance("2.0"), far = meanDistance("8.0");
  EXPECT_GT(far, near + 1.0) << "near " << near << " far " << far;
}

TEST(PilotSettings, ADefaultOutsideItsOwnRangeIsThePilotsBug) {
  flight::PilotEntry bad{"bad", nullptr, [](const flight::PilotSection& s) -> std::any {
                           return s.number("gain", 5.0, Range::closed(0.0, 1.0));
                         }};
  EXPECT_EQ(whatOf([&] { pilotSectionDefaults(bad); }), "pilot.bad.gain: the pilot's own default 5.0 is outside [0, 1]");
  flight::PilotEntry none{"none", nullptr, nullptr};
  EXPECT_TRUE(pilotSectionDefaults(none).IsNull());
}

TEST(PilotSettings, SettingsOfAnotherTypeAreRefused) {
  flight::FlightParams p;
  p.pilot.settings["pursuit"] = 3;
  EXPECT_THROW(flight::pilotSettings<double>(p, "pursuit"), std::invalid_argument);
  EXPECT_EQ(flight::pilotSettings<int>(p, "pursuit"), 3);
  EXPECT_EQ(flight::pilotSettings<double>(p, "pn"), 0.0);  // none: the type's defaults
}

// Every pilot that flies on the camera files its time under its own mode names:
// its own columns hold numbers, the other pilots' hold nan.
TEST(PilotModes, EachPilotFillsItsOwnModeColumnsAndNoOther) {
  const Campaign c = oneSeedEach("catch_stationary", "caught",
                                 "set: {scenario.duration_s: 3.0, detector.kind: analytic, planner.profile: thesis}\n"
                                 "axes:\n  pilot.kind: [rmp, interceptor, pn, pursuit]\n");
  const std::vector<std::vector<std::string>> own = {
      {"follow", "catch", "recover", "prevent_ground_crash", "recover_distance"},
      {"no_target", "approach", "final"},
      {"no_target", "standoff", "terminal"},
      {"no_target", "standoff", "climb"}};
  EXPECT_EQ(c.info.modes, (std::vector<std::string>{"follow", "catch", "recover", "prevent_ground_crash",
                                                    "recover_distance", "no_target", "approach", "final",
                                                    "standoff", "terminal", "climb"}));
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_pilot_modes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  flyInto(c, dir);
  const CsvTable t = readCsv((dir / kResultsFile).string());
  ASSERT_EQ(t.rows.size(), 4u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    double total = 0.0;
    for (const std::string& m : c.info.modes) {
      const int col = t.column(modeColumn(m));
      ASSERT_GE(col, 0) << modeColumn(m);
      const std::string& v = t.rows[i][static_cast<std::size_t>(col)];
      const bool mine = std::find(own[i].begin(), own[i].end(), m) != own[i].end();
      EXPECT_EQ(v == "nan", !mine) << t.rows[i][0] << " " << m << " = " << v;
      if (mine) total += std::stod(v);
    }
    EXPECT_GT(total, 0.0) << t.rows[i][0];
  }
  EXPECT_NE(readText(dir / kCampaignFile).find("\"modes\""), std::string::npos);
  EXPECT_EQ(readText(dir / kResultsFile).find("time_follow_s"), std::string::npos);
  fs::remove_all(dir);
}

// The interceptor's phases are its own in summary.json too (they were filed
// under the thesis's follow / catch / recover).
TEST(PilotModes, TheInterceptorsSummaryNamesItsPhases) {
  const ScenarioParams s = loadScenario(kSrc + "/config/scenarios/catch_stationary.yaml",
                                        {"pilot.kind=interceptor", "detector.kind=analytic", "scenario.duration_s=3"});
  const FlightMetrics m = runFlight(s);
  EXPECT_EQ(m.mode_names, (std::vector<std::string>{"no_target", "approach", "final"}));
  ASSERT_EQ(m.time_in_mode_s.size(), 3u);
  EXPECT_GT(m.time_in_mode_s[1], 0.0);  // approach
}

// A folder written before the pilots' own mode columns stays readable (its
// summary is written again), is never resumed nor merged with a folder of
// today's columns: one line says what to do.
TEST(PilotModes, ALegacyFolderIsReadButNotResumed) {
  const Campaign c = oneSeedEach("follow_linear_2ms", "followed",
                                 "set: {scenario.duration_s: 1.0, detector.kind: analytic, planner.profile: thesis}\n");
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_pilot_modes_legacy_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  flyInto(c, dir);
  const fs::path now_dir = dir.string() + "_now";
  fs::remove_all(now_dir);
  fs::copy(dir, now_dir);
  // Make it a folder of the earlier format: the five legacy columns, no "modes".
  std::string csv = readText(dir / kResultsFile);
  const std::string now = "time_in_mode_s.follow,time_in_mode_s.catch,time_in_mode_s.recover,"
                          "time_in_mode_s.prevent_ground_crash,time_in_mode_s.recover_distance";
  ASSERT_NE(csv.find(now), std::string::npos);
  csv.replace(csv.find(now), now.size(),
              "time_follow_s,time_catch_s,time_recover_s,time_prevent_ground_crash_s,time_recover_distance_s");
  std::ofstream(dir / kResultsFile) << csv;
  nlohmann::json doc = nlohmann::json::parse(readText(dir / kCampaignFile));
  doc["campaign"].erase("modes");
  std::ofstream(dir / kCampaignFile) << doc.dump(2);

  writeSummary(dir.string());
  EXPECT_NE(readText(dir / kSummaryFile).find("Flights recorded: 1 of 1"), std::string::npos);
  const std::string merge = whatOf([&] { mergeCampaignDirs(dir.string() + "_merged", {now_dir.string(), dir.string()}); });
  EXPECT_NE(merge.find("has another header (one folder has the mode columns of before the pilots' own, "
                       "time_follow_s ...: fly its shards again)"),
            std::string::npos)
      << merge;
  const std::string resume = whatOf([&] { flyInto(c, dir, true); });
  EXPECT_NE(resume.find("written before the pilots' own mode columns (time_follow_s ...; docs/METRICS.md): cannot "
                        "be resumed, fly the campaign into a new folder"),
            std::string::npos)
      << resume;
  for (const char* suffix : {"", "_now", "_merged"}) fs::remove_all(dir.string() + suffix);
}

// docs/PILOTS.md's worked example is the compiled file itself: each block
// marked "<!-- verbatim: PATH -->" must equal PATH.
TEST(PilotsDoc, QuotesThePursuitPilotFileVerbatim) {
  const std::string doc = readText(kSrc + "/docs/PILOTS.md");
  const std::string marker = "<!-- verbatim: ";
  int blocks = 0;
  for (std::size_t at = doc.find(marker); at != std::string::npos; at = doc.find(marker, at + 1)) {
    const std::size_t path_end = doc.find(" -->\n", at);
    ASSERT_NE(path_end, std::string::npos);
    const std::string path = doc.substr(at + marker.size(), path_end - at - marker.size());
    const std::string open = " -->\n```cpp\n";
    ASSERT_EQ(doc.compare(path_end, open.size(), open), 0) << path << ": the marker must precede a ```cpp block";
    const std::size_t begin = path_end + open.size();
    const std::size_t end = doc.find("\n```\n", begin);
    ASSERT_NE(end, std::string::npos) << path;
    const std::string quoted = doc.substr(begin, end + 1 - begin);
    EXPECT_EQ(quoted, readText(kSrc + "/" + path)) << "docs/PILOTS.md quotes " << path << " as it was, not as it is";
    ++blocks;
  }
  EXPECT_EQ(blocks, 1);
}
