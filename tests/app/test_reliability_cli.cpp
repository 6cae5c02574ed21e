// Nothing lost, nothing doubled: the real binary with real concurrent
// processes, real signals and a real full file system. One writer per folder
// (a second fails at once naming the holder), flight folders written whole or
// not at all, --force as a replacement, videos finished or removed, campaigns
// that reject a bad model before flying, a second signal of any kind stopping
// a campaign, seeds in their full range, and records without machine paths.
#include <gtest/gtest.h>

#include "app/cli_run.hpp"
#include "util/temp_dir.hpp"
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

using cli_test::CliRun;
CliRun rmpcatch(const std::string& args) { return cli_test::runCli(args); }

using test_util::readText;
std::string read(const fs::path& p) { return readText(p); }

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// `rmpcatch ARGS` started in the background (in `cwd`), its output to a file.
class Bg {
 public:
  Bg(const std::string& args, const fs::path& log, const fs::path& cwd = fs::current_path()) : log_(log) {
    const std::string cmd = "cd '" + cwd.string() + "' && exec " + std::string(RMPCATCH_EXE) + " " + args + " >'" +
                            log.string() + "' 2>&1 </dev/null";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Bg() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  pid_t pid() const { return pid_; }
  /// Exit code, or 128 + the signal that ended it.
  int wait() {
    if (done_) return code_;
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    done_ = true;
    code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return code_;
  }
  bool running() {
    if (done_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      done_ = true;
      code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return false;
    }
    return true;
  }
  std::string output() const { return read(log_); }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool done_ = false;
  int code_ = -1;
};

/// Waits (up to `limit`) until `pred` holds.
template <class Pred>
bool waitFor(Pred pred, std::chrono::milliseconds limit = 60000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return pred();
}

/// The results.csv data rows as (cell, index) keys, with their counts.
std::map<std::pair<std::string, std::string>, int> flightCounts(const fs::path& dir) {
  std::map<std::pair<std::string, std::string>, int> n;
  std::istringstream is(read(dir / "results.csv"));
  std::string line;
  std::getline(is, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  }
  const auto cc = std::find(header.begin(), header.end(), "cell") - header.begin();
  const auto ic = std::find(header.begin(), header.end(), "index") - header.begin();
  while (std::getline(is, line)) {
    std::vector<std::string> f;
    std::istringstream l(line);
    for (std::string x; std::getline(l, x, ',');) f.push_back(x);
    if (static_cast<long>(f.size()) > std::max(cc, ic)) ++n[{f[cc], f[ic]}];
  }
  return n;
}

const std::string kSource = RMPCATCH_SOURCE_DIR;
const std::string kHover = kSource + "/config/scenarios/hover.yaml";

/// 2 cells x 5 seeds of follow flights (analytic detector) of `duration_s`.
std::string campaignText(double duration_s, int seeds = 5) {
  return "name: reliability\nscenario: " + kSource +
         "/config/scenarios/follow_linear_2ms.yaml\nseed: 5\nseeds_per_cell: " + std::to_string(seeds) +
         "\nsuccess: followed\nset: {planner.profile: thesis, scenario.duration_s: " + std::to_string(duration_s) +
         ", detector.kind: analytic}\naxes:\n  target.path: [linear, random]\n";
}

class Reliability : public test_util::TempDirTest {
 protected:
  Reliability() : TempDirTest("rmpcatch_reliability_") {}
};

/// The pid an exclusive holder wrote into a lock file, or 0.
long lockHolder(const fs::path& lock) {
  const std::string s = read(lock);
  return s.empty() ? 0 : std::atol(s.c_str());
}

}  // namespace

// 1. A second campaign, and a --resume, into a folder a campaign is writing
// fail at once naming the holder; the running one records every flight once.
TEST_F(Reliability, ASecondCampaignOrResumeIntoARunningCampaignsFolderFailsAtOnceNamingItsPid) {
  const std::string file = write("c.yaml", campaignText(60.0));
  const fs::path out = dir_ / "c";
  Bg first("campaign " + file + " --out " + out.string() + " --jobs 1 -q --no-plots", dir_ / "first.log");
  ASSERT_TRUE(waitFor([&] { return lockHolder(out / ".rmpcatch.lock") == first.pid(); }))
      << "the first campaign never took its folder's lock";
  for (const char* extra : {"", " --resume"}) {
    const CliRun r = rmpcatch("campaign " + file + " --out " + out.string() + " --jobs 1 -q --no-plots" + extra);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_EQ(lineCount(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(out.string() + ": in use by another rmpcatch process (pid " + std::to_string(first.pid()) + ")"),
              std::string::npos)
        << r.out;
  }
  ASSERT_TRUE(first.running()) << "the first campaign ended before the second writer was tried";
  ::kill(first.pid(), SIGINT);  // stop early: the running flight is recorded
  EXPECT_EQ(first.wait(), 130) << first.output();
  const CliRun resumed = rmpcatch("campaign " + file + " --out " + out.string() + " --jobs 2 -q --no-plots --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  const auto counts = flightCounts(out);
  EXPECT_EQ(counts.size(), 10u);
  for (const auto& [key, n] : counts) EXPECT_EQ(n, 1) << key.first << "#" << key.second;
}

// 2. Two `run`s into one folder: the second fails at once; the folder holds
// the first flight whole.
TEST_F(Reliability, ASecondRunIntoTheSameFolderFailsAtOnceAndTheFolderHoldsOneWholeFlight) {
  const fs::path out = dir_ / "o";
  Bg first("run " + kHover + " --set scenario.duration_s=1200 --out " + out.string(), dir_ / "first.log");
  ASSERT_TRUE(waitFor([&] { return lockHolder(dir_ / ".o.lock") == first.pid(); }));
  const CliRun r = rmpcatch("run " + kHover + " --set scenario.duration_s=0.5 --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("in use by another rmpcatch process (pid " + std::to_string(first.pid()) + ")"), std::string::npos)
      << r.out;
  EXPECT_TRUE(first.running()) << "the first flight ended before the second writer was tried";
  EXPECT_FALSE(fs::exists(out)) << "a flight in the air must not show in its folder before it is complete";
  ASSERT_EQ(first.wait(), 0) << first.output();
  EXPECT_NE(read(out / "summary.json").find("\"duration_s\": 1200"), std::string::npos);
  EXPECT_EQ(lineCount(read(out / "log.csv")), 120001);
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "o" || n == "first.log") << "left behind: " << n;
  }
}

// 2b. The default folder: concurrent flights of one scenario and seed each get
// a folder of their own; none is lost.
TEST_F(Reliability, ConcurrentRunsIntoTheDefaultFolderAreAllKept) {
  std::vector<std::unique_ptr<Bg>> runs;
  for (int i = 0; i < 3; ++i) {
    runs.push_back(std::make_unique<Bg>("run " + kHover + " --set scenario.duration_s=20 --seed 4",
                                        dir_ / ("run" + std::to_string(i) + ".log"), dir_));
  }
  for (auto& r : runs) EXPECT_EQ(r->wait(), 0) << r->output();
  for (const char* d : {"hover-4", "hover-4.2", "hover-4.3"}) {
    EXPECT_TRUE(fs::exists(dir_ / "renders" / d / "summary.json")) << d;
    EXPECT_EQ(lineCount(read(dir_ / "renders" / d / "log.csv")), 2001) << d;
  }
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "renders")) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"hover-4", "hover-4.2", "hover-4.3"}));
}

// 3. --force replaces the whole folder: nothing of the earlier flight stays.
TEST_F(Reliability, ForceReplacesTheWholeFolder) {
  const std::string out = (dir_ / "o").string();
  const std::string stationary = kSource + "/config/scenarios/catch_stationary.yaml --set detector.kind=analytic";
  ASSERT_EQ(rmpcatch("run " + stationary + " --set scenario.duration_s=0.5 --video --out " + out).code, 0);
  ASSERT_TRUE(fs::exists(dir_ / "o" / "camera.mp4"));
  ASSERT_TRUE(fs::exists(dir_ / "o" / "log.csv"));
  const CliRun r = rmpcatch("run " + stationary + " --set scenario.duration_s=0.4 --no-log --force --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "log.csv")) << "a stale log.csv stayed with --no-log";
  EXPECT_FALSE(fs::exists(dir_ / "o" / "camera.mp4")) << "old videos stayed without --video";
  EXPECT_FALSE(fs::exists(dir_ / "o" / "chase.mp4"));
  EXPECT_NE(read(dir_ / "o" / "summary.json").find("\"duration_s\": 0.4"), std::string::npos);

  // A failing encoder with --force: the folder is the new flight, consistent
  // (its summary names the video error), never old files beside new ones.
  ASSERT_EQ(rmpcatch("run " + stationary + " --set scenario.duration_s=0.5 --video --force --out " + out).code, 0);
  ::setenv("RMPCATCH_FFMPEG", "/nonexistent/ffmpeg", 1);
  const CliRun bad = rmpcatch("run " + stationary + " --set scenario.duration_s=0.3 --video --force --out " + out);
  ::unsetenv("RMPCATCH_FFMPEG");
  EXPECT_EQ(bad.code, 1) << bad.out;
  const std::string summary = read(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"duration_s\": 0.3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"video_error\""), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "camera.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "chase.mp4"));
}

// 4a. A signal during `run --video`: nothing in the folder, no staging folder,
// no lock file, no ffmpeg temporary file.
TEST_F(Reliability, ASignalDuringAVideoRunLeavesNothingBehind) {
  auto ffmpegTemps = [] {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator("/tmp")) {
      const std::string n = e.path().filename().string();
      if (n.rfind("rmpcatch-ffmpeg-", 0) == 0) s.insert(n);
    }
    return s;
  };
  const auto temps_before = ffmpegTemps();
  const fs::path out = dir_ / "o";
  Bg run("run " + kSource + "/config/scenarios/catch_stationary.yaml --set detector.kind=analytic"
         " --set scenario.duration_s=60 --video --out " + out.string(),
         dir_ / "run.log");
  // The video is being written (wherever the flight keeps it until it is complete).
  ASSERT_TRUE(waitFor([&] {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename() == "camera.mp4" && fs::file_size(it->path(), ec) > 0) return true;
    }
    return false;
  })) << run.output();
  ::kill(run.pid(), SIGTERM);
  EXPECT_EQ(run.wait(), 130) << run.output();
  EXPECT_NE(run.output().find("interrupted: nothing written to " + out.string()), std::string::npos) << run.output();
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string(), "run.log") << "left behind: " << e.path();
  }
  for (const auto& t : ffmpegTemps()) EXPECT_TRUE(temps_before.count(t)) << "ffmpeg temporary file left: /tmp/" << t;
}

// 4b. A real full file system (128 KiB: less than the log) during `run --video`:
// a one-line error, exit 1,
// and nothing half-written (no truncated mp4, no staging folder).
TEST_F(Reliability, AFullDiskDuringAVideoRunLeavesNothingHalfWritten) {
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=128k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << "): needs root";
  }
  const fs::path out = mnt / "o";
  const CliRun r = rmpcatch("run " + kSource + "/config/scenarios/catch_stationary.yaml --set detector.kind=analytic"
                            " --set scenario.duration_s=2 --video --out " + out.string());
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(mnt)) left.push_back(e.path().filename().string());
  ::umount2(mnt.c_str(), MNT_DETACH);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(out.string() + ": cannot write the flight (No space left on device); nothing was written"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(left.empty()) << "left on the full disk: " << (left.empty() ? "" : left.front());
}

// 5. A cell whose model does not compile is refused before anything flies.
TEST_F(Reliability, ACampaignCellWithABadModelFileIsRejectedBeforeAnythingFlies) {
  const std::string bad = write("bad.xml", "<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></wrongtag></mujoco>");
  const std::string file = write("c.yaml", campaignText(2.0, 1) + "cells:\n  - {name: good}\n  - {name: broken, set: "
                                                                  "{scene.model_file: " + bad + "}}\n");
  const fs::path out = dir_ / "c";
  const CliRun r = rmpcatch("campaign " + file + " --out " + out.string() + " -q --no-plots");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("cell broken"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.xml: MJCF error"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "results.csv")) << "flights were flown";
}

// 6. SIGINT then SIGTERM: the second signal, of another kind, stops the
// campaign at once instead of waiting for the flight in the air.
TEST_F(Reliability, ASecondSignalOfAnotherKindStopsACampaignAtOnce) {
  // Hover flights of 3000 s: nothing ends them early (several seconds of wall time).
  const std::string file = write("c.yaml", "name: hover_long\nscenario: " + kHover +
                                               "\nseed: 1\nseeds_per_cell: 2\nsuccess: not_crashed\n"
                                               "set: {scenario.duration_s: 3000}\ncells:\n  - {name: a}\n");
  const fs::path out = dir_ / "c";
  Bg camp("campaign " + file + " --out " + out.string() + " --jobs 1 -q --no-plots", dir_ / "camp.log");
  ASSERT_TRUE(waitFor([&] { return fs::exists(out / "results.csv"); }));
  std::this_thread::sleep_for(200ms);  // the workers are flying
  ::kill(camp.pid(), SIGINT);
  std::this_thread::sleep_for(200ms);
  ASSERT_TRUE(camp.running()) << "a 3000 s hover ended within 0.4 s: the test cannot tell";
  ::kill(camp.pid(), SIGTERM);
  EXPECT_EQ(camp.wait(), 128 + SIGTERM) << camp.output();
  // Its workers die with it (they would otherwise fly on).
  EXPECT_TRUE(waitFor(
      [&] {
        for (const auto& e : fs::directory_iterator("/proc")) {
          const std::string cmd = read(e.path() / "cmdline");
          if (cmd.find(out.string()) != std::string::npos) return false;
        }
        return true;
      },
      10000ms));
}

// 7. Seeds: the full unsigned 64-bit range, anything else refused with exit 2;
// written exactly (an integer, never a double).
TEST_F(Reliability, SeedsAreTheFullUnsigned64BitRangeAndNothingElse) {
  for (const std::string bad : {"-1", "18446744073709551616", "''", "1.5", "0x10", "abc"}) {
    const CliRun r = rmpcatch("run " + kHover + " --set scenario.duration_s=0.1 --seed " + bad + " --out " +
                              (dir_ / "o").string());
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(lineCount(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("--seed: scenario.seed: must be an integer in [0, 18446744073709551615]"), std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
  const CliRun ok = rmpcatch("run " + kHover + " --set scenario.duration_s=0.1 --seed 18446744073709551615 --out " +
                             (dir_ / "o").string());
  ASSERT_EQ(ok.code, 0) << ok.out;
  const std::string summary = read(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"seed\": 18446744073709551615,"), std::string::npos) << summary.substr(0, 400);
}

// 12b. report and merge refuse a results.csv that records a flight twice.
TEST_F(Reliability, ReportAndMergeRefuseAFlightRecordedTwice) {
  const std::string file = write("c.yaml", campaignText(1.0, 1));
  const fs::path out = dir_ / "c";
  ASSERT_EQ(rmpcatch("campaign " + file + " --out " + out.string() + " -q --no-plots").code, 0);
  const std::string results = read(out / "results.csv");
  const std::string last = results.substr(results.rfind('\n', results.size() - 2) + 1);
  std::ofstream(out / "results.csv", std::ios::app) << last;
  const CliRun rep = rmpcatch("report " + out.string());
  EXPECT_EQ(rep.code, 1) << rep.out;
  EXPECT_NE(rep.out.find("recorded twice"), std::string::npos) << rep.out;
  const CliRun merged = rmpcatch("merge " + (dir_ / "m").string() + " " + out.string() + " -q --no-plots");
  EXPECT_EQ(merged.code, 1) << merged.out;
  EXPECT_NE(merged.out.find("recorded twice"), std::string::npos) << merged.out;
  const CliRun resumed = rmpcatch("campaign " + file + " --out " + out.string() + " -q --no-plots --resume");
  EXPECT_EQ(resumed.code, 1) << resumed.out;
  EXPECT_NE(resumed.out.find("recorded twice"), std::string::npos) << resumed.out;
}

// 15. A scenario may not choose a program to run: video.ffmpeg is refused with
// where it went; the encoder comes from the environment.
TEST_F(Reliability, AScenarioCannotChooseTheVideoEncoderProgram) {
  const std::string scen = write("s.yaml", "video:\n  ffmpeg: /bin/sh\n");
  const CliRun r = rmpcatch("run " + scen + " --video --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(scen + ": video.ffmpeg: removed: a scenario may not choose a program to run; set the "
                              "environment variable RMPCATCH_FFMPEG"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(rmpcatch("run " + kHover + " --set video.ffmpeg=/bin/sh --out " + (dir_ / "p").string()).code, 2);
  ::setenv("RMPCATCH_FFMPEG", "/nonexistent/encoder", 1);
  const CliRun env = rmpcatch("run " + kSource + "/config/scenarios/catch_stationary.yaml --video"
                              " --set detector.kind=analytic --set scenario.duration_s=0.2 --out " + (dir_ / "q").string());
  ::unsetenv("RMPCATCH_FFMPEG");
  EXPECT_EQ(env.code, 1) << env.out;
  EXPECT_NE(env.out.find("/nonexistent/encoder"), std::string::npos) << env.out;
}

// 16. Records name repository files relative to the repository.
TEST_F(Reliability, CampaignRecordsNameRepositoryFilesRelativeToTheRepository) {
  const fs::path out = dir_ / "c";
  const CliRun r = rmpcatch("campaign " + kSource + "/config/campaigns/smoke.yaml --out " + out.string() +
                            " -q --no-plots --set scenario.duration_s=0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string doc = read(out / "campaign.json");
  EXPECT_NE(doc.find("\"file\": \"config/campaigns/smoke.yaml\""), std::string::npos) << doc.substr(0, 600);
  EXPECT_NE(doc.find("\"scenario_file\": \"config/scenarios/follow_linear_2ms.yaml\""), std::string::npos);
  EXPECT_NE(doc.find("rmpcatch campaign config/campaigns/smoke.yaml --out"), std::string::npos);
  EXPECT_EQ(doc.find(kSource + "/"), std::string::npos) << "an absolute path of this machine in campaign.json";
}

// The stress test: four processes race on one campaign folder for 30 s
// (starting it, resuming it, merging it, some of them killed); afterwards
// --resume completes it and every flight is recorded exactly once.
TEST_F(Reliability, FourProcessesRacingOnOneCampaignFolderNeverDoubleOrLoseAFlight) {
  const std::string file = write("c.yaml", campaignText(8.0, 10));  // 20 flights
  const fs::path out = dir_ / "c";
  const auto end = std::chrono::steady_clock::now() + 30s;
  std::vector<std::thread> racers;
  std::vector<int> merged_ok(4, 0), ran(4, 0);
  for (int k = 0; k < 4; ++k) {
    racers.emplace_back([&, k] {
      std::mt19937 rng(1000 + k);
      for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
        const int what = static_cast<int>(rng() % 4);
        const fs::path log = dir_ / ("racer" + std::to_string(k) + ".log");
        const fs::path mout = dir_ / ("m" + std::to_string(k) + "_" + std::to_string(i));
        const std::string args =
            what == 0 ? "campaign " + file + " --out " + out.string() + " --jobs 1 -q --no-plots"
            : what == 3 ? "merge " + mout.string() + " " + out.string() + " -q --no-plots --allow-missing"
                        : "campaign " + file + " --out " + out.string() + " --jobs 1 -q --no-plots --resume";
        Bg p(args, log);
        const auto kill_after = std::chrono::milliseconds(rng() % 1500);
        const int how = static_cast<int>(rng() % 3);  // 0: let it end, 1: SIGKILL, 2: SIGTERM
        if (how != 0) {
          waitFor([&] { return !p.running(); }, kill_after);
          if (p.running()) ::kill(p.pid(), how == 1 ? SIGKILL : SIGTERM);
        }
        const int code = p.wait();
        ++ran[static_cast<std::size_t>(k)];
        if (what == 3 && code == 0) {
          ++merged_ok[static_cast<std::size_t>(k)];
          for (const auto& [key, n] : flightCounts(mout)) EXPECT_EQ(n, 1) << "merge doubled " << key.first;
        }
        std::error_code ec;
        fs::remove_all(mout, ec);
      }
    });
  }
  for (auto& t : racers) t.join();
  const CliRun resumed = rmpcatch("campaign " + file + " --out " + out.string() + " --jobs 2 -q --no-plots --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  const auto counts = flightCounts(out);
  EXPECT_EQ(counts.size(), 20u);
  for (const auto& [key, n] : counts) EXPECT_EQ(n, 1) << key.first << "#" << key.second << " recorded " << n << " times";
  int runs = 0;
  for (int n : ran) runs += n;
  EXPECT_GT(runs, 8) << "too few racing processes to mean anything";
  const CliRun rep = rmpcatch("report " + out.string());
  EXPECT_EQ(rep.code, 0) << rep.out;
}
