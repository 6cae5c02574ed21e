#include "rmpcatch/campaign/html_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rmpcatch/common/resources.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/campaign/replay.hpp"
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::campaign {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

using json = nlohmann::json;

/// Debian's libjs-three (scripts/setup.sh): the library, the orbit controls and the licence.
constexpr const char* kThreeDir = "/usr/share/javascript/three";
constexpr const char* kThreeLicence = "/usr/share/doc/libjs-three/copyright";

std::string asset(const char* name) {
  const auto r = resource(std::string("assets/report/") + name);
  if (!r) throw std::runtime_error(std::string("report asset assets/report/") + name + " not compiled in");
  return std::string(*r);
}

/// A results.csv / series.csv / log.csv cell as JSON: a number, null for nan or
/// an empty numeric field, else the text.
json cellValue(const std::string& s) {
  if (s == "nan" || s == "-nan") return nullptr;
  if (s.empty()) return "";
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end && *end == '\0') {
    if (!std::isfinite(v)) return nullptr;
    return v;
  }
  return s;
}

/// A number rounded to `digits` significant decimals, to keep the data files small.
json rounded(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  const double f = std::pow(10.0, decimals);
  return std::round(v * f) / f;
}

/// One line of a CSV file (RFC 4180 quotes; no newline inside a field).
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        out.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

CsvTable readTable(const std::string& path, bool refuse_truncated) {
  CsvTable t;
  try {
    t = readCsv(path);
  } catch (const std::exception& e) {
    const std::string m = e.what();
    throw ConfigError(m.rfind(path, 0) == 0 ? m : path + ": " + m);
  }
  if (refuse_truncated && t.truncated) {
    throw ConfigError(path + ": truncated (its last line has no newline: an interrupted write)");
  }
  return t;
}

json readJson(const std::string& path) {
  try {
    return readJsonFile(path);
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
}

/// The pilot of a campaign cell: pilot.kind, with the planner profile of the
/// rmp pilot when the campaign varies it ("rmp:thesis"); "all" without a pilot column.
std::string cellPilot(const CampaignInfo& c, const CampaignCell& cell) {
  const auto& k = c.key_columns;
  const auto pk = std::find(k.begin(), k.end(), "pilot.kind");
  if (pk == k.end()) return "all";
  std::string p = cell.key_values[static_cast<std::size_t>(pk - k.begin())];
  const auto pp = std::find(k.begin(), k.end(), "planner.profile");
  if (p == "rmp" && pp != k.end()) p += ":" + cell.key_values[static_cast<std::size_t>(pp - k.begin())];
  return p;
}

std::string keyValue(const CampaignInfo& c, const CampaignCell& cell, const char* key) {
  const auto& k = c.key_columns;
  const auto it = std::find(k.begin(), k.end(), key);
  return it == k.end() ? std::string() : cell.key_values[static_cast<std::size_t>(it - k.begin())];
}

struct Total {
  std::size_t n = 0, successes = 0, errors = 0, feasible = 0, successes_feasible = 0;
  bool has_feasibility = false;
  std::map<std::string, int> outcomes;
  void add(const CellStats& s) {
    n += s.n, successes += s.successes, errors += s.errors, feasible += s.feasible;
    successes_feasible += s.successes_feasible;
    has_feasibility = has_feasibility || s.has_feasibility;
    for (const auto& [o, k] : s.outcomes) outcomes[o] += k;
  }
  json toJson() const {
    const Interval ci = wilsonInterval(successes, n);
    json j = {{"n", n}, {"k", successes}, {"errors", errors}, {"lo", ci.lo}, {"hi", ci.hi}, {"outcomes", outcomes}};
    if (has_feasibility) {
      const Interval cf = wilsonInterval(successes_feasible, feasible);
      j["feasible"] = feasible, j["k_feasible"] = successes_feasible, j["lo_feasible"] = cf.lo, j["hi_feasible"] = cf.hi;
    }
    return j;
  }
};

/// Columns of results.csv the flight table shows (those present, in this order).
const std::vector<std::string> kTableColumns = {
    "outcome", "success", "sim_time_s", "time_to_catch_s", "capture_relative_speed_mps", "capture_horizontal_miss_m",
    "collision_relative_speed_mps", "feasible", "earliest_feasible_s", "mean_distance_m", "final_distance_m",
    "min_clearance_m", "settled_pixel_error_px", "valid_detection_fraction", "max_detection_gap_s", "detector", "error"};

/// Series columns a campaign flight's page plots.
const std::vector<std::string> kSeriesColumns = {"t_s", "mode", "pixel_error_px", "horizontal_error_m", "distance_m",
                                                 "altitude_m", "target_clearance_m", "u_px", "v_px"};

/// Log columns the replay and the time plots read (those present).
const std::vector<std::string> kLogColumns = {
    "t_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "qw", "qx", "qy", "qz", "tilt_deg",
    "ref_x_m", "ref_y_m", "ref_z_m", "thrust0_n", "thrust1_n", "thrust2_n", "thrust3_n", "thrust4_n", "thrust5_n",
    "target_x_m", "target_y_m", "target_z_m", "distance_m", "clearance_m", "mode", "det_valid", "det_u_px",
    "det_v_px", "est_x_m", "est_y_m", "est_z_m"};
const std::vector<std::string> kLogRequired = {"t_s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz",
                                               "target_x_m", "target_y_m", "target_z_m", "distance_m", "mode"};

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
}

/// `window.<var> = <json>;` (a script file: pages load data with <script src>,
/// which works from file:// where fetch() does not).
std::string dataScript(const char* var, const json& j) {
  return std::string("window.") + var + " = " + j.dump(-1, ' ', false, json::error_handler_t::replace) + ";\n";
}

namespace {

/// Cells, pilots, and (pilot, path, speed) totals for the speed curves.
void addCells(const CampaignInfo& c, const std::vector<CellStats>& st, json& j) {
  const bool has_speed = std::find(c.key_columns.begin(), c.key_columns.end(), "target.speed_mps") != c.key_columns.end();
  std::vector<std::string> pilots;
  std::map<std::string, Total> by_pilot;
  std::map<std::tuple<std::string, std::string, double>, Total> by_speed;
  json cells = json::array();
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const auto& cell = c.cells[i];
    const CellStats& s = st[i];
    const std::string pilot = cellPilot(c, cell);
    if (std::find(pilots.begin(), pilots.end(), pilot) == pilots.end()) pilots.push_back(pilot);
    by_pilot[pilot].add(s);
    json x = {{"name", cell.name}, {"pilot", pilot}, {"group", cell.group}, {"label", cell.label},
              {"success", successName(cell.success)}, {"key_values", cell.key_values}, {"flights", cell.flights},
              {"n", s.n}, {"k", s.successes}, {"errors", s.errors}, {"lo", s.ci.lo}, {"hi", s.ci.hi}};
    json outs = json::object();
    for (const auto& [o, k] : s.outcomes) outs[o] = k;
    x["outcomes"] = outs;
    if (s.has_feasibility) {
      const Interval cf = wilsonInterval(s.successes_feasible, s.feasible);
      x["feasible"] = s.feasible, x["k_feasible"] = s.successes_feasible, x["lo_feasible"] = cf.lo,
      x["hi_feasible"] = cf.hi;
    }
    if (!cell.thesis.success.empty()) x["thesis"] = cell.thesis.success;
    if (s.captures) {
      x["captures"] = s.captures, x["median_capture_speed_mps"] = rounded(s.median_capture_speed_mps, 3);
      x["captures_within_net"] = s.captures_within_net;
    }
    if (has_speed) {
      const std::string v = keyValue(c, cell, "target.speed_mps");
      char* end = nullptr;
      const double speed = std::strtod(v.c_str(), &end);
      if (end && *end == '\0' && std::isfinite(speed)) {
        x["speed"] = speed;
        by_speed[{pilot, keyValue(c, cell, "target.path"), speed}].add(s);
      }
    }
    cells.push_back(x);
  }
  j["cells"] = cells;
  json pj = json::array();
  for (const auto& p : pilots) {
    json t = by_pilot[p].toJson();
    t["name"] = p;
    pj.push_back(t);
  }
  j["pilots"] = pj;
  // Speed curves: one per (path, pilot) with at least two speeds.
  json curves = json::array();
  std::map<std::pair<std::string, std::string>, json> pts;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& [key, t] : by_speed) {
    const auto& [pilot, path, speed] = key;
    if (t.n == 0) continue;
    json p = t.toJson();
    p["speed"] = speed;
    if (!pts.count({path, pilot})) order.emplace_back(path, pilot);
    pts[{path, pilot}].push_back(p);
  }
  for (const auto& k : order) {
    if (pts[k].size() < 2) continue;
    curves.push_back({{"path", k.first}, {"pilot", k.second}, {"points", pts[k]}});
  }
  j["speed_curves"] = curves;
  j["net_radius_m"] = kNetRadiusM;
}

/// The flight table of a campaign: its columns, one row per flight, and which row each flight has.
struct FlightTable {
  json columns = json::array();
  json rows = json::array();
  std::map<std::pair<int, int>, std::size_t> row_of;
};

FlightTable flightTable(const CampaignInfo& c, const CsvTable& results, const std::vector<std::pair<int, int>>& keys) {
  FlightTable table;
  json& present = table.columns;
  json& rows = table.rows;
  std::map<std::pair<int, int>, std::size_t>& row_of = table.row_of;
  std::vector<std::string> cols = {"cell", "index", "seed"};
  for (const auto& k : c.key_columns) cols.push_back(k);
  for (const auto& k : kTableColumns) cols.push_back(k);
  std::vector<int> at;
  for (const auto& k : cols) {
    const int a = results.column(k);
    if (a < 0) continue;
    at.push_back(a);
    present.push_back(k);
  }
  present.push_back("pilot");

  // The table's rows, and which row each flight has.
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    json row = json::array();
    for (int a : at) {
      const std::string& v = results.rows[r][static_cast<std::size_t>(a)];
      // Names stay text (a cell called "2", a seed beyond 2^53 kept exact).
      const std::string& col = results.header[static_cast<std::size_t>(a)];
      row.push_back(col == "cell" || col == "seed" || col == "detector" || col == "error" || col == "outcome"
                        ? json(v)
                        : cellValue(v));
    }
    row.push_back(cellPilot(c, c.cells[static_cast<std::size_t>(keys[r].first)]));
    rows.push_back(row);
    row_of[keys[r]] = r;
  }

  return table;
}

/// The kSeriesColumns of series.csv line `f` (at `sat`, -1: absent) appended to
/// a flight's arrays `cur`: numbers rounded to 3 decimals, the mode as text.
void appendSeriesValues(const std::vector<std::string>& f, const std::vector<int>& sat, json& cur) {
  for (std::size_t k = 0; k < kSeriesColumns.size(); ++k) {
    const int a = sat[k];
    if (a < 0) continue;
    const std::string& v = f[static_cast<std::size_t>(a)];
    if (kSeriesColumns[k] == "mode") {
      cur[kSeriesColumns[k]].push_back(v);
    } else {
      const json x = cellValue(v);
      cur[kSeriesColumns[k]].push_back(x.is_number() ? rounded(x.get<double>(), 3) : json(nullptr));
    }
  }
}

/// One data file per flight of series.csv that has a results row; returns how many.
std::size_t writeSeriesPages(const std::string& dir, std::size_t ci, const CampaignInfo& c, const CsvTable& results,
                             const FlightTable& table, const fs::path& flights_dir) {
  const json& present = table.columns;
  const json& rows = table.rows;
  const std::map<std::pair<int, int>, std::size_t>& row_of = table.row_of;
  // Series (10 Hz), if the folder has series.csv: read line by line (a large
  // campaign's is hundreds of MB), one data file per recorded flight. A
  // flight's lines are contiguous (the campaign appends them in one write);
  // lines of a flight without a results row (an interrupted write) are skipped.
  const std::string spath = (fs::path(dir) / kSeriesFile).string();
  const int oc = results.column("outcome");
  if (!fs::exists(spath)) return 0;
std::ifstream in(spath, std::ios::binary);
  if (!in) throw ConfigError(spath + ": cannot be read");
  std::string line;
  std::vector<std::string> header;
  if (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    header = splitCsvLine(line);
  }
  auto column = [&header](const std::string& k) {
    const auto it = std::find(header.begin(), header.end(), k);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int sc = column("cell"), si = column("index");
  if (!header.empty() && (sc < 0 || si < 0)) throw ConfigError(spath + ": no cell/index columns");
  std::vector<int> sat;
  for (const auto& k : kSeriesColumns) sat.push_back(column(k));
  const fs::path cdir = flights_dir / ("c" + std::to_string(ci));
  const std::string replay_prefix = "rmpcatch replay " + shellWord(recordedPath(dir)) + " --flight ";
  std::pair<int, int> cur_key{-1, -1};
  json cur;
  std::set<std::pair<int, int>> written;
  auto flush = [&] {
    const auto it = row_of.find(cur_key);
    if (cur.is_null() || it == row_of.end()) return;
    const auto& cell = c.cells[static_cast<std::size_t>(cur_key.first)];
    const std::size_t r = it->second;
    const std::string name = cell.name + "." + std::to_string(cur_key.second);
    json fd = {{"kind", "series"}, {"id", "c" + std::to_string(ci) + "/" + name}, {"campaign", c.name},
               {"cell", cell.name}, {"index", cur_key.second}, {"columns", present}, {"row", rows[r]},
               {"series", cur}, {"scenario_file", cell.scenario_file}, {"key_columns", c.key_columns},
               {"replay_command", replay_prefix + name},
               {"key_values", cell.key_values},
               {"outcome", oc >= 0 ? results.rows[r][static_cast<std::size_t>(oc)] : ""}};
    if (written.empty()) fs::create_directories(cdir);
    writeText(cdir / (name + ".js"), dataScript("RMP_FLIGHT", fd));  // a later block of the same flight wins
    written.insert(cur_key);
  };
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof()) break;  // no newline: a truncated last line, dropped (as readCsv does)
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != header.size()) {
      throw ConfigError(spath + ": line " + std::to_string(line_no) + " has " + std::to_string(f.size()) +
                        " fields, the header " + std::to_string(header.size()));
    }
    const std::pair<int, int> key{c.cellIndex(f[static_cast<std::size_t>(sc)]),
                                  std::atoi(f[static_cast<std::size_t>(si)].c_str())};
    if (key != cur_key) {
      flush();
      cur_key = key;
      cur = json::object();
      for (const auto& k : kSeriesColumns) cur[k] = json::array();
    }
    appendSeriesValues(f, sat, cur);
  }
  flush();
  return written.size();
}

}  // namespace

/// A flight folder's data for its page (summary.json, log.csv and replay.csv
/// when present): `fd["log"]` is set when it has a log (a 3D replay).
json logFlightData(const std::string& dir, const std::string& id) {
  const std::string sp = (fs::path(dir) / "summary.json").string();
  json summary = readJson(sp);
  if (!summary.is_object() || !summary.contains("outcome")) throw ConfigError(sp + ": not a flight summary (no outcome)");
  // A seed beyond 2^53 stays exact as text (a JS number would round it).
  if (summary.contains("seed") && summary["seed"].is_number_unsigned()) {
    summary["seed"] = std::to_string(summary["seed"].get<std::uint64_t>());
  }
  json fd = {{"kind", "log"}, {"id", id}, {"dir", dir}, {"summary", summary}, {"net_radius_m", kNetRadiusM}};
  const std::string lp = (fs::path(dir) / "log.csv").string();
  if (!fs::exists(lp)) return fd;
  const CsvTable log = readTable(lp, true);
  for (const auto& k : kLogRequired) {
    if (log.column(k) < 0) throw ConfigError(lp + ": no column " + k + " (not a log.csv of rmpcatch run?)");
  }
  if (log.rows.empty()) throw ConfigError(lp + ": no samples");
  // At most ~12 000 samples in the page (a 2-minute flight at 100 Hz).
  const std::size_t stride = std::max<std::size_t>(1, (log.rows.size() + 11999) / 12000);
  json cols = json::object();
  for (const auto& k : kLogColumns) {
    const int a = log.column(k);
    if (a < 0) continue;
    json v = json::array();
    const bool quat = k.size() == 2 && k[0] == 'q';
    for (std::size_t r = 0; r < log.rows.size(); r += stride) {
      const json x = cellValue(log.rows[r][static_cast<std::size_t>(a)]);
      v.push_back(x.is_number() ? rounded(x.get<double>(), quat ? 5 : 3) : json(nullptr));
    }
    cols[k] = v;
  }
  fd["log"] = cols;
  fd["log_stride"] = stride;
  // replay.csv (10 Hz: plan, estimate and its covariance axes, decoys, the
  // target's attitude), when the folder has one; older folders have none and
  // replay without them.
  const std::string rp = (fs::path(dir) / "replay.csv").string();
  if (fs::exists(rp)) {
    const CsvTable rt = readTable(rp, true);
    if (rt.column("t_s") < 0) throw ConfigError(rp + ": no column t_s (not a replay.csv of rmpcatch run?)");
    json rc = json::object();
    for (std::size_t a = 0; a < rt.header.size(); ++a) {
      const bool quat = rt.header[a].rfind("target_q", 0) == 0;
      json v = json::array();
      for (const auto& row : rt.rows) {
        const json x = cellValue(row[a]);
        v.push_back(x.is_number() ? rounded(x.get<double>(), quat ? 5 : 3) : json(nullptr));
      }
      rc[rt.header[a]] = v;
    }
    fd["replay"] = rc;
  }
  // terrain.json (the heightfield the flight flew over), when the folder has one.
  const std::string tp = (fs::path(dir) / "terrain.json").string();
  if (fs::exists(tp)) fd["terrain"] = readJson(tp);
  return fd;
}

/// The flights the report flies again for a replay: up to `failures` failed
/// flights, one per cell in turn with the worst cell (lowest success rate)
/// first, then up to `successes` successful ones in the same order (what does
/// work in the cells that fail most), each cell's by flight index. Flights that
/// ended in error have no result and are never chosen. `failures` unset: one
/// per failing cell, at most kDefaultReplayFailures.
std::vector<std::pair<int, int>> replaySelection(const CampaignInfo& c, const std::vector<CellStats>& st,
                                                 const CsvTable& results, const std::vector<std::pair<int, int>>& keys,
                                                 std::optional<std::size_t> failures, std::size_t successes) {
  std::vector<std::size_t> order(c.cells.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rate = [&st](std::size_t i) { return st[i].n ? static_cast<double>(st[i].successes) / static_cast<double>(st[i].n) : 2.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rate(a) < rate(b); });
  const int sc = results.column("success");
  std::vector<std::vector<std::size_t>> failed(c.cells.size()), ok(c.cells.size());
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    if (isErrorRow(results, results.rows[r])) continue;
    const bool success = sc >= 0 && results.rows[r][static_cast<std::size_t>(sc)] == "1";
    (success ? ok : failed)[static_cast<std::size_t>(keys[r].first)].push_back(r);
  }
  // Within a cell by flight index, not by the row order (which is the order
  // flights finished in with --jobs > 1): the same flights whatever the jobs.
  auto byIndex = [&keys](std::size_t a, std::size_t b) { return keys[a].second < keys[b].second; };
  for (auto* v : {&failed, &ok}) {
    for (auto& cell : *v) std::sort(cell.begin(), cell.end(), byIndex);
  }
  std::vector<std::pair<int, int>> chosen;
  auto take = [&](std::vector<std::vector<std::size_t>>& from, std::size_t limit) {
    std::size_t taken = 0;
    for (std::size_t round = 0; taken < limit; ++round) {
      bool any = false;
      for (std::size_t cell : order) {
        if (round >= from[cell].size() || taken >= limit) continue;
        any = true;
        chosen.push_back(keys[from[cell][round]]);
        ++taken;
      }
      if (!any) break;
    }
  };
  if (!failures) {
    // The default: one failed flight per failing cell, worst cell first, up to the cap.
    std::size_t failing = 0;
    for (const auto& cell : failed) failing += cell.empty() ? 0 : 1;
    failures = std::min(kDefaultReplayFailures, failing);
  }
  take(failed, *failures);
  take(ok, successes);
  return chosen;
}

/// The replays of a campaign's flights: those asked for are flown again
/// (replay.hpp: each must reproduce its row), then every replay folder in
/// DIR/replays of this campaign (its record has the campaign's hash) gets a
/// flight page with the 3D replay, in place of the series page. Adds to `j`
/// which flights have one, the errors of those that could not be made, and
/// the command that makes the others'.
void addReplays(const std::string& dir, std::size_t ci, const CampaignInfo& c, const CsvTable& results,
                const std::vector<CellStats>& st, const std::vector<std::pair<int, int>>& keys,
                const FlightTable& table, const fs::path& flights_dir, const HtmlReportOptions& opt, HtmlReport& rep,
                json& j) {
  json errors = json::object();
  if (!opt.replay_failures || *opt.replay_failures || opt.replay_successes) {
    for (const auto& k : replaySelection(c, st, results, keys, opt.replay_failures, opt.replay_successes)) {
      const std::string id = c.cells[static_cast<std::size_t>(k.first)].name + "." + std::to_string(k.second);
      try {
        const ReplayResult r = replayCampaignFlight(dir, id, "", false, opt.lock);
        if (!r.reused) ++rep.reflown;
      } catch (const std::exception& e) {
        errors[id] = e.what();
        rep.replay_errors.push_back(e.what());
      }
    }
  }
  json ids = json::array();
  const fs::path rdir(replaysDir(dir));
  std::error_code ec;
  if (fs::is_directory(rdir, ec)) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(rdir, ec)) {
      if (e.is_directory() && e.path().filename().string()[0] != '.') names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    const fs::path cdir = flights_dir / ("c" + std::to_string(ci));
    for (const auto& name : names) {
      const fs::path folder = rdir / name;
      if (!fs::is_regular_file(folder / kReplayRecordFile) || !fs::is_regular_file(folder / "log.csv")) continue;
      const json record = readJson((folder / kReplayRecordFile).string());
      if (record.value("hash", "") != c.hash || record.value("flight", "") != name) continue;
      const std::size_t dot = name.rfind('.');
      const auto it = table.row_of.find({c.cellIndex(name.substr(0, dot)), std::atoi(name.c_str() + dot + 1)});
      if (it == table.row_of.end()) continue;
      json fd = logFlightData(folder.string(), "c" + std::to_string(ci) + "/" + name);
      fd["campaign_flight"] = {{"campaign", c.name}, {"campaign_dir", dir}, {"flight", name},
                               {"columns", table.columns}, {"row", table.rows[it->second]},
                               {"columns_compared", record.value("columns_compared", 0)},
                               {"command", record.value("command", "")}};
      fs::create_directories(cdir);
      if (!fs::exists(cdir / (name + ".js"))) ++rep.flight_pages;
      writeText(cdir / (name + ".js"), dataScript("RMP_FLIGHT", fd));
      ids.push_back(name);
      ++rep.replays;
    }
  }
  j["replays"] = ids;
  j["replay_errors"] = errors;
  // What this report asked for: null = the default (one failed flight per failing cell, up to the cap).
  j["replay_failures_asked"] = opt.replay_failures ? json(*opt.replay_failures) : json(nullptr);
  j["replay_default_cap"] = kDefaultReplayFailures;
  j["replay_command"] = "rmpcatch replay " + shellWord(recordedPath(dir)) + " --flight ";
}

/// One campaign folder: its overview data, and one data file per flight with series.
json campaignData(const std::string& dir, std::size_t ci, const fs::path& flights_dir, const HtmlReportOptions& opt,
                  HtmlReport& rep) {
  const std::string cj = (fs::path(dir) / kCampaignFile).string();
  const json root = readJson(cj);
  CampaignInfo c;
  try {
    c = campaignInfoFromJson(root.at("campaign"));
  } catch (const std::exception& e) {
    throw ConfigError(cj + ": " + e.what());
  }
  const std::string rpath = (fs::path(dir) / kResultsFile).string();
  if (!fs::exists(rpath)) throw ConfigError(rpath + ": missing (not a campaign results folder?)");
  const CsvTable results = readTable(rpath, false);
  std::vector<CellStats> st;
  try {
    st = cellStats(c, results);
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
  const auto keys = rowKeys(c, results, rpath);

  json j;
  j["name"] = c.name;
  j["description"] = c.description;
  j["dir"] = dir;
  j["key_columns"] = c.key_columns;
  j["expected_flights"] = c.flightCount();
  j["truncated_results"] = results.truncated;
  json runs = json::array();
  for (const auto& r : root.value("runs", json::array())) {
    runs.push_back({{"command", r.value("command", "")}, {"commit", r.value("commit", "")},
                    {"started_utc", r.value("started_utc", "")}});
  }
  j["runs"] = runs;

  addCells(c, st, j);
  const FlightTable table = flightTable(c, results, keys);
  j["columns"] = table.columns;
  const std::size_t pages = writeSeriesPages(dir, ci, c, results, table, flights_dir);
  rep.flight_pages += pages;
  j["rows"] = table.rows;
  j["has_series"] = pages > 0;
  j["flight_prefix"] = "c" + std::to_string(ci) + "/";
  rep.flight_rows += results.rows.size();
  addReplays(dir, ci, c, results, st, keys, table, flights_dir, opt, rep, j);
  return j;
}

/// One `rmpcatch run` folder: its entry in the index and its flight data file (with the log).
json runData(const std::string& dir, std::size_t ri, const fs::path& flights_dir, HtmlReport& rep) {
  const std::string id = "r" + std::to_string(ri);
  const json fd = logFlightData(dir, id);
  const json& summary = fd["summary"];
  json entry = {{"id", id}, {"dir", dir}, {"outcome", summary.value("outcome", "")},
                {"scenario", summary.value("scenario", "")}, {"pilot", summary.value("pilot", "")},
                {"sim_time_s", summary.value("sim_time_s", 0.0)}, {"seed", summary.contains("seed") ? summary["seed"] : json()},
                {"has_log", fd.contains("log")}};
  if (fd.contains("log")) ++rep.replays;
  writeText(flights_dir / (id + ".js"), dataScript("RMP_FLIGHT", fd));
  ++rep.flight_pages;
  ++rep.flight_rows;
  return entry;
}

std::string page(const char* title, const std::string& head_scripts, const char* body_js) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  h += title;
  h += "</title>\n<style>\n" + asset("report.css") + "</style>\n";
  // Errors of the page itself go into the DOM, where a test (and a reader) sees them.
  h += "<script>\nwindow.RMP_ERRORS=[];window.onerror=function(m,s,l){window.RMP_ERRORS.push(m+' ('+s+':'+l+')');"
       "var e=document.getElementById('errors');if(e){e.textContent=window.RMP_ERRORS.join('\\n');e.hidden=false;}};\n"
       "</script>\n";
  h += head_scripts;
  h += "</head><body>\n<pre id=\"errors\" hidden></pre>\n<div id=\"app\">loading…</div>\n<script>\n" +
       asset("common.js") + "\n" + asset(body_js) + "</script>\n</body></html>\n";
  return h;
}

}  // namespace

std::string defaultHtmlDir(const std::string& results_dir) { return (fs::path(results_dir) / "report").string(); }

HtmlReport writeHtmlReport(const std::vector<std::string>& dirs, const std::string& site, const HtmlReportOptions& opt) {
  if (dirs.empty()) throw ConfigError("report --html: no folder given");
  // "out/" and "out/." name the folder out (its staging folder goes beside it, not into it).
  fs::path out = fs::path(site).lexically_normal();
  if (out.filename().empty() || out.filename() == ".") out = out.parent_path();
  if (out.empty() || out.filename() == "..") throw ConfigError(site + ": not a folder name for the report");
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw ConfigError(site + ": exists and is not a folder");
    if (!fs::exists(out / kHtmlReportMarker) && !folderIsEmpty(site)) {
      throw ConfigError(site + ": not an HTML report folder (no " + std::string(kHtmlReportMarker) +
                        "); the report writes only its own folder: choose another");
    }
  }
  // Check every input before writing anything.
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw ConfigError(d + ": not a folder");
    if (!fs::exists(fs::path(d) / kCampaignFile) && !fs::exists(fs::path(d) / "summary.json")) {
      throw ConfigError(d + ": not a campaign results folder (no campaign.json) nor a flight folder (no summary.json)");
    }
  }
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(parent);
  const fs::path stage = parent / ("." + out.filename().string() + ".staging-" + std::to_string(::getpid()));
  fs::remove_all(stage);
  fs::create_directories(stage / "data" / "flights");
  HtmlReport rep;
  rep.dir = site;
  try {
    json index = {{"campaigns", json::array()}, {"flights", json::array()}};
    std::size_t ci = 0, ri = 0;
    for (const auto& d : dirs) {
      if (fs::exists(fs::path(d) / kCampaignFile)) {
        index["campaigns"].push_back(campaignData(d, ci++, stage / "data" / "flights", opt, rep));
      } else {
        index["flights"].push_back(runData(d, ri++, stage / "data" / "flights", rep));
      }
    }
    rep.campaigns = ci;
    index["generated_utc"] = utcNow();
    writeText(stage / "data" / "index.js", dataScript("RMP_INDEX", index));
    writeText(stage / "index.html", page("rmpcatch report", "<script src=\"data/index.js\"></script>\n", "index.js"));
    // three.js from Debian, beside the page with its licence (file:// loads it; nothing from the network).
    const fs::path three = fs::path(kThreeDir) / "three.min.js";
    const fs::path orbit = fs::path(kThreeDir) / "examples/js/controls/OrbitControls.js";
    std::string vendor;
    if (fs::exists(three) && fs::exists(orbit)) {
      fs::create_directories(stage / "vendor");
      fs::copy_file(three, stage / "vendor" / "three.min.js");
      fs::copy_file(orbit, stage / "vendor" / "OrbitControls.js");
      if (fs::exists(kThreeLicence)) fs::copy_file(kThreeLicence, stage / "vendor" / "three-LICENSE.txt");
      vendor = "<script src=\"vendor/three.min.js\"></script>\n<script src=\"vendor/OrbitControls.js\"></script>\n";
    } else if (rep.replays) {
      rep.warning = "three.js (Debian libjs-three, scripts/setup.sh) not found in " + std::string(kThreeDir) +
                    ": flight pages have no 3D replay";
    }
    writeText(stage / "flight.html", page("rmpcatch flight", vendor, "flight.js"));
    writeText(stage / kHtmlReportMarker, "written by rmpcatch report --html; replaced whole by the next report\n");
    // Swap into place: the old report (ours, checked above) goes only once the new one is whole.
    const fs::path old = parent / ("." + out.filename().string() + ".old-" + std::to_string(::getpid()));
    if (fs::exists(out)) fs::rename(out, old);
    fs::rename(stage, out);
    fs::remove_all(old);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(stage, ec);
    throw;
  }
  return rep;
}

}  // namespace rmpcatch::campaign
