// Flying a campaign: forked worker processes (each with its own
// FlightResources, kept across flights) fed flight indices over a socket pair,
// the parent alone appending results.csv / series.csv, resume and shards, the
// progress display and the plots script.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/html_report.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::campaign {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

using Clock = std::chrono::steady_clock;

/// An append-only file written with write(2): every line reaches the kernel
/// when appended (no user-space buffer to lose on a kill).
class AppendFile {
 public:
  explicit AppendFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open for appending (" + std::strerror(errno) + ")");
  }
  ~AppendFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(const std::string& s) {
    std::size_t off = 0;
    while (off < s.size()) {
      const ssize_t n = ::write(fd_, s.data() + off, s.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
      off += static_cast<std::size_t>(n);
    }
  }
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
};

std::string shardText(const Shard& s) { return std::to_string(s.k) + "/" + std::to_string(s.n); }

std::string clock(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

/// Drops rows of `series` whose flight is not in `done` (a flight interrupted
/// between its series and its results row is flown again) and any truncated
/// last line; rewrites the file only when something is dropped.
void reconcileSeries(const std::string& path, const CampaignInfo& info, const std::set<std::pair<int, int>>& done) {
  if (!fs::exists(path)) return;
  const CsvTable s = readCsv(path);
  if (s.header.empty()) return;
  const int cc = s.column("cell"), ic = s.column("index");
  if (cc < 0 || ic < 0) throw std::runtime_error(path + ": no cell/index columns");
  std::string text = csvLine(s.header);
  bool dropped = s.truncated;
  for (const auto& r : s.rows) {
    const int cell = info.cellIndex(r[static_cast<std::size_t>(cc)]);
    const int idx = std::atoi(r[static_cast<std::size_t>(ic)].c_str());
    if (done.count({cell, idx})) {
      text += csvLine(r);
    } else {
      dropped = true;
    }
  }
  if (dropped) writeFileAtomic(path, text);
}

// --- worker processes --------------------------------------------------------

/// RMPCATCH_FAULT_INJECT, a test hook (docs/CAMPAIGNS.md): the worker flying
/// flight `index` of cell `cell` dies at its start, by SIGSEGV, SIGABRT or
/// _exit(3) (what an unguarded MuJoCo error does), as a real crash would.
struct Fault {
  int cell = -1;
  int index = -1;
  std::string how;  ///< segv | abort | exit
};

std::vector<Fault> faultsFromEnvironment(const CampaignInfo& info) {
  std::vector<Fault> faults;
  const char* env = std::getenv("RMPCATCH_FAULT_INJECT");
  if (!env) return faults;
  std::stringstream list(env);
  for (std::string item; std::getline(list, item, ',');) {
    auto bad = [&item](const std::string& why) {
      return ConfigError("RMPCATCH_FAULT_INJECT: '" + item + "': " + why +
                         " (allowed: cell#index:segv|abort|exit, comma-separated)");
    };
    const std::size_t hash = item.rfind('#'), colon = item.rfind(':');
    if (hash == std::string::npos || colon == std::string::npos || colon < hash) throw bad("malformed");
    Fault f;
    f.cell = info.cellIndex(item.substr(0, hash));
    if (f.cell < 0) throw bad("no such cell");
    const std::string index = item.substr(hash + 1, colon - hash - 1);
    if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos || index.size() > 9) {
      throw bad("index must be a number");
    }
    f.index = std::atoi(index.c_str());
    f.how = item.substr(colon + 1);
    if (f.how != "segv" && f.how != "abort" && f.how != "exit") throw bad("unknown fault '" + f.how + "'");
    faults.push_back(f);
  }
  return faults;
}

[[noreturn]] void injectFault(const std::string& how) {
  const rlimit no_core{0, 0};  // a deliberate crash leaves no core file behind
  ::setrlimit(RLIMIT_CORE, &no_core);
  if (how == "exit") ::_exit(3);
  const int sig = how == "segv" ? SIGSEGV : SIGABRT;
  ::signal(sig, SIG_DFL);  // die by the signal itself, not by a sanitizer's report
  ::raise(sig);
  ::_exit(125);
}

/// What a worker sends back per flight, followed by `text_bytes` of text (the
/// results.csv line, or the error message) and `series_bytes` of series.csv
/// lines. Parent and worker are one forked image, so the layout is shared.
struct Report {
  std::uint32_t flight = 0;   ///< index into the parent's list of flights to fly
  std::uint32_t error = 0;    ///< 1: the flight threw; text is e.what()
  std::uint32_t success = 0;  ///< the cell's criterion held
  double wall_time_s = 0.0;
  std::uint64_t text_bytes = 0;
  std::uint64_t series_bytes = 0;
};

// MSG_NOSIGNAL: a peer that is gone is an error return, never a SIGPIPE.
bool sendAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool recvAll(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::recv(fd, p, n, 0);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

/// What a forked worker flies; all of it is the parent's memory, inherited.
struct WorkerJob {
  const CampaignInfo& info;
  const std::vector<ScenarioParams>& scenarios;
  const std::vector<FlightRef>& todo;
  const std::vector<Fault>& faults;
  const CampaignRunOptions& options;  ///< its fork hooks
  const sim::SceneCache* scenes;      ///< the scenes checked when the campaign was loaded (may be null)
};

/// A worker's life: flight indices in, one report per flight out, until the
/// parent closes the socket. Never returns into the parent's stack.
[[noreturn]] void workerMain(int fd, const WorkerJob& job) {
  // Cancelling is the parent's: a Ctrl-C reaches the whole process group, and
  // the flight in the air must finish and be recorded.
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);
  ::signal(SIGHUP, SIG_IGN);
  int code = 0;
  try {
    FlightResources resources;  // one renderer per worker, re-bound per flight
    // The scenes the parent compiled to check the models, inherited by the
    // fork: a flight of one of them compiles nothing.
    if (job.scenes) resources.scenes.adopt(*job.scenes);
    FlightOptions fo;
    fo.keep_series = true;
    std::uint32_t i = 0;
    while (recvAll(fd, &i, sizeof i)) {
      const FlightRef& f = job.todo.at(i);
      for (const auto& x : job.faults) {
        if (x.cell == f.cell && x.index == f.index) injectFault(x.how);
      }
      const auto t0 = Clock::now();
      ScenarioParams sp = job.scenarios[static_cast<std::size_t>(f.cell)];
      sp.seed = f.seed;
      Report r;
      r.flight = i;
      std::string text, series;
      try {
        const FlightMetrics m = runFlight(sp, fo, &resources);
        text = csvLine(resultsRow(job.info, f, m));
        series = seriesLines(job.info, f, m);
        r.success = flightSucceeded(job.info.cells[static_cast<std::size_t>(f.cell)].success, m.outcome) ? 1 : 0;
      } catch (const std::exception& e) {
        r.error = 1;
        text = e.what();
      } catch (...) {
        r.error = 1;
        text = "unknown exception";
      }
      r.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      r.text_bytes = text.size();
      r.series_bytes = series.size();
      if (!sendAll(fd, &r, sizeof r) || !sendAll(fd, text.data(), text.size()) ||
          !sendAll(fd, series.data(), series.size())) {
        break;  // the parent is gone
      }
    }
  } catch (...) {
    code = 4;
  }
  ::_exit(code);  // no atexit handlers or static destructors: they are the parent's
}

std::string exitText(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "worker killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  if (WIFEXITED(status)) return "worker exited with code " + std::to_string(WEXITSTATUS(status));
  return "worker ended with status " + std::to_string(status);
}

/// The campaign's worker processes. Forking needs a process without threads
/// (a forked child has only the forking thread, and Mesa's would be missing),
/// so the parent flies nothing and makes no GL context.
class WorkerPool {
 public:
  struct Worker {
    pid_t pid = -1;
    int fd = -1;            ///< the parent's end of the socket pair; -1: gone
    long flight = -1;       ///< index into todo of the flight in the air; -1: idle
    bool fresh = true;      ///< has not been handed a flight yet
    Clock::time_point started;
    std::string inbox;      ///< received bytes that are not yet a whole report
  };

  WorkerPool(const WorkerJob& job, std::vector<int> parent_only_fds)
      : job_(job), parent_only_fds_(std::move(parent_only_fds)) {}
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  /// On an exception: stop the workers at once rather than wait for their flights.
  ~WorkerPool() {
    for (auto& w : workers_) {
      if (w.pid > 0) ::kill(w.pid, SIGKILL);
    }
    shutdown();
  }

  std::vector<Worker>& workers() { return workers_; }

  void add() { workers_.push_back(spawn()); }

  /// Replaces a worker that is gone by a new process.
  void respawn(Worker& w) { w = spawn(); }

  /// Reaps a worker whose socket reached its end; returns its wait status.
  int reap(Worker& w) {
    if (w.fd >= 0) ::close(w.fd);
    w.fd = -1;
    int status = 0;
    while (w.pid > 0 && ::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w.pid = -1;
    return status;
  }

  /// Closing a worker's socket ends its loop; then it is reaped.
  void shutdown() {
    for (auto& w : workers_) {
      if (w.fd >= 0) ::close(w.fd);
      w.fd = -1;
    }
    for (auto& w : workers_) reap(w);
  }

 private:
  Worker spawn() {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
      throw std::runtime_error(std::string("campaign: socketpair failed (") + std::strerror(errno) + ")");
    }
    const pid_t parent = ::getpid();
    const CampaignRunOptions& o = job_.options;
    if (o.before_fork) o.before_fork();
    const pid_t pid = ::fork();
    if (pid != 0 && o.after_fork_parent) o.after_fork_parent();
    if (pid < 0) {
      const int e = errno;
      ::close(sv[0]);
      ::close(sv[1]);
      throw std::runtime_error(std::string("campaign: cannot start a worker process (") + std::strerror(e) + ")");
    }
    if (pid == 0) {
      if (o.after_fork_child) o.after_fork_child();
      ::close(sv[0]);
      // Only the parent writes results; another worker's socket held open here
      // would hide that worker's end from the parent.
      for (int fd : parent_only_fds_) ::close(fd);
      for (const auto& w : workers_) {
        if (w.fd >= 0) ::close(w.fd);
      }
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a kill -9 of the parent leaves no worker flying on
      if (::getppid() != parent) ::_exit(0);
      workerMain(sv[1], job_);
    }
    ::close(sv[1]);
    ::fcntl(sv[0], F_SETFL, O_NONBLOCK);
    Worker w;
    w.pid = pid;
    w.fd = sv[0];
    return w;
  }

  const WorkerJob& job_;
  std::vector<int> parent_only_fds_;
  std::vector<Worker> workers_;
};

/// Creates the results folder `opt.out_dir` (when missing) and takes its lock:
/// one writer per folder for the campaign's whole life, so a second campaign, a
/// --resume beside a running one or a requeued cluster task fails here at once.
std::unique_ptr<FileLock> claimResultsFolder(const CampaignRunOptions& opt) {
  const fs::path dir(opt.out_dir);
  std::error_code mk;
  if (fs::exists(dir, mk) && !fs::is_directory(dir, mk)) throw std::runtime_error(opt.out_dir + ": exists and is not a folder");
  fs::create_directories(dir, mk);
  if (mk) throw std::runtime_error(opt.out_dir + ": cannot create (" + mk.message() + ")");
  return lockResultsFolder(opt.out_dir, FileLock::Mode::kExclusive);
}

/// campaign.json's document: new for an empty folder; for --resume the one
/// recorded, after checking that it is this campaign (its hash) and shard.
nlohmann::json campaignDocument(const CampaignInfo& info, const CampaignRunOptions& opt, const std::string& json_path) {
  nlohmann::json doc;
  const bool existing = !folderIsEmpty(opt.out_dir);
  if (existing && !opt.resume) {
    throw std::runtime_error(opt.out_dir + ": results folder is not empty; pass --resume to continue it or choose "
                             "another --out (results are never overwritten)");
  }
  if (!existing) {
    doc["campaign"] = campaignInfoJson(info);
    doc["shard"] = shardText(opt.shard);
    doc["runs"] = nlohmann::json::array();
    return doc;
  }
  if (!fs::exists(json_path)) {
    throw std::runtime_error(opt.out_dir + ": not empty and has no campaign.json: not a campaign results folder");
  }
  doc = readJsonFile(json_path);
  const std::string hash = doc.at("campaign").value("hash", std::string());
  if (hash != info.hash) {
    throw std::runtime_error(opt.out_dir + ": holds campaign " + doc.at("campaign").value("name", std::string("?")) +
                             " with hash " + hash + ", this campaign has hash " + info.hash +
                             " (the campaign file, --set or the defaults changed): refusing to resume");
  }
  const std::string shard = doc.value("shard", std::string("1/1"));
  if (shard != shardText(opt.shard)) {
    throw std::runtime_error(opt.out_dir + ": was written as shard " + shard + ", not " + shardText(opt.shard));
  }
  // The same flights (the hash): what is not part of it (description, thesis
  // figures, plots) comes from the campaign file as it is now.
  doc["campaign"] = campaignInfoJson(info);
  return doc;
}

/// What is already recorded, repaired for appending: a truncated last line is
/// an interrupted write and is cut off so appending continues on a line
/// boundary; rows with outcome error are flown again, so they go (in one
/// atomic rewrite), like a missing row; series.csv keeps only recorded flights.
/// Returns the recorded flights (cell, index); counts them into `result`.
std::set<std::pair<int, int>> repairRecorded(const CampaignInfo& info, const std::string& results_path,
                                             const std::string& series_path, CampaignRunResult& result) {
  std::set<std::pair<int, int>> done;
  CsvTable res = readCsv(results_path);
  if (res.truncated) fs::resize_file(results_path, res.complete_bytes);
  const bool rewrite = upgradeResultsTable(info, res);  // a folder written before the error column
  if (!res.header.empty() && res.header != resultsHeader(info)) {
    const bool legacy = std::find(res.header.begin(), res.header.end(), "time_follow_s") != res.header.end();
    throw std::runtime_error(results_path + (legacy ? ": written before the pilots' own mode columns "
                                                      "(time_follow_s ...; docs/METRICS.md): cannot be resumed, "
                                                      "fly the campaign into a new folder (--out)"
                                                    : ": header differs from this campaign's columns"));
  }
  const auto keys = rowKeys(info, res, results_path);  // refuses a flight recorded twice
  done.insert(keys.begin(), keys.end());
  std::vector<std::vector<std::string>> kept;
  for (std::size_t i = 0; i < res.rows.size(); ++i) {
    if (isErrorRow(res, res.rows[i])) {
      done.erase(keys[i]);
      ++result.retried;
    } else {
      kept.push_back(std::move(res.rows[i]));
    }
  }
  res.rows = std::move(kept);
  if (rewrite || result.retried) {
    std::string text = csvLine(res.header);
    for (const auto& r : res.rows) text += csvLine(r);
    writeFileAtomic(results_path, text);
  }
  reconcileSeries(series_path, info, done);
  result.progress.already_done = done.size();
  const int sc = res.column("success");
  for (const auto& r : res.rows) result.progress.successes += sc >= 0 && r[static_cast<std::size_t>(sc)] == "1";
  return done;
}

/// Adds this run (command, commit, shard, jobs, start) to campaign.json and writes it.
void recordRun(nlohmann::json& doc, const CampaignRunOptions& opt, const std::string& json_path) {
  nlohmann::json run;
  run["command"] = opt.command;
  run["commit"] = gitCommit();
  run["shard"] = shardText(opt.shard);
  run["jobs"] = opt.jobs;
  run["started_utc"] = utcNow();
  doc["runs"].push_back(run);
  writeFileAtomic(json_path, doc.dump(2) + "\n");
}

/// Flies `todo` on the worker pool: hands flight indices to idle workers, reads
/// their reports and records them (the parent alone appends: series first, then
/// the row, so that a row in results.csv means the flight is complete), replaces
/// workers that die, and calls the progress callback every period.
class FlightDispatcher {
 public:
  FlightDispatcher(const Campaign& camp, const CampaignRunOptions& opt, const std::vector<FlightRef>& todo,
                   const std::vector<Fault>& faults, AppendFile& results_file, AppendFile& series_file, int lock_fd,
                   CampaignRunResult& result)
      : info_(camp.info),
        opt_(opt),
        todo_(todo),
        results_file_(results_file),
        series_file_(series_file),
        result_(result),
        job_{camp.info, camp.scenarios, todo, faults, opt, camp.scenes.get()},
        pool_(job_, {results_file.fd(), series_file.fd(), lock_fd}) {}

  /// Until every flight is recorded or the campaign stops (cancel, stop_after,
  /// a write error); then the workers are shut down. Throws the write error.
  void fly() {
    CampaignProgress& prog = result_.progress;
    prog.total = todo_.size();
    const auto t0 = Clock::now();
    if (!todo_.empty()) {
      const int jobs = std::min<int>(opt_.jobs, static_cast<int>(todo_.size()));
      for (int j = 0; j < jobs; ++j) pool_.add();
    }
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.progress_period_s));
    auto next_progress = t0 + period;
    while (handOut()) {
      waitForReports(next_progress);
      // The deadline moves on even without a progress callback (-q): else the
      // wait above would be 0 ms from then on and this loop would spin a core.
      if (Clock::now() >= next_progress) {
        if (opt_.on_progress) {
          prog.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
          opt_.on_progress(prog, false);
        }
        next_progress = Clock::now() + period;
      }
    }
    pool_.shutdown();
    prog.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (opt_.on_progress) opt_.on_progress(prog, true);
    if (!write_error_.empty()) throw std::runtime_error(write_error_);
  }

 private:
  using Worker = WorkerPool::Worker;

  bool stopping() const { return stop_ || (opt_.cancel && opt_.cancel->load()); }

  /// Gives every idle worker the next flight. False when nothing is in the air
  /// and nothing more will start (all handed out, or stopping).
  bool handOut() {
    for (;;) {
      for (auto& w : pool_.workers()) {
        if (w.fd < 0 || w.flight >= 0 || stopping() || next_ >= todo_.size()) continue;
        const auto i = static_cast<std::uint32_t>(next_);
        if (!sendAll(w.fd, &i, sizeof i)) {
          // Gone between two flights (killed from outside): a new worker takes
          // the flight; one that dies before its first is a broken setup.
          if (w.fresh) throw std::runtime_error("campaign: a worker process ended before its first flight");
          workerGone(w);
          continue;
        }
        w.flight = static_cast<long>(next_++);
        w.fresh = false;
        w.started = Clock::now();
      }
      bool flying = false;
      for (const auto& w : pool_.workers()) flying = flying || (w.fd >= 0 && w.flight >= 0);
      if (flying) return true;
      if (stopping() || next_ >= todo_.size()) return false;
      // every worker was replaced: hand out flights again
    }
  }

  /// Waits for reports until `deadline` at most and reads those that came.
  void waitForReports(Clock::time_point deadline) {
    std::vector<pollfd> fds;
    std::vector<Worker*> polled;
    for (auto& w : pool_.workers()) {
      if (w.fd < 0) continue;
      fds.push_back({w.fd, POLLIN, 0});
      polled.push_back(&w);
    }
    const int wait_ms = static_cast<int>(std::max<long long>(
        0, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count() + 1));
    const int n = ::poll(fds.data(), fds.size(), wait_ms);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("campaign: poll failed (") + std::strerror(errno) + ")");
    for (std::size_t k = 0; n > 0 && k < fds.size(); ++k) {
      if (fds[k].revents) readReports(*polled[k]);
    }
  }

  void record(const FlightRef& f, const std::string& series, const std::string& row, bool ok, const std::string& error) {
    if (!write_error_.empty()) return;
    try {
      if (!series.empty()) series_file_.append(series);
      results_file_.append(row);
    } catch (const std::exception& e) {
      write_error_ = e.what();
      stop_ = true;
      return;
    }
    CampaignProgress& prog = result_.progress;
    ++prog.done;
    prog.successes += ok ? 1 : 0;
    if (!error.empty()) {
      ++prog.failed;
      if (result_.first_error.empty()) {
        result_.first_error = info_.cells[static_cast<std::size_t>(f.cell)].name + "#" + std::to_string(f.index) + ": " + error;
      }
    }
    if (opt_.stop_after && prog.done >= opt_.stop_after) stop_ = true;
  }

  void recordError(const FlightRef& f, const std::string& message, double wall_time_s) {
    record(f, "", csvLine(errorRow(info_, f, message, wall_time_s)), false, message);
  }

  // A worker whose socket ended has exited or died: the flight it was flying
  // becomes an error row, and a new worker takes its place while flights remain.
  void workerGone(Worker& w) {
    const long flight = w.flight;
    const auto started = w.started;
    const int status = pool_.reap(w);
    if (flight >= 0) {
      recordError(todo_[static_cast<std::size_t>(flight)], exitText(status),
                  std::chrono::duration<double>(Clock::now() - started).count());
    }
    if (!stopping() && next_ < todo_.size()) pool_.respawn(w);
  }

  void readReports(Worker& w) {
    char buf[1 << 16];
    bool ended = false;
    for (;;) {
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n > 0) {
        w.inbox.append(buf, static_cast<std::size_t>(n));
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        ended = !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
        break;
      }
    }
    while (w.inbox.size() >= sizeof(Report)) {
      Report r;
      std::memcpy(&r, w.inbox.data(), sizeof r);
      const std::size_t whole = sizeof r + r.text_bytes + r.series_bytes;
      if (w.inbox.size() < whole) break;
      if (static_cast<long>(r.flight) != w.flight) {
        throw std::runtime_error("campaign: a worker reported flight " + std::to_string(r.flight) + " while flying " +
                                 std::to_string(w.flight));
      }
      const std::string text = w.inbox.substr(sizeof r, r.text_bytes);
      const std::string series = w.inbox.substr(sizeof r + r.text_bytes, r.series_bytes);
      w.inbox.erase(0, whole);
      const FlightRef& f = todo_[static_cast<std::size_t>(w.flight)];
      w.flight = -1;
      if (r.error) {
        recordError(f, text, r.wall_time_s);
      } else {
        record(f, series, text, r.success != 0, "");
      }
    }
    if (ended) workerGone(w);
  }

  const CampaignInfo& info_;
  const CampaignRunOptions& opt_;
  const std::vector<FlightRef>& todo_;
  AppendFile& results_file_;
  AppendFile& series_file_;
  CampaignRunResult& result_;
  const WorkerJob job_;
  WorkerPool pool_;
  std::size_t next_ = 0;  ///< the next flight of todo_ to hand out
  bool stop_ = false;
  std::string write_error_;
};

}  // namespace

CampaignRunResult runCampaign(const Campaign& camp, const CampaignRunOptions& opt) {
  const CampaignInfo& info = camp.info;
  if (opt.out_dir.empty()) throw std::runtime_error("campaign: no output folder");
  if (opt.jobs < 1) throw ConfigError("--jobs: must be at least 1, got " + std::to_string(opt.jobs));
  const std::vector<Fault> faults = faultsFromEnvironment(info);
  const fs::path dir(opt.out_dir);
  const std::string results_path = (dir / kResultsFile).string();
  const std::string series_path = (dir / kSeriesFile).string();
  const std::string json_path = (dir / kCampaignFile).string();

  const std::unique_ptr<FileLock> lock = claimResultsFolder(opt);
  nlohmann::json doc = campaignDocument(info, opt, json_path);
  CampaignRunResult result;
  const std::set<std::pair<int, int>> done = repairRecorded(info, results_path, series_path, result);
  recordRun(doc, opt, json_path);

  std::vector<FlightRef> todo;
  for (const auto& f : campaignFlights(info)) {
    if (opt.shard.contains(f.global) && !done.count({f.cell, f.index})) todo.push_back(f);
  }
  AppendFile results_file(results_path);
  AppendFile series_file(series_path);
  if (fs::file_size(results_path) == 0) results_file.append(csvLine(resultsHeader(info)));
  if (fs::file_size(series_path) == 0) series_file.append(csvLine(seriesHeader()));
  FlightDispatcher(camp, opt, todo, faults, results_file, series_file, lock->fd(), result).fly();

  writeSummary(opt.out_dir);
  const CampaignProgress& prog = result.progress;
  const bool complete = prog.done == prog.total;
  result.cancelled = !complete && opt.cancel && opt.cancel->load();
  if (opt.plots && opt.shard.whole() && complete) result.plots_warning = runPlotsScript(opt.out_dir, opt.quiet);
  if (opt.html && opt.shard.whole() && complete) {
    result.html_warning =
        writeCampaignHtml(opt.out_dir, opt.replay_failures, opt.replay_successes, false, &result.html_reflown);
    result.html_written = fs::exists(fs::path(defaultHtmlDir(opt.out_dir)) / "index.html");
  }
  return result;
}

std::string writeCampaignHtml(const std::string& dir, std::optional<std::size_t> replay_failures, std::size_t replay_successes,
                              bool lock, std::size_t* reflown) {
  try {
    HtmlReportOptions ho;
    ho.replay_failures = replay_failures;
    ho.replay_successes = replay_successes;
    ho.lock = lock;
    const HtmlReport r = writeHtmlReport({dir}, defaultHtmlDir(dir), ho);
    if (reflown) *reflown = r.reflown;
    std::string w = r.warning.empty() ? "" : "html: " + r.warning;
    for (const auto& e : r.replay_errors) w += (w.empty() ? "replay: " : "\nrmpcatch: warning: replay: ") + e;
    return w;
  } catch (const std::exception& e) {
    return std::string("html: ") + e.what() + "; results are complete (re-run: rmpcatch report " + dir + " --html " +
           defaultHtmlDir(dir) + ")";
  }
}

std::string runPlotsScript(const std::string& dir, bool quiet) {
  std::string script;
  if (const char* s = std::getenv("RMPCATCH_PLOTS_SCRIPT")) script = s;
#ifdef RMPCATCH_SOURCE_DIR
  if (script.empty()) script = std::string(RMPCATCH_SOURCE_DIR) + "/scripts/plots.py";
#endif
#ifdef RMPCATCH_PYTHON
  std::string python = RMPCATCH_PYTHON;
#else
  std::string python = "/usr/bin/python3";
#endif
  if (!fs::exists(python)) python = "python3";
  if (script.empty() || !fs::exists(script)) return "plots: scripts/plots.py not found (" + script + ")";
  const std::string cmd = shellWord(python) + " " + shellWord(script) + (quiet ? " -q " : " ") + shellWord(dir);
  const int st = std::system(cmd.c_str());
  if (st == 0) return "";
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (code == 3) return "plots: python3 with matplotlib and numpy not available; results are complete (re-run: " + cmd + ")";
  return "plots: " + cmd + " failed (exit " + std::to_string(code) + "); results are complete";
}

std::function<void(const CampaignProgress&, bool)> makeProgressPrinter(const std::string& name, bool tty) {
  auto last_print = std::make_shared<double>(-1e9);
  auto last_done = std::make_shared<std::size_t>(static_cast<std::size_t>(-1));
  return [name, tty, last_print, last_done](const CampaignProgress& p, bool final) {
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done) / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : -1.0;
    const std::size_t all = p.total + p.already_done;
    const std::size_t done_all = p.done + p.already_done;
    char line[256];
    if (tty) {
      constexpr int kWidth = 24;
      const int fill = all ? static_cast<int>(kWidth * static_cast<double>(done_all) / static_cast<double>(all)) : kWidth;
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar += std::string(static_cast<std::size_t>(kWidth - fill), '-');
      std::snprintf(line, sizeof line, "\r%s [%s] %zu/%zu flights, %zu ok%s, %s elapsed, ETA %s\x1b[K", name.c_str(),
                    bar.c_str(), done_all, all, p.successes,
                    p.failed ? (", " + std::to_string(p.failed) + (p.failed == 1 ? " error" : " errors")).c_str() : "", clock(p.elapsed_s).c_str(),
                    final ? "0:00" : clock(eta).c_str());
      std::fputs(line, stderr);
      if (final) std::fputc('\n', stderr);
      std::fflush(stderr);
      return;
    }
    // Plain lines: about every 10 % or 30 s, and at the end.
    const std::size_t step = std::max<std::size_t>(1, p.total / 10);
    const bool changed = p.done != *last_done;
    const bool due = final || (changed && p.done < p.total &&
                               (p.elapsed_s - *last_print >= 30.0 || (p.done > 0 && p.done % step == 0)));
    if (!due) return;
    *last_print = p.elapsed_s;
    *last_done = p.done;
    std::snprintf(line, sizeof line, "%s: %zu/%zu flights, %zu successes%s, %s elapsed%s%s\n", name.c_str(), done_all,
                  all, p.successes, p.failed ? (", " + std::to_string(p.failed) + (p.failed == 1 ? " error" : " errors")).c_str() : "",
                  clock(p.elapsed_s).c_str(), final ? "" : ", ETA ", final ? "" : clock(eta).c_str());
    std::fputs(line, stderr);
    std::fflush(stderr);
  };
}

}  // namespace rmpcatch::campaign
