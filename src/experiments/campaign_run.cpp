// Flying a campaign: worker threads (each with its own FlightResources, kept
// across flights), one writer appending results.csv / series.csv under a
// mutex, resume and shards, the progress display and the plots script.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "rmpcatch/experiments/campaign.hpp"
#include "rmpcatch/experiments/campaign_results.hpp"
#include "rmpcatch/experiments/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::experiments {

namespace {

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

}  // namespace

CampaignRunResult runCampaign(const Campaign& camp, const CampaignRunOptions& opt) {
  const CampaignInfo& info = camp.info;
  if (opt.out_dir.empty()) throw std::runtime_error("campaign: no output folder");
  if (opt.jobs < 1) throw ConfigError("--jobs: must be at least 1, got " + std::to_string(opt.jobs));
  const fs::path dir(opt.out_dir);
  const std::string results_path = (dir / kResultsFile).string();
  const std::string series_path = (dir / kSeriesFile).string();
  const std::string json_path = (dir / kCampaignFile).string();

  nlohmann::json doc;
  const bool existing = fs::exists(dir) && !fs::is_empty(dir);
  if (existing && !opt.resume) {
    throw std::runtime_error(opt.out_dir + ": results folder is not empty; pass --resume to continue it or choose "
                             "another --out (results are never overwritten)");
  }
  if (existing) {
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
  } else {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(opt.out_dir + ": cannot create (" + ec.message() + ")");
    doc["campaign"] = campaignInfoJson(info);
    doc["shard"] = shardText(opt.shard);
    doc["runs"] = nlohmann::json::array();
  }

  // What is already recorded. A truncated last line is an interrupted write:
  // cut it off so appending continues on a line boundary.
  CampaignRunResult result;
  std::set<std::pair<int, int>> done;
  {
    const CsvTable res = readCsv(results_path);
    if (res.truncated) fs::resize_file(results_path, res.complete_bytes);
    if (!res.header.empty() && res.header != resultsHeader(info)) {
      throw std::runtime_error(results_path + ": header differs from this campaign's columns");
    }
    for (const auto& k : rowKeys(info, res, results_path)) {
      if (!done.insert(k).second) {
        throw std::runtime_error(results_path + ": flight " + info.cells[static_cast<std::size_t>(k.first)].name + "#" +
                                 std::to_string(k.second) + " recorded twice");
      }
    }
    reconcileSeries(series_path, info, done);
    result.progress.already_done = done.size();
    const int sc = res.column("success");
    for (const auto& r : res.rows) result.progress.successes += sc >= 0 && r[static_cast<std::size_t>(sc)] == "1";
  }

  nlohmann::json run;
  run["command"] = opt.command;
  run["commit"] = gitCommit();
  run["shard"] = shardText(opt.shard);
  run["jobs"] = opt.jobs;
  run["started_utc"] = utcNow();
  doc["runs"].push_back(run);
  writeFileAtomic(json_path, doc.dump(2) + "\n");

  std::vector<FlightRef> todo;
  for (const auto& f : campaignFlights(info)) {
    if (opt.shard.contains(f.global) && !done.count({f.cell, f.index})) todo.push_back(f);
  }

  AppendFile results_file(results_path);
  AppendFile series_file(series_path);
  if (fs::file_size(results_path) == 0) results_file.append(csvLine(resultsHeader(info)));
  if (fs::file_size(series_path) == 0) series_file.append(csvLine(seriesHeader()));

  // Workers copy scenarios from here: no YAML nodes shared between threads.
  std::vector<ScenarioParams> scenarios = camp.scenarios;
  for (auto& s : scenarios) s.config = Config();

  std::mutex mu;
  std::condition_variable cv;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  CampaignProgress& prog = result.progress;
  prog.total = todo.size();
  int finished_workers = 0;
  std::string write_error;
  const auto t0 = std::chrono::steady_clock::now();

  auto worker = [&]() {
    FlightResources resources;  // one renderer per worker, re-bound per flight
    FlightOptions fo;
    fo.keep_series = true;
    while (!stop.load() && !(opt.cancel && opt.cancel->load())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) break;
      const FlightRef& f = todo[i];
      ScenarioParams sp = scenarios[static_cast<std::size_t>(f.cell)];
      sp.seed = f.seed;
      FlightMetrics m;
      try {
        m = runFlight(sp, fo, &resources);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lk(mu);
        ++prog.failed;
        if (result.first_error.empty()) {
          result.first_error = info.cells[static_cast<std::size_t>(f.cell)].name + "#" + std::to_string(f.index) +
                               ": " + e.what();
        }
        cv.notify_all();
        continue;
      }
      const std::string series = seriesLines(info, f, m);
      const std::string row = csvLine(resultsRow(info, f, m));
      const bool ok = flightSucceeded(info.cells[static_cast<std::size_t>(f.cell)].success, m.outcome);
      std::lock_guard<std::mutex> lk(mu);
      try {
        // Series first: a row in results.csv means the flight is complete.
        series_file.append(series);
        results_file.append(row);
      } catch (const std::exception& e) {
        if (write_error.empty()) write_error = e.what();
        stop = true;
        cv.notify_all();
        break;
      }
      ++prog.done;
      prog.successes += ok ? 1 : 0;
      if (opt.stop_after && prog.done >= opt.stop_after) stop = true;
      cv.notify_all();
    }
    std::lock_guard<std::mutex> lk(mu);
    ++finished_workers;
    cv.notify_all();
  };

  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lk(mu);
    const auto period = std::chrono::duration<double>(opt.progress_period_s);
    while (finished_workers < jobs) {
      cv.wait_for(lk, period);
      if (opt.on_progress) {
        prog.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const CampaignProgress snap = prog;
        lk.unlock();
        opt.on_progress(snap, false);
        lk.lock();
      }
    }
  }
  for (auto& t : threads) t.join();
  prog.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.on_progress) opt.on_progress(prog, true);
  if (!write_error.empty()) throw std::runtime_error(write_error);

  writeSummary(opt.out_dir);
  const bool complete = prog.done + prog.failed == prog.total;
  result.cancelled = !complete && opt.cancel && opt.cancel->load();
  if (opt.plots && opt.shard.whole() && complete) result.plots_warning = runPlotsScript(opt.out_dir, opt.quiet);
  return result;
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
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string cmd = quote(python) + " " + quote(script) + (quiet ? " -q " : " ") + quote(dir);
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
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done + p.failed) / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done - p.failed) / rate : -1.0;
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
                    p.failed ? (", " + std::to_string(p.failed) + " failed").c_str() : "", clock(p.elapsed_s).c_str(),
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
                  all, p.successes, p.failed ? (", " + std::to_string(p.failed) + " failed").c_str() : "",
                  clock(p.elapsed_s).c_str(), final ? "" : ", ETA ", final ? "" : clock(eta).c_str());
    std::fputs(line, stderr);
    std::fflush(stderr);
  };
}

}  // namespace rmpcatch::experiments
