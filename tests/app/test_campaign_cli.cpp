// `rmpcatch campaign / merge / report` through the real binary: exit codes, a
// campaign killed mid-way and resumed (no flight lost or flown twice), shards
// merged, the report and the plots.
#include <gtest/gtest.h>

#include "app/cli_run.hpp"
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

using cli_test::CliRun;
CliRun rmpcatch(const std::string& args) { return cli_test::runCli(args); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) v.push_back(l);
  return v;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream is(line);
  for (std::string x; std::getline(is, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

/// Data rows of results.csv without the wall_time_s column, sorted (this
/// campaign's values need no CSV quoting).
std::vector<std::string> rows(const fs::path& dir) {
  auto v = lines(read(dir / "results.csv"));
  if (v.empty()) return v;
  const auto header = fields(v.front());
  const auto wall = std::find(header.begin(), header.end(), "wall_time_s") - header.begin();
  v.erase(v.begin());
  for (auto& l : v) {
    auto f = fields(l);
    if (wall < static_cast<long>(f.size())) f.erase(f.begin() + wall);
    l.clear();
    for (const auto& x : f) l += x + ",";
  }
  std::sort(v.begin(), v.end());
  return v;
}

/// Processes whose command line mentions `needle` (a campaign's --out folder:
/// its forked workers have the parent's command line).
int processesMentioning(const std::string& needle) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = read(e.path() / "cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    n += cmd.find(needle) != std::string::npos;
  }
  return n;
}

// 2 cells x 5 seeds of 6 s follow flights (analytic detector): long enough to
// be killed in the middle.
const std::string kCampaign = std::string(R"(
name: cli_test
scenario: )") + RMPCATCH_SOURCE_DIR + R"(/config/scenarios/follow_linear_2ms.yaml
seed: 5
seeds_per_cell: 5
success: followed
set: {scenario.duration_s: 6.0, detector.kind: analytic}
axes:
  target.path: [linear, random]
thesis: {linear: "15/15"}
)";

class CampaignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rmpcatch_campaign_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = (dir_ / "c.yaml").string();
    std::ofstream(file_) << kCampaign;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string out(const std::string& sub) const { return (dir_ / sub).string(); }
  fs::path dir_;
  std::string file_;
};

}  // namespace

TEST_F(CampaignCli, BadCampaignKeyIsExitTwoWithOneLine) {
  std::ofstream(dir_ / "bad.yaml") << "name: x\nsuccess: followed\nsed: 3\n";
  const CliRun r = rmpcatch("campaign " + (dir_ / "bad.yaml").string() + " --out " + out("o"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("bad.yaml: sed: unknown key (allowed here:"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(fs::exists(out("o")));  // validated before anything is written
  const CliRun s = rmpcatch("campaign " + file_ + " --out " + out("o") + " --shard 3/2");
  EXPECT_EQ(s.code, 2) << s.out;
  const CliRun k = rmpcatch("campaign " + file_ + " --out " + out("o") + " --set target.nope=1");
  EXPECT_EQ(k.code, 2) << k.out;
  EXPECT_NE(k.out.find("target.nope: unknown key"), std::string::npos) << k.out;
}

TEST_F(CampaignCli, KilledCampaignResumesWithoutLosingOrRepeatingAFlight) {
  ASSERT_EQ(rmpcatch("campaign " + file_ + " --out " + out("ref") + " --jobs 2 --no-plots -q").code, 0);
  const auto ref = rows(out("ref"));
  ASSERT_EQ(ref.size(), 10u);

  // Fly with one job and kill -9 once three flights are recorded.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out("run");
    execl(RMPCATCH_EXE, RMPCATCH_EXE, "campaign", file_.c_str(), "--out", o.c_str(), "--jobs", "1", "--no-plots", "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  bool exited_early = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (lines(read(dir_ / "run" / "results.csv")).size() >= 4) break;  // header + 3 rows
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) {
      exited_early = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!exited_early) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  ASSERT_FALSE(exited_early) << "the campaign finished before it could be interrupted";
  // Its worker processes die with it (PR_SET_PDEATHSIG) instead of flying on.
  const std::string run_dir = out("run");
  for (int i = 0; i < 200 && processesMentioning(run_dir) > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(processesMentioning(run_dir), 0) << "a worker outlived its killed campaign";
  const auto partial = rows(out("run"));
  ASSERT_GE(partial.size(), 3u);
  ASSERT_LT(partial.size(), 10u);

  const CliRun again = rmpcatch("campaign " + file_ + " --out " + out("run") + " --no-plots -q");
  EXPECT_EQ(again.code, 1) << again.out;
  EXPECT_NE(again.out.find("pass --resume"), std::string::npos) << again.out;

  const CliRun resumed = rmpcatch("campaign " + file_ + " --out " + out("run") + " --resume --jobs 2 --no-plots");
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("were already recorded"), std::string::npos) << resumed.out;
  const auto done = rows(out("run"));
  EXPECT_EQ(done, ref);  // every flight once, identical to the uninterrupted run
  std::set<std::string> keys;
  for (const auto& l : done) keys.insert(l.substr(0, l.find(',', l.find(',') + 1)));
  EXPECT_EQ(keys.size(), 10u);
  const std::string summary = read(dir_ / "run" / "summary.md");
  EXPECT_NE(summary.find("Flights recorded: 10 of 10."), std::string::npos) << summary;
  EXPECT_NE(summary.find("--resume"), std::string::npos);  // both runs' commands recorded
}

TEST_F(CampaignCli, SigtermFinishesRunningFlightsWritesTheSummaryAndExits130) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out("run");
    execl(RMPCATCH_EXE, RMPCATCH_EXE, "campaign", file_.c_str(), "--out", o.c_str(), "--jobs", "2", "--no-plots", "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int st = 0;
  bool exited_early = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (lines(read(dir_ / "run" / "results.csv")).size() >= 3) break;  // header + 2 rows
    if (waitpid(pid, &st, WNOHANG) == pid) {
      exited_early = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(exited_early) << "the campaign finished before it could be interrupted";
  kill(pid, SIGTERM);
  ASSERT_EQ(waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  const std::string results = read(dir_ / "run" / "results.csv");
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.back(), '\n');  // the flights in the air were recorded whole
  const std::size_t n = rows(out("run")).size();
  EXPECT_LT(n, 10u);
  const std::string summary = read(dir_ / "run" / "summary.md");
  EXPECT_NE(summary.find("Flights recorded: " + std::to_string(n) + " of 10."), std::string::npos) << summary;
  const CliRun resumed = rmpcatch("campaign " + file_ + " --out " + out("run") + " --resume --jobs 2 --no-plots -q");
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(rows(out("run")).size(), 10u);
}

TEST_F(CampaignCli, ShardsMergeAndReport) {
  ASSERT_EQ(rmpcatch("campaign " + file_ + " --out " + out("all") + " --jobs 2 --no-plots -q").code, 0);
  for (const char* s : {"1/3", "2/3", "3/3"}) {
    const std::string sub = std::string("s") + s[0];
    const CliRun r = rmpcatch("campaign " + file_ + " --out " + out(sub) + " --shard " + s + " -q");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(r.out.empty()) << r.out;  // -q: nothing; shards make no plots
  }
  const CliRun partial = rmpcatch("merge " + out("m2") + " " + out("s1") + " " + out("s2") + " --no-plots");
  EXPECT_EQ(partial.code, 1) << partial.out;
  EXPECT_NE(partial.out.find("3 flights missing"), std::string::npos) << partial.out;

  const CliRun m = rmpcatch("merge " + out("m") + " " + out("s3") + " " + out("s1") + " " + out("s2"));
  EXPECT_EQ(m.code, 0) << m.out;
  EXPECT_EQ(rows(out("m")), rows(out("all")));
  const CliRun dup = rmpcatch("merge " + out("d") + " " + out("s1") + " " + out("s1") + " --no-plots");
  EXPECT_EQ(dup.code, 1) << dup.out;
  EXPECT_NE(dup.out.find("is in both"), std::string::npos) << dup.out;

  // Plots: made by /usr/bin/python3 when it has matplotlib, else a warning.
  const bool have_mpl = std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
  if (have_mpl) {
    EXPECT_TRUE(fs::exists(dir_ / "m" / "plots" / "successes.png")) << m.out;
    EXPECT_TRUE(fs::exists(dir_ / "m" / "plots" / "image_heatmap.png")) << m.out;
    EXPECT_TRUE(fs::exists(dir_ / "m" / "plots" / "errors_all.png")) << m.out;
  } else {
    EXPECT_NE(m.out.find("warning: plots"), std::string::npos) << m.out;
  }

  const std::string md = (dir_ / "RESULTS.md").string();
  const CliRun rep = rmpcatch("report " + out("m") + " --out " + md);
  EXPECT_EQ(rep.code, 0) << rep.out;
  const std::string text = read(md);
  EXPECT_NE(text.find("Generated by `rmpcatch report"), std::string::npos) << text;
  EXPECT_NE(text.find("| linear | followed | 15/15 |"), std::string::npos) << text;
  EXPECT_NE(text.find("--shard 1/3"), std::string::npos) << text;  // the shard runs' commands
}
