// Isolated failures through the real binary: a MuJoCo error or a crashed worker
// costs one flight, recorded as an `error` row with its message; the other
// flights fly on; the exit code is 1; --resume flies the error rows again.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "app/cli_run.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "sim/small_stack_scene.hpp"

namespace fs = std::filesystem;
using rmpcatch::campaign::CsvTable;

namespace {

using cli_test::CliRun;
CliRun cli(const std::string& args) { return cli_test::runCli(args); }

/// `rmpcatch ARGS` with RMPCATCH_FAULT_INJECT set to `faults`.
CliRun cliWithFaults(const std::string& faults, const std::string& args) {
  ::setenv("RMPCATCH_FAULT_INJECT", faults.c_str(), 1);
  const CliRun r = cli(args);
  ::unsetenv("RMPCATCH_FAULT_INJECT");
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// results.csv as "cell#index" → column → value.
std::map<std::string, std::map<std::string, std::string>> results(const fs::path& dir, std::size_t* row_count = nullptr) {
  const CsvTable t = rmpcatch::campaign::readCsv((dir / "results.csv").string());
  if (row_count) *row_count = t.rows.size();
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& r : t.rows) {
    auto& m = out[r[0] + "#" + r[1]];
    for (std::size_t i = 0; i < t.header.size(); ++i) m[t.header[i]] = r[i];
  }
  return out;
}

/// The values that must not depend on how or when a flight was flown.
std::map<std::string, std::string> comparable(std::map<std::string, std::string> row) {
  row.erase("wall_time_s");
  return row;
}

class CampaignErrorsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rmpcatch_errors_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = test_util::writeSmallStackScene(dir_ / "models");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string out(const std::string& sub) const { return (dir_ / sub).string(); }
  fs::path dir_;
  std::string scene_;
};

const std::string kFollow = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/follow_linear_2ms.yaml";

}  // namespace

TEST_F(CampaignErrorsCli, MujocoErrorInOneCellIsRecordedAsErrorRowsAndResumeFliesThemAgain) {
  // Cell "overflow": motors off at 0.5 s on the small-stack scene, so the
  // first ground contact overflows MuJoCo's stack.
  const std::string file = write("c.yaml", R"(
name: errors_test
scenario: )" + kFollow + R"(
seed: 3
seeds_per_cell: 2
success: followed
set: {scenario.duration_s: 2.0, detector.kind: analytic}
cells:
  - name: normal
  - name: overflow
    set: {scene.model_file: )" + scene_ + R"(, vehicle.motors_off_at_s: 0.5, scenario.duration_s: 4.0}
)");
  const CliRun r = cli("campaign " + file + " --out " + out("run") + " --jobs 2 --no-plots");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("2 flights ended in error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MuJoCo error: Stack overflow"), std::string::npos) << r.out;
  std::size_t n = 0;
  const auto first = results(out("run"), &n);
  ASSERT_EQ(n, 4u);
  for (const char* k : {"overflow#0", "overflow#1"}) {
    const auto& row = first.at(k);
    EXPECT_EQ(row.at("outcome"), "error") << k;
    EXPECT_EQ(row.at("success"), "0") << k;
    EXPECT_EQ(row.at("sim_time_s"), "nan") << k;
    EXPECT_NE(row.at("error").find("MuJoCo error: Stack overflow"), std::string::npos) << k << ": " << row.at("error");
  }
  for (const char* k : {"normal#0", "normal#1"}) {
    EXPECT_EQ(first.at(k).at("outcome"), "followed") << k;
    EXPECT_EQ(first.at(k).at("error"), "") << k;
  }
  const std::string summary = read(dir_ / "run" / "summary.md");
  EXPECT_NE(summary.find("2 flights ended in error"), std::string::npos) << summary;
  EXPECT_NE(summary.find(" | followed | 2 | 2 | 100 % | ["), std::string::npos) << summary;  // normal
  EXPECT_NE(summary.find(" | followed | 0 | 0 | – | – | – | – | error 2 |"), std::string::npos) << summary;  // overflow

  // --resume flies exactly the error rows again (they fail again): no row twice,
  // the normal rows untouched.
  const CliRun again = cli("campaign " + file + " --out " + out("run") + " --resume --jobs 2 --no-plots");
  EXPECT_EQ(again.code, 1) << again.out;
  EXPECT_NE(again.out.find("2 flights flown this run, 2 of them flown again after an error (2 were already recorded)"),
            std::string::npos)
      << again.out;
  const auto second = results(out("run"), &n);
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(second.at("normal#0"), first.at("normal#0"));  // wall time too: not flown again
  EXPECT_EQ(second.at("normal#1"), first.at("normal#1"));
  EXPECT_EQ(comparable(second.at("overflow#0")), comparable(first.at("overflow#0")));
  EXPECT_EQ(comparable(second.at("overflow#1")), comparable(first.at("overflow#1")));
}

TEST_F(CampaignErrorsCli, CrashedWorkersCostOneFlightEachAndResumeCompletesTheCampaign) {
  const std::string file = write("c.yaml", R"(
name: crash_test
scenario: )" + kFollow + R"(
seed: 5
seeds_per_cell: 3
success: followed
set: {scenario.duration_s: 2.0, detector.kind: analytic}
axes:
  target.path: [linear, random]
)");
  ASSERT_EQ(cli("campaign " + file + " --out " + out("ref") + " --jobs 2 --no-plots -q").code, 0);
  const auto ref = results(out("ref"));
  ASSERT_EQ(ref.size(), 6u);

  const CliRun r = cliWithFaults("linear#1:segv,random#0:abort,random#2:exit",
                                      "campaign " + file + " --out " + out("run") + " --jobs 2 --no-plots");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("3 flights ended in error"), std::string::npos) << r.out;
  std::size_t n = 0;
  const auto crashed = results(out("run"), &n);
  ASSERT_EQ(n, 6u);
  EXPECT_EQ(crashed.at("linear#1").at("outcome"), "error");
  EXPECT_EQ(crashed.at("linear#1").at("error"), "worker killed by signal 11 (Segmentation fault)");
  EXPECT_EQ(crashed.at("random#0").at("error"), "worker killed by signal 6 (Aborted)");
  EXPECT_EQ(crashed.at("random#2").at("error"), "worker exited with code 3");
  for (const char* k : {"linear#0", "linear#2", "random#1"}) {
    EXPECT_EQ(comparable(crashed.at(k)), comparable(ref.at(k))) << k;  // replacement workers fly on unchanged
  }

  const CliRun resumed = cli("campaign " + file + " --out " + out("run") + " --resume --jobs 2 --no-plots");
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("3 flights flown this run, 3 of them flown again after an error"), std::string::npos)
      << resumed.out;
  const auto done = results(out("run"), &n);
  EXPECT_EQ(n, 6u);
  for (const auto& [k, row] : ref) EXPECT_EQ(comparable(done.at(k)), comparable(row)) << k;
  EXPECT_NE(read(dir_ / "run" / "summary.md").find("Flights recorded: 6 of 6."), std::string::npos);
}

TEST_F(CampaignErrorsCli, MalformedFaultInjectionIsBadInput) {
  const std::string file = write("c.yaml", "name: x\nscenario: " + kFollow + "\nsuccess: followed\n");
  const CliRun r = cliWithFaults("nocell#0:segv", "campaign " + file + " --out " + out("o") + " -q --no-plots");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("RMPCATCH_FAULT_INJECT: 'nocell#0:segv': no such cell"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out("o")));
}
