// results.csv / series.csv / campaign.json: formats, reading, statistics,
// summary.md and merging shard folders.
#include "rmpcatch/campaign/campaign_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::campaign {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

// The mode columns of folders written before the pilots' own (CampaignInfo::
// legacy_mode_columns): mode index 0..4 of whichever pilot flew.
const char* const kLegacyModeColumns[] = {"time_follow_s", "time_catch_s", "time_recover_s",
                                          "time_prevent_ground_crash_s", "time_recover_distance_s"};

std::string readWhole(const std::string& path) {
  std::string text;
  return readWholeFile(path, text) ? text : std::string();  // missing file: an empty table
}

double toDouble(const std::string& s) {
  if (s.empty() || s == "nan") return kNaN;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  return (end && *end == '\0') ? x : kNaN;
}

std::string fmt(double x, int decimals) { return std::isfinite(x) ? formatFixed(x, decimals) : "–"; }

/// Mean of the finite values (NaN when there are none).
struct Mean {
  double sum = 0.0;
  std::size_t n = 0;
  void add(double x) {
    if (std::isfinite(x)) sum += x, ++n;
  }
  double value() const { return n ? sum / static_cast<double>(n) : kNaN; }
};

/// The standard output of `argv` (found on PATH, spawned without a shell, its
/// stderr to /dev/null), or "" when it cannot run or exits non-zero.
std::string commandOutput(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return "";
  posix_spawn_file_actions_t fa;
  ::posix_spawn_file_actions_init(&fa);
  ::posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  ::posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  ::posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  std::string out;
  if (spawned == 0) {
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
      if (n > 0) out.append(buf, static_cast<std::size_t>(n));
      else if (errno != EINTR) break;
    }
  }
  ::close(fds[0]);
  if (spawned != 0) return "";
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) && WEXITSTATUS(st) == 0 ? out : "";
}

std::string mdEscape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string percent(double x) { return std::isfinite(x) ? fmt(100.0 * x, 0) + " %" : "–"; }

}  // namespace

Interval wilsonInterval(std::size_t k, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

// --- CSV ---------------------------------------------------------------------

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csvField(fields[i]);
  return line + "\n";
}

CsvTable readCsv(const std::string& path) {
  CsvTable t;
  const std::string text = readWhole(path);
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  std::size_t line_no = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      fields.push_back(std::move(field));
      field.clear();
      ++line_no;
      if (!fields.empty() && !fields.back().empty() && fields.back().back() == '\r') fields.back().pop_back();
      if (t.header.empty()) {
        t.header = std::move(fields);
      } else if (fields.size() != t.header.size()) {
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + " has " + std::to_string(fields.size()) +
                                 " fields, the header " + std::to_string(t.header.size()));
      } else {
        t.rows.push_back(std::move(fields));
      }
      fields.clear();
      t.complete_bytes = i + 1;
    } else {
      field += c;
    }
  }
  t.truncated = t.complete_bytes < text.size();
  return t;
}

// --- rows --------------------------------------------------------------------

std::string modeColumn(const std::string& mode) { return "time_in_mode_s." + mode; }

// The engagement's columns (CampaignInfo::engagement_columns; docs/METRICS.md
// "Engagement", "Net physics", "Cue"), in this order (engagementCells).
constexpr const char* kEngagementColumns[] = {
    "net_entry_time_s", "capture_impulse_ns", "capture_altitude_loss_m", "capture_peak_tilt_deg",
    "net_retention_s", "cue_first_designation_s", "cue_designated_target_fraction", "cue_target_at_handover",
    "engagement_phase", "top_speed_mps", "launch_s", "handover_s", "handover_on_camera", "capture_s",
    "cue_to_capture_s", "touchdown_s", "time_to_land_s", "touchdown_speed_mps", "touchdown_vertical_speed_mps",
    "pad_error_m", "max_speed_mps", "released_s", "release_mass_estimate_kg", "release_rule"};

void engagementCells(const FlightMetrics& m, std::vector<std::string>& r) {
  const auto& e = m.engagement_record;
  const bool on = m.engagement;
  auto put = [&](double x) { r.push_back(formatNumber(x)); };
  put(m.net_entry_time_s);
  put(m.capture_impulse_ns);
  put(m.capture_altitude_loss_m);
  put(m.capture_peak_tilt_deg);
  put(m.net_retention_s);
  put(m.cue ? m.cue_first_designation_s : kNaN);
  put(m.cue ? m.cue_designated_target_fraction : kNaN);
  r.push_back(m.cue && m.cue_target_at_handover >= 0 ? std::to_string(m.cue_target_at_handover) : "nan");
  r.push_back(on ? m.engagement_phase : "");
  put(on ? e.top_speed_mps : kNaN);
  put(on ? e.launch_s : kNaN);
  put(on ? e.handover_s : kNaN);
  r.push_back(on && !std::isnan(e.handover_s) ? (e.handover_on_camera ? "1" : "0") : "nan");
  put(on ? e.capture_s : kNaN);
  put(on ? e.capture_s - e.first_designation_s : kNaN);
  put(on ? e.touchdown_s : kNaN);
  put(on ? e.touchdown_s - e.capture_s : kNaN);
  put(on ? e.touchdown_speed_mps : kNaN);
  put(on ? e.touchdown_vertical_speed_mps : kNaN);
  put(on ? e.pad_error_m : kNaN);
  put(m.max_speed_mps);
  put(on ? e.released_s : kNaN);
  put(on ? e.release_mass_estimate_kg : kNaN);
  r.push_back(on ? flight::releaseRuleName(e.release_rule) : "");
}

std::vector<std::string> resultsHeader(const CampaignInfo& c) {
  std::vector<std::string> h = {"cell", "index", "seed"};
  for (const auto& k : c.key_columns) h.push_back(k);
  for (const char* k : {"outcome", "success", "sim_time_s", "physics_steps", "time_to_catch_s",
                        "capture_relative_speed_mps", "capture_horizontal_miss_m", "collision_relative_speed_mps",
                        "feasible", "earliest_feasible_s"}) {
    h.push_back(k);
  }
  if (c.legacy_mode_columns) {
    for (const char* k : kLegacyModeColumns) h.push_back(k);
  }
  for (const std::string& m : c.modes) h.push_back(modeColumn(m));
  for (const char* k : {"mean_pixel_error_px", "settled_pixel_error_px", "mean_horizontal_error_m",
                        "settled_horizontal_error_m", "mean_distance_m", "settled_distance_m", "final_distance_m",
                        "min_clearance_m", "min_target_clearance_m", "max_detection_gap_s",
                        "valid_detection_fraction", "plan_error_0p5s_m", "plan_error_1s_m",
                        "tracking_rms_vs_active_plan_m", "accel_cmd_vs_achieved_rms_mps2", "time_at_limit_s",
                        "max_planned_accel_mps2", "max_planned_up_accel_mps2", "planned_outside_envelope_fraction",
                        "decoy_frames",
                        // Domain randomisation: what each flight drew (nan when off).
                        "rand_mass_scale", "rand_inertia_scale_x", "rand_inertia_scale_y", "rand_inertia_scale_z",
                        "rand_thrust_scale_0", "rand_thrust_scale_1", "rand_thrust_scale_2", "rand_thrust_scale_3",
                        "rand_thrust_scale_4", "rand_thrust_scale_5", "rand_motor_tau_scale", "rand_camera_tilt_deg",
                        "rand_camera_tilt_azimuth_deg"}) {
    h.push_back(k);
  }
  if (c.engagement_columns) {
    for (const char* k : kEngagementColumns) h.push_back(k);
  }
  for (const char* k : {// Last, in this order (errorRow, upgradeResultsTable).
                        "detector", "wall_time_s", "error"}) {
    h.push_back(k);
  }
  return h;
}

std::vector<std::string> seriesHeader() {
  return {"cell", "index", "t_s", "mode", "pixel_error_px", "horizontal_error_m", "distance_m",
          "altitude_m", "target_clearance_m", "u_px", "v_px"};
}

bool flightSucceeded(SuccessCriterion c, Outcome o) {
  switch (c) {
    case SuccessCriterion::kFollowed: return o == Outcome::kFollowed;
    case SuccessCriterion::kCaught: return o == Outcome::kCaught;
    case SuccessCriterion::kLanded: return o == Outcome::kLanded;
    case SuccessCriterion::kNotCrashed:
      return o != Outcome::kCrashed && o != Outcome::kDiverged && o != Outcome::kError && o != Outcome::kCollision;
  }
  return false;
}

std::vector<std::string> resultsRow(const CampaignInfo& c, const FlightRef& f, const FlightMetrics& m) {
  const CampaignCell& cell = c.cells[static_cast<std::size_t>(f.cell)];
  // "Settled" values: the second half of the flight (the thesis reads where the
  // errors settle off Figs. 4.4-4.8), from the 10 Hz series.
  Mean pix, hor, dist;
  double min_target = kNaN;
  for (const auto& s : m.series) {
    if (!(min_target <= s.target_clearance_m)) min_target = s.target_clearance_m;
    if (s.t_s < 0.5 * m.sim_time_s) continue;
    pix.add(s.pixel_error_px), hor.add(s.horizontal_error_m), dist.add(s.distance_m);
  }
  std::vector<std::string> r = {cell.name, std::to_string(f.index), std::to_string(f.seed)};
  for (const auto& v : cell.key_values) r.push_back(v);
  r.push_back(outcomeName(m.outcome));
  r.push_back(flightSucceeded(cell.success, m.outcome) ? "1" : "0");
  r.push_back(formatNumber(m.sim_time_s));
  r.push_back(std::to_string(m.physics_steps));
  r.push_back(formatNumber(m.time_to_catch_s));
  r.push_back(formatNumber(m.capture_relative_speed_mps));
  r.push_back(formatNumber(m.capture_horizontal_miss_m));
  r.push_back(formatNumber(m.collision_relative_speed_mps));
  r.push_back(m.feasibility_known ? (m.feasible ? "1" : "0") : "nan");
  r.push_back(formatNumber(m.earliest_feasible_s));
  if (c.legacy_mode_columns) throw std::logic_error("results.csv: no new rows in the legacy mode columns");
  // The flight's pilot's own modes; nan in the columns of other pilots' modes.
  for (const std::string& mode : c.modes) {
    const auto it = std::find(m.mode_names.begin(), m.mode_names.end(), mode);
    r.push_back(formatNumber(it == m.mode_names.end() ? kNaN : m.time_in_mode_s[static_cast<std::size_t>(it - m.mode_names.begin())]));
  }
  for (double x : {m.mean_pixel_error_px, pix.value(), m.mean_horizontal_error_m, hor.value(), m.mean_distance_m,
                   dist.value(), m.final_distance_m, m.min_ground_clearance_m, min_target, m.max_detection_gap_s,
                   m.valid_detection_fraction, m.plan_error_0p5s_m, m.plan_error_1s_m, m.tracking_rms_vs_active_plan_m,
                   m.accel_cmd_vs_achieved_rms_mps2, m.time_at_limit_s, m.max_planned_accel_mps2,
                   m.max_planned_up_accel_mps2, m.planned_outside_envelope_fraction}) {
    r.push_back(formatNumber(x));
  }
  r.push_back(std::to_string(m.decoy_frames));
  {
    const flight::RandomDraw& d = m.random_draw;
    auto put = [&](double x) { r.push_back(formatNumber(m.randomized ? x : kNaN)); };
    put(d.physics.mass_scale);
    for (int i = 0; i < 3; ++i) put(d.physics.inertia_scale[i]);
    for (double t : d.physics.thrust_scale) put(t);
    put(d.physics.motor_tau_scale);
    put(d.camera_tilt_rad * 180.0 / M_PI);
    put(d.camera_tilt_azimuth_rad * 180.0 / M_PI);
  }
  if (c.engagement_columns) engagementCells(m, r);
  r.push_back(m.detector);
  r.push_back(formatNumber(m.wall_time_s));
  r.push_back("");  // error
  return r;
}

std::vector<std::string> errorRow(const CampaignInfo& c, const FlightRef& f, const std::string& message,
                                  double wall_time_s) {
  const CampaignCell& cell = c.cells[static_cast<std::size_t>(f.cell)];
  std::vector<std::string> r = {cell.name, std::to_string(f.index), std::to_string(f.seed)};
  for (const auto& v : cell.key_values) r.push_back(v);
  r.push_back(outcomeName(Outcome::kError));
  r.push_back("0");
  // Nothing was measured: every column up to detector, wall_time_s and error.
  const std::size_t measured = resultsHeader(c).size() - r.size() - 3;
  for (std::size_t i = 0; i < measured; ++i) r.push_back(formatNumber(kNaN));
  r.push_back("");  // detector
  r.push_back(formatNumber(wall_time_s));
  std::string line = message.empty() ? std::string("unknown error") : message;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::replace(line.begin(), line.end(), '\r', ' ');
  r.push_back(line);
  return r;
}

bool upgradeResultsTable(const CampaignInfo& c, CsvTable& t) {
  std::vector<std::string> before = resultsHeader(c);
  before.pop_back();  // the error column came last
  if (t.header != before) return false;
  t.header.push_back("error");
  for (auto& r : t.rows) r.push_back("");
  return true;
}

bool isErrorRow(const CsvTable& t, const std::vector<std::string>& row) {
  const int oc = t.column("outcome");
  return oc >= 0 && row[static_cast<std::size_t>(oc)] == outcomeName(Outcome::kError);
}

std::string seriesLines(const CampaignInfo& c, const FlightRef& f, const FlightMetrics& m) {
  const std::string prefix = csvField(c.cells[static_cast<std::size_t>(f.cell)].name) + "," + std::to_string(f.index) + ",";
  std::string out;
  out.reserve(m.series.size() * 96);
  for (const auto& s : m.series) {
    out += prefix;
    out += formatNumber(s.t_s) + ",";
    if (s.mode >= 0 && s.mode < static_cast<int>(m.mode_names.size())) out += m.mode_names[static_cast<std::size_t>(s.mode)];
    for (double x : {s.pixel_error_px, s.horizontal_error_m, s.distance_m, s.altitude_m, s.target_clearance_m,
                     s.u_px, s.v_px}) {
      out += "," + formatNumber(x);
    }
    out += "\n";
  }
  return out;
}

// --- campaign.json -----------------------------------------------------------

nlohmann::json campaignInfoJson(const CampaignInfo& c) {
  nlohmann::json j;
  j["name"] = c.name;
  j["description"] = c.description;
  j["file"] = recordedPath(c.file);
  j["seed"] = std::to_string(c.seed);  // as text: JSON readers may lose 64-bit integers
  j["common_seeds"] = c.common_seeds;
  j["hash"] = c.hash;
  j["key_columns"] = c.key_columns;
  if (!c.legacy_mode_columns) j["modes"] = c.modes;
  if (c.engagement_columns) j["engagement_columns"] = true;  // absent before (and in every other campaign)
  j["plots"] = c.plots;
  j["flights"] = c.flightCount();
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& cell : c.cells) {
    nlohmann::json x;
    x["name"] = cell.name;
    x["group"] = cell.group;
    x["label"] = cell.label;
    x["flights"] = cell.flights;
    if (cell.seed) x["seed"] = std::to_string(*cell.seed);  // as text, as the campaign's
    x["success"] = successName(cell.success);
    x["scenario_file"] = recordedPath(cell.scenario_file);
    x["key_values"] = cell.key_values;
    x["image_width_px"] = cell.image_width_px;
    x["image_height_px"] = cell.image_height_px;
    x["duration_s"] = cell.duration_s;
    nlohmann::json th = nlohmann::json::object();
    if (!cell.thesis.success.empty()) th["success"] = cell.thesis.success;
    if (!cell.thesis.pixel_error_px.empty()) th["pixel_error_px"] = cell.thesis.pixel_error_px;
    if (!cell.thesis.horizontal_error_m.empty()) th["horizontal_error_m"] = cell.thesis.horizontal_error_m;
    if (!cell.thesis.distance_m.empty()) th["distance_m"] = cell.thesis.distance_m;
    if (!cell.thesis.note.empty()) th["note"] = cell.thesis.note;
    x["thesis"] = th;
    cells.push_back(x);
  }
  j["cells"] = cells;
  return j;
}

CampaignInfo campaignInfoFromJson(const nlohmann::json& j) {
  CampaignInfo c;
  try {
    c.name = j.at("name").get<std::string>();
    c.description = j.value("description", "");
    c.file = j.value("file", "");
    c.seed = std::stoull(j.at("seed").get<std::string>());
    c.common_seeds = j.value("common_seeds", false);
    c.hash = j.at("hash").get<std::string>();
    c.key_columns = j.at("key_columns").get<std::vector<std::string>>();
    c.legacy_mode_columns = !j.contains("modes");
    if (!c.legacy_mode_columns) c.modes = j.at("modes").get<std::vector<std::string>>();
    c.engagement_columns = j.value("engagement_columns", false);
    c.plots = j.at("plots").get<std::map<std::string, std::vector<std::string>>>();
    for (const auto& x : j.at("cells")) {
      CampaignCell cell;
      cell.name = x.at("name").get<std::string>();
      cell.group = x.value("group", "");
      cell.label = x.value("label", cell.name);
      cell.flights = x.at("flights").get<int>();
      if (x.contains("seed")) cell.seed = std::stoull(x.at("seed").get<std::string>());
      const std::string s = x.at("success").get<std::string>();
      cell.success = s == "caught"        ? SuccessCriterion::kCaught
                     : s == "not_crashed" ? SuccessCriterion::kNotCrashed
                     : s == "landed"      ? SuccessCriterion::kLanded
                                          : SuccessCriterion::kFollowed;
      cell.scenario_file = x.value("scenario_file", "");
      cell.key_values = x.at("key_values").get<std::vector<std::string>>();
      cell.image_width_px = x.value("image_width_px", 2048);
      cell.image_height_px = x.value("image_height_px", 1536);
      cell.duration_s = x.value("duration_s", 0.0);
      const auto& th = x.at("thesis");
      cell.thesis.success = th.value("success", "");
      cell.thesis.pixel_error_px = th.value("pixel_error_px", "");
      cell.thesis.horizontal_error_m = th.value("horizontal_error_m", "");
      cell.thesis.distance_m = th.value("distance_m", "");
      cell.thesis.note = th.value("note", "");
      c.cells.push_back(std::move(cell));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("campaign.json: malformed (") + e.what() + ")");
  }
  return c;
}

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readWhole(path);
  if (text.empty()) throw std::runtime_error(path + ": missing or empty (not a campaign results folder?)");
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": malformed JSON (" + e.what() + ")");
  }
}

std::vector<std::pair<int, int>> rowKeys(const CampaignInfo& c, const CsvTable& results, const std::string& what) {
  const int cc = results.column("cell"), ic = results.column("index");
  if (!results.rows.empty() && (cc < 0 || ic < 0)) throw std::runtime_error(what + ": no cell/index columns");
  std::vector<std::pair<int, int>> keys;
  std::map<std::pair<int, int>, std::size_t> first_row;  // a flight recorded twice is refused, never counted twice
  for (const auto& r : results.rows) {
    const int ci = c.cellIndex(r[static_cast<std::size_t>(cc)]);
    if (ci < 0) throw std::runtime_error(what + ": cell '" + r[static_cast<std::size_t>(cc)] + "' is not in the campaign");
    int idx = -1;
    try {
      idx = std::stoi(r[static_cast<std::size_t>(ic)]);
    } catch (const std::exception&) {
    }
    if (idx < 0 || idx >= c.cells[static_cast<std::size_t>(ci)].flights) {
      throw std::runtime_error(what + ": cell " + c.cells[static_cast<std::size_t>(ci)].name + " has no flight index '" +
                               r[static_cast<std::size_t>(ic)] + "'");
    }
    const auto [it, fresh] = first_row.emplace(std::make_pair(ci, idx), keys.size());
    if (!fresh) {
      throw std::runtime_error(what + ": flight " + c.cells[static_cast<std::size_t>(ci)].name + "#" +
                               std::to_string(idx) + " recorded twice (data rows " + std::to_string(it->second + 1) +
                               " and " + std::to_string(keys.size() + 1) + ")");
    }
    keys.emplace_back(ci, idx);
  }
  return keys;
}

// --- statistics and summary ----------------------------------------------------

std::vector<CellStats> cellStats(const CampaignInfo& c, const CsvTable& results) {
  std::vector<CellStats> st(c.cells.size());
  const auto keys = rowKeys(c, results, kResultsFile);
  auto col = [&results](const char* n) { return results.column(n); };
  const int oc = col("outcome"), sc = col("success"), tc = col("time_to_catch_s"), pc = col("settled_pixel_error_px"),
            hc = col("settled_horizontal_error_m"), dc = col("settled_distance_m"), mc = col("min_clearance_m");
  std::vector<Mean> ttc(c.cells.size()), pix(c.cells.size()), hor(c.cells.size()), dist(c.cells.size());
  std::vector<std::map<std::string, int>> outcomes(c.cells.size());
  const int p05c = col("plan_error_0p5s_m"), p1c = col("plan_error_1s_m"), trc = col("tracking_rms_vs_active_plan_m"),
            acc = col("accel_cmd_vs_achieved_rms_mps2"), tlc = col("time_at_limit_s"), stc = col("sim_time_s"),
            mpc = col("max_planned_accel_mps2"), ofc = col("planned_outside_envelope_fraction");
  const bool tracking = p05c >= 0 && p1c >= 0 && trc >= 0 && acc >= 0 && tlc >= 0 && mpc >= 0 && ofc >= 0;
  const int csc = col("capture_relative_speed_mps"), cmc = col("capture_horizontal_miss_m");
  const int fc = col("feasible");
  std::vector<std::vector<double>> capture_speeds(c.cells.size());
  std::vector<Mean> p05(c.cells.size()), p1(c.cells.size()), trk(c.cells.size()), acm(c.cells.size()),
      lim(c.cells.size()), outside(c.cells.size());
  for (std::size_t i = 0; i < results.rows.size(); ++i) {
    const auto& r = results.rows[i];
    const auto ci = static_cast<std::size_t>(keys[i].first);
    auto get = [&r](int k) { return k >= 0 ? r[static_cast<std::size_t>(k)] : std::string(); };
    CellStats& s = st[ci];
    ++outcomes[ci][get(oc)];
    if (isErrorRow(results, r)) {
      ++s.errors;
      continue;
    }
    ++s.n;
    const bool ok = get(sc) == "1";
    if (fc >= 0 && get(fc) != "nan" && !get(fc).empty()) {
      s.has_feasibility = true;
      const bool feasible = get(fc) == "1";
      s.feasible += feasible ? 1 : 0;
      s.successes_feasible += feasible && ok ? 1 : 0;
    }
    s.successes += ok ? 1 : 0;
    ttc[ci].add(toDouble(get(tc)));
    if (ok) pix[ci].add(toDouble(get(pc))), hor[ci].add(toDouble(get(hc))), dist[ci].add(toDouble(get(dc)));
    const double mcl = toDouble(get(mc));
    if (std::isfinite(mcl) && !(s.min_clearance_m <= mcl)) s.min_clearance_m = mcl;
    if (csc >= 0 && cmc >= 0 && get(oc) == "caught") {
      const double v = toDouble(get(csc)), miss = toDouble(get(cmc));
      if (std::isfinite(v)) capture_speeds[ci].push_back(v);
      ++s.captures;
      s.captures_within_net += miss < kNetRadiusM ? 1 : 0;
    }
    if (tracking) {
      p05[ci].add(toDouble(get(p05c))), p1[ci].add(toDouble(get(p1c))), trk[ci].add(toDouble(get(trc)));
      acm[ci].add(toDouble(get(acc))), outside[ci].add(toDouble(get(ofc)));
      const double T = toDouble(get(stc));
      if (T > 0) lim[ci].add(toDouble(get(tlc)) / T);
      const double mp = toDouble(get(mpc));
      if (std::isfinite(mp) && !(s.max_planned_accel_mps2 >= mp)) s.max_planned_accel_mps2 = mp;
    }
  }
  for (std::size_t ci = 0; ci < st.size(); ++ci) {
    st[ci].ci = wilsonInterval(st[ci].successes, st[ci].n);
    st[ci].mean_time_to_catch_s = ttc[ci].value();
    st[ci].settled_pixel_error_px = pix[ci].value();
    st[ci].settled_horizontal_error_m = hor[ci].value();
    st[ci].settled_distance_m = dist[ci].value();
    for (const auto& [o, n] : outcomes[ci]) st[ci].outcomes.emplace_back(o, n);
    st[ci].has_tracking = tracking;
    auto& cs = capture_speeds[ci];
    if (!cs.empty()) {
      std::sort(cs.begin(), cs.end());
      const std::size_t n = cs.size();
      st[ci].median_capture_speed_mps = n % 2 ? cs[n / 2] : 0.5 * (cs[n / 2 - 1] + cs[n / 2]);
      st[ci].max_capture_speed_mps = cs.back();
    }
    st[ci].plan_error_0p5s_m = p05[ci].value();
    st[ci].plan_error_1s_m = p1[ci].value();
    st[ci].tracking_rms_vs_active_plan_m = trk[ci].value();
    st[ci].accel_cmd_vs_achieved_rms_mps2 = acm[ci].value();
    st[ci].time_at_limit_fraction = lim[ci].value();
    st[ci].planned_outside_envelope_fraction = outside[ci].value();
  }
  return st;
}

namespace {

std::string outcomesText(const CellStats& s) {
  std::string t;
  for (const auto& [o, n] : s.outcomes) t += (t.empty() ? "" : ", ") + o + " " + std::to_string(n);
  return t;
}

/// The tracking table of a campaign (docs/METRICS.md), or "" for results that
/// predate the tracking columns.
std::string trackingMarkdown(const CampaignInfo& c, const std::vector<CellStats>& st) {
  if (st.empty() || !st.front().has_tracking) return "";
  std::ostringstream md;
  md << "Captures and tracking (docs/METRICS.md): relative speed and horizontal miss at the catch; then means over "
        "every flight of a cell: the carrier against what the plan issued "
        "0.5 s / 1 s earlier said it would be now, against the plan it is flying (restarts at every replanning), "
        "the acceleration asked for against the one achieved, the time at the tilt/thrust/rotor limit, and the "
        "plans against the airframe's envelope.\n\n";
  md << "| cell | captures | capture speed, median / max [m/s] | within the net (" << fmt(kNetRadiusM, 2)
     << " m) | plan error 0.5 s [m] | plan error 1 s [m] | vs active plan [m] | accel cmd − achieved RMS [m/s²] | "
        "time at limit | max planned accel [m/s²] | planned points outside envelope |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const CellStats& s = st[i];
    md << "| " << c.cells[i].name << " | " << s.captures << " | " << fmt(s.median_capture_speed_mps, 2) << " / "
       << fmt(s.max_capture_speed_mps, 2) << " | " << s.captures_within_net << "/" << s.captures << " | "
       << fmt(s.plan_error_0p5s_m, 2) << " | " << fmt(s.plan_error_1s_m, 2) << " | "
       << fmt(s.tracking_rms_vs_active_plan_m, 4) << " | " << fmt(s.accel_cmd_vs_achieved_rms_mps2, 2) << " | "
       << (std::isfinite(s.time_at_limit_fraction) ? fmt(100.0 * s.time_at_limit_fraction, 1) + " %" : "–") << " | "
       << fmt(s.max_planned_accel_mps2, 1) << " | "
       << (std::isfinite(s.planned_outside_envelope_fraction) ? fmt(100.0 * s.planned_outside_envelope_fraction, 1) + " %" : "–")
       << " |\n";
  }
  md << "\n";
  return md.str();
}

/// Totals over cells by the value of each key column that takes 2 to 12
/// values (split by pilot when pilot.kind is a key column): flights, successes,
/// rate, Wilson interval and successes of feasible flights. "" when no key
/// column qualifies.
std::string totalsMarkdown(const CampaignInfo& c, const std::vector<CellStats>& st) {
  constexpr std::size_t kMaxValues = 12;
  const auto& keys = c.key_columns;
  const auto pilot_at = std::find(keys.begin(), keys.end(), std::string("pilot.kind")) - keys.begin();
  const bool by_pilot = static_cast<std::size_t>(pilot_at) < keys.size();
  struct Total {
    std::size_t n = 0, successes = 0, feasible = 0, successes_feasible = 0;
    bool has_feasibility = false;
  };
  std::ostringstream md;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    // Values in order of first appearance, and (pilot, value) totals.
    std::vector<std::string> values, pilots;
    std::map<std::pair<std::string, std::string>, Total> totals;
    for (std::size_t i = 0; i < c.cells.size(); ++i) {
      const std::string& v = c.cells[i].key_values[k];
      const std::string pilot = by_pilot && static_cast<long>(k) != pilot_at ? c.cells[i].key_values[pilot_at] : "";
      if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
      if (std::find(pilots.begin(), pilots.end(), pilot) == pilots.end()) pilots.push_back(pilot);
      Total& t = totals[{pilot, v}];
      t.n += st[i].n, t.successes += st[i].successes, t.feasible += st[i].feasible;
      t.successes_feasible += st[i].successes_feasible;
      t.has_feasibility = t.has_feasibility || st[i].has_feasibility;
    }
    if (values.size() < 2 || values.size() > kMaxValues) continue;
    const bool split = by_pilot && static_cast<long>(k) != pilot_at;
    md << "| " << (split ? "pilot.kind | " : "") << mdEscape(keys[k]) << " | n | successes | rate | 95 % CI | of feasible |\n|"
       << (split ? "---|" : "") << "---|---|---|---|---|---|\n";
    for (const auto& pilot : pilots) {
      for (const auto& v : values) {
        const auto it = totals.find({pilot, v});
        if (it == totals.end()) continue;
        const Total& t = it->second;
        const Interval ci = wilsonInterval(t.successes, t.n);
        md << "| " << (split ? mdEscape(pilot) + " | " : "") << mdEscape(v) << " | " << t.n << " | " << t.successes
           << " | " << (t.n ? percent(static_cast<double>(t.successes) / static_cast<double>(t.n)) : "–") << " | "
           << (t.n ? "[" + fmt(100 * ci.lo, 0) + ", " + fmt(100 * ci.hi, 0) + "] %" : "–") << " | "
           << (t.has_feasibility ? std::to_string(t.successes_feasible) + "/" + std::to_string(t.feasible) : "–")
           << " |\n";
      }
    }
    md << "\n";
  }
  const std::string tables = md.str();
  return tables.empty() ? "" : "Totals over cells, by each varied key (split by pilot):\n\n" + tables;
}

std::string runsMarkdown(const nlohmann::json& runs) {
  std::string md;
  for (const auto& r : runs) {
    md += "- `" + r.value("command", std::string("?")) + "` — commit " + r.value("commit", std::string("unknown")) +
          ", started " + r.value("started_utc", std::string("?"));
    const std::string shard = r.value("shard", std::string("1/1"));
    if (shard != "1/1") md += ", shard " + shard;
    md += "\n";
  }
  return md;
}

}  // namespace

std::string summaryMarkdown(const CampaignInfo& c, const nlohmann::json& runs, const CsvTable& results,
                            std::size_t expected) {
  const auto st = cellStats(c, results);
  std::ostringstream md;
  md << "# Campaign " << c.name << "\n\n";
  if (!c.description.empty()) md << c.description << "\n\n";
  md << "Campaign file `" << c.file << "`, hash `" << c.hash << "`, seed " << c.seed
     << (c.common_seeds ? " (common seeds across cells)" : "");
  std::string own;  // the cells flown with their own seed instead
  for (const auto& cell : c.cells) {
    if (cell.seed) own += (own.empty() ? "" : ", ") + ("`" + cell.name + "` " + std::to_string(*cell.seed));
  }
  if (!own.empty()) md << "; cells with their own seed: " << own;
  md << ".\n\n";
  md << "Written by:\n\n" << runsMarkdown(runs) << "\n";
  md << "Flights recorded: " << results.rows.size() << " of " << expected;
  if (expected != c.flightCount()) md << " (this shard; the campaign has " << c.flightCount() << ")";
  md << ".\n\n";
  std::size_t errors = 0;
  for (const auto& s : st) errors += s.errors;
  if (errors) {
    md << errors << (errors == 1 ? " flight" : " flights")
       << " ended in error (a simulator failure, not an outcome of the flight; the message is in results.csv, "
          "column `error`): left out of n, the rates and the intervals, listed under outcomes. `--resume` flies "
          "them again.\n\n";
  }
  md << "Success rates with 95 % Wilson score intervals. Settled values are means over the second half of "
        "each successful flight (10 Hz truth, as the real tilted camera images it, noise-free).\n\n";
  md << "| cell |";
  for (const auto& k : c.key_columns) md << " " << k << " |";
  md << " success = | n | successes | rate | 95 % CI | of feasible | thesis | outcomes | settled pixel error [px] | "
        "settled horizontal error [m] | settled distance [m] | mean time to catch [s] | min clearance [m] |\n|---|";
  for (std::size_t i = 0; i < c.key_columns.size(); ++i) md << "---|";
  md << "---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const auto& cell = c.cells[i];
    const auto& s = st[i];
    md << "| " << cell.name << " |";
    for (const auto& v : cell.key_values) md << " " << mdEscape(v) << " |";
    md << " " << successName(cell.success) << " | " << s.n << " | " << s.successes << " | "
       << (s.n ? percent(static_cast<double>(s.successes) / static_cast<double>(s.n)) : "–") << " | "
       << (s.n ? "[" + fmt(100 * s.ci.lo, 0) + ", " + fmt(100 * s.ci.hi, 0) + "] %" : "–") << " | "
       << (s.has_feasibility ? std::to_string(s.successes_feasible) + "/" + std::to_string(s.feasible) : "–") << " | "
       << (cell.thesis.success.empty() ? "–" : mdEscape(cell.thesis.success)) << " | " << outcomesText(s) << " | "
       << fmt(s.settled_pixel_error_px, 0) << " | " << fmt(s.settled_horizontal_error_m, 2) << " | "
       << fmt(s.settled_distance_m, 2) << " | " << fmt(s.mean_time_to_catch_s, 1) << " | "
       << fmt(s.min_clearance_m, 2) << " |\n";
  }
  md << "\n" << totalsMarkdown(c, st) << trackingMarkdown(c, st);
  return md.str();
}

namespace {

std::size_t expectedFlights(const CampaignInfo& c, const nlohmann::json& doc) {
  const Shard sh = parseShard(doc.value("shard", std::string("1/1")));
  if (sh.whole()) return c.flightCount();
  std::size_t n = 0;
  for (const auto& f : campaignFlights(c)) n += sh.contains(f.global) ? 1 : 0;
  return n;
}

}  // namespace

void writeSummary(const std::string& dir) {
  const nlohmann::json doc = readJsonFile((fs::path(dir) / kCampaignFile).string());
  const CampaignInfo c = campaignInfoFromJson(doc.at("campaign"));
  const CsvTable results = readCsv((fs::path(dir) / kResultsFile).string());
  writeFileAtomic((fs::path(dir) / kSummaryFile).string(),
                  summaryMarkdown(c, doc.value("runs", nlohmann::json::array()), results, expectedFlights(c, doc)));
}

std::string gitCommitIn(const std::vector<std::string>& dirs) {
  // One git process a folder: porcelain v2 with --branch names HEAD
  // ("# branch.oid <sha>", "(initial)" before the first commit) and lists
  // each changed tracked file on a line of its own (untracked ones left out).
  for (const auto& d : dirs) {
    const std::string out = commandOutput({"git", "-C", d, "status", "--porcelain=v2", "--branch",
                                           "--no-ahead-behind", "--untracked-files=no"});
    std::string head;
    bool dirty = false;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("# branch.oid ", 0) == 0) head = line.substr(13);
      else if (!line.empty() && line[0] != '#') dirty = true;
    }
    if (head.size() != 40 || head.find_first_not_of("0123456789abcdef") != std::string::npos) continue;
    return dirty ? head + "-dirty" : head;
  }
  return "unknown";
}

std::string gitCommit() {
  std::vector<std::string> dirs = {"."};
#ifdef RMPCATCH_SOURCE_DIR
  dirs.push_back(RMPCATCH_SOURCE_DIR);
#endif
  return gitCommitIn(dirs);
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// --- merge ---------------------------------------------------------------------

namespace {

/// The output folder locked for writing, the inputs for reading: none of them
/// may be in a campaign's hands meanwhile (a shard still flying would be merged
/// half-done). The output must be empty.
struct MergeLocks {
  std::unique_ptr<FileLock> out;
  std::vector<std::unique_ptr<FileLock>> in;
};

MergeLocks lockForMerge(const std::string& out, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::runtime_error("merge: no input folders");
  std::error_code mk;
  fs::create_directories(out, mk);
  if (mk) throw std::runtime_error(out + ": cannot create (" + mk.message() + ")");
  MergeLocks locks;
  locks.out = lockResultsFolder(out, FileLock::Mode::kExclusive);
  if (!folderIsEmpty(out)) {
    throw std::runtime_error(out + ": output folder is not empty (merge never overwrites results)");
  }
  for (const auto& d : dirs) {
    if (fs::equivalent(d, out, mk)) throw std::runtime_error("merge: " + d + " is both an input and the output");
    locks.in.push_back(lockResultsFolder(d, FileLock::Mode::kShared));
  }
  return locks;
}

/// The shard folders' records, read folder by folder: one campaign (its hash),
/// each flight in one folder only.
class MergedShards {
 public:
  void add(const std::string& d, const std::string& first_dir, MergeReport& rep) {
    const nlohmann::json doc = readJsonFile((fs::path(d) / kCampaignFile).string());
    const CampaignInfo ci = campaignInfoFromJson(doc.at("campaign"));
    if (first_.is_null()) {
      first_ = doc;
      info_ = ci;
    } else if (ci.hash != info_.hash) {
      throw std::runtime_error("merge: " + d + " holds campaign " + ci.name + " hash " + ci.hash + ", " + first_dir +
                               " hash " + info_.hash + " (not the same campaign)");
    }
    for (const auto& r : doc.value("runs", nlohmann::json::array())) runs_.push_back(r);
    const std::set<std::pair<int, int>> here = addRows(d, rep);
    addSeries(d, here);
  }

  /// results.csv: rows sorted by (cell, index) for a stable, comparable file.
  std::string resultsText() const {
    std::vector<std::size_t> order(merged_.rows.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) { return keys_[a] < keys_[b]; });
    std::string text = csvLine(merged_.header.empty() ? resultsHeader(info_) : merged_.header);
    for (std::size_t i : order) text += csvLine(merged_.rows[i]);
    return text;
  }

  std::string seriesText() {
    std::stable_sort(series_lines_.begin(), series_lines_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string text = csvLine(series_header_.empty() ? seriesHeader() : series_header_);
    for (const auto& l : series_lines_) text += l.second;
    return text;
  }

  /// campaign.json of the merged folder: the campaign, every shard's runs.
  nlohmann::json document(const std::vector<std::string>& dirs) const {
    nlohmann::json doc;
    doc["campaign"] = first_.at("campaign");
    doc["shard"] = "1/1";
    doc["merged_from"] = dirs;
    doc["runs"] = runs_;
    return doc;
  }

  std::size_t rows() const { return merged_.rows.size(); }

  /// "cell#index" of the campaign's flights no folder recorded.
  std::vector<std::string> missing() const {
    std::vector<std::string> out;
    for (const auto& f : campaignFlights(info_)) {
      if (!owner_.count({f.cell, f.index})) {
        out.push_back(info_.cells[static_cast<std::size_t>(f.cell)].name + "#" + std::to_string(f.index));
      }
    }
    return out;
  }

 private:
  std::set<std::pair<int, int>> addRows(const std::string& d, MergeReport& rep) {
    std::set<std::pair<int, int>> here;
    CsvTable t = readCsv((fs::path(d) / kResultsFile).string());
    upgradeResultsTable(info_, t);  // a folder written before the error column
    if (t.rows.empty()) return here;
    if (merged_.header.empty()) merged_.header = t.header;
    if (t.header != merged_.header) {
      const bool legacy = (t.column("time_follow_s") >= 0) != (merged_.column("time_follow_s") >= 0);
      throw std::runtime_error("merge: " + d + "/results.csv has another header" +
                               (legacy ? std::string(" (one folder has the mode columns of before the pilots' own, "
                                                     "time_follow_s ...: fly its shards again)")
                                       : std::string()));
    }
    const auto k = rowKeys(info_, t, d + "/" + kResultsFile);
    for (std::size_t i = 0; i < k.size(); ++i) {
      auto [it, fresh] = owner_.emplace(k[i], d);
      if (!fresh) {
        throw std::runtime_error("merge: flight " + info_.cells[static_cast<std::size_t>(k[i].first)].name + "#" +
                                 std::to_string(k[i].second) + " is in both " + it->second + " and " + d);
      }
      here.insert(k[i]);
      if (isErrorRow(t, t.rows[i])) {
        rep.errors.push_back(info_.cells[static_cast<std::size_t>(k[i].first)].name + "#" + std::to_string(k[i].second));
      }
      merged_.rows.push_back(t.rows[i]);
      keys_.push_back(k[i]);
    }
    return here;
  }

  // Series of the flights this folder recorded (a flight interrupted between
  // its series and its result row is not recorded).
  void addSeries(const std::string& d, const std::set<std::pair<int, int>>& here) {
    if (here.empty()) return;
    const CsvTable s = readCsv((fs::path(d) / kSeriesFile).string());
    if (s.rows.empty()) return;
    if (series_header_.empty()) series_header_ = s.header;
    const int cc = s.column("cell"), ic = s.column("index");
    for (const auto& r : s.rows) {
      const int cell = info_.cellIndex(r[static_cast<std::size_t>(cc)]);
      const int idx = std::atoi(r[static_cast<std::size_t>(ic)].c_str());
      if (here.count({cell, idx})) series_lines_.emplace_back(std::make_pair(cell, idx), csvLine(r));
    }
  }

  nlohmann::json first_;
  CampaignInfo info_;
  nlohmann::json runs_ = nlohmann::json::array();
  CsvTable merged_;
  std::vector<std::pair<int, int>> keys_;
  std::map<std::pair<int, int>, std::string> owner_;
  std::vector<std::pair<std::pair<int, int>, std::string>> series_lines_;  // key → line
  std::vector<std::string> series_header_;
};

}  // namespace

MergeReport mergeCampaignDirs(const std::string& out, const std::vector<std::string>& dirs) {
  const MergeLocks locks = lockForMerge(out, dirs);
  MergedShards shards;
  MergeReport rep;
  for (const auto& d : dirs) shards.add(d, dirs[0], rep);
  const std::string results_text = shards.resultsText();
  const std::string series_text = shards.seriesText();
  rep.rows = shards.rows();
  rep.missing = shards.missing();
  writeFileAtomic((fs::path(out) / kResultsFile).string(), results_text);
  writeFileAtomic((fs::path(out) / kSeriesFile).string(), series_text);
  writeFileAtomic((fs::path(out) / kCampaignFile).string(), shards.document(dirs).dump(2) + "\n");
  writeSummary(out);
  return rep;
}

// --- report --------------------------------------------------------------------

namespace {

/// The per-cell table of the results page: success against the thesis, and the
/// thesis's settled errors where any cell gives them.
std::string cellTableMarkdown(const CampaignInfo& c, const std::vector<CellStats>& st) {
  std::ostringstream md;
  bool any_pix = false, any_hor = false, any_dist = false;
  for (const auto& cell : c.cells) {
    any_pix = any_pix || !cell.thesis.pixel_error_px.empty();
    any_hor = any_hor || !cell.thesis.horizontal_error_m.empty();
    any_dist = any_dist || !cell.thesis.distance_m.empty();
  }
  md << "| cell | success = | thesis | ours | 95 % CI | outcomes |";
  if (any_pix) md << " pixel error, thesis [px] | ours |";
  if (any_hor) md << " horizontal error, thesis [m] | ours |";
  if (any_dist) md << " distance, thesis [m] | ours |";
  md << " min clearance [m] |\n|---|---|---|---|---|---|";
  for (int i = 0; i < 2 * (any_pix + any_hor + any_dist); ++i) md << "---|";
  md << "---|\n";
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const auto& cell = c.cells[i];
    const auto& s = st[i];
    auto th = [](const std::string& x) { return x.empty() ? std::string("–") : mdEscape(x); };
    md << "| " << cell.name << " | " << successName(cell.success) << " | " << th(cell.thesis.success) << " | "
       << s.successes << "/" << s.n << " | "
       << (s.n ? "[" + fmt(100 * s.ci.lo, 0) + ", " + fmt(100 * s.ci.hi, 0) + "] %" : "–") << " | "
       << outcomesText(s) << " |";
    if (any_pix) md << " " << th(cell.thesis.pixel_error_px) << " | " << fmt(s.settled_pixel_error_px, 0) << " |";
    if (any_hor) md << " " << th(cell.thesis.horizontal_error_m) << " | " << fmt(s.settled_horizontal_error_m, 2) << " |";
    if (any_dist) md << " " << th(cell.thesis.distance_m) << " | " << fmt(s.settled_distance_m, 2) << " |";
    md << " " << fmt(s.min_clearance_m, 2) << " |\n";
  }
  return md.str();
}

/// The thesis's notes of the cells, and links to the campaign's plots
/// (relative to the page's folder `out_dir`).
std::string notesAndPlotsMarkdown(const std::string& d, const CampaignInfo& c, const fs::path& out_dir) {
  std::ostringstream md;
  std::vector<std::string> notes;
  for (const auto& cell : c.cells) {
    if (!cell.thesis.note.empty()) notes.push_back("- " + cell.name + ": " + cell.thesis.note);
  }
  if (!notes.empty()) {
    md << "Thesis notes:\n\n";
    for (const auto& n : notes) md << n << "\n";
    md << "\n";
  }
  const fs::path plots = fs::path(d) / "plots";
  if (fs::is_directory(plots)) {
    std::vector<fs::path> pngs;
    for (const auto& e : fs::directory_iterator(plots)) {
      if (e.path().extension() == ".png") pngs.push_back(e.path());
    }
    std::sort(pngs.begin(), pngs.end());
    for (const auto& p : pngs) {
      const std::string rel = fs::relative(fs::absolute(p), out_dir).string();
      md << "![" << c.name << " " << p.stem().string() << "](" << rel << ")\n";
    }
    if (!pngs.empty()) md << "\n";
  }
  return md.str();
}

/// One campaign folder's section of the results page; `name_shared`: another
/// folder holds a campaign of the same name (the folder tells them apart).
std::string campaignSectionMarkdown(const std::string& d, bool name_shared, const fs::path& out_dir) {
  std::ostringstream md;
  const nlohmann::json doc = readJsonFile((fs::path(d) / kCampaignFile).string());
  const CampaignInfo c = campaignInfoFromJson(doc.at("campaign"));
  const CsvTable results = readCsv((fs::path(d) / kResultsFile).string());
  const auto st = cellStats(c, results);
  md << "## " << c.name;
  if (name_shared) {
    fs::path folder = fs::path(d).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // "dir/"
    md << " (" << folder.filename().string() << ")";
  }
  md << "\n\n";
  if (!c.description.empty()) md << c.description << "\n\n";
  std::size_t errors = 0;
  for (const auto& s : st) errors += s.errors;
  md << "Folder `" << d << "`, campaign file `" << c.file << "` (hash `" << c.hash << "`), " << results.rows.size()
     << " of " << c.flightCount() << " flights"
     << (errors ? " (" + std::to_string(errors) + " ended in error, left out of the rates)" : std::string())
     << ". Written by:\n\n"
     << runsMarkdown(doc.value("runs", nlohmann::json::array())) << "\n";
  // A campaign of very many cells (e.g. recorded: 1248) gives its totals
  // here and its per-cell tables in its own summary.md.
  constexpr std::size_t kReportCellsMax = 200;
  const bool per_cell = c.cells.size() <= kReportCellsMax;
  if (per_cell) {
    md << cellTableMarkdown(c, st);
  } else {
    md << "Its " << c.cells.size() << " cells are listed in `" << d << "/" << kSummaryFile << "`.\n\n";
  }
  md << "\n" << totalsMarkdown(c, st) << (per_cell ? trackingMarkdown(c, st) : std::string());
  md << notesAndPlotsMarkdown(d, c, out_dir);
  return md.str();
}

}  // namespace

std::string resultsReport(const std::vector<std::string>& dirs, const std::string& out_file,
                          const std::string& command, const std::string& notes_file) {
  std::ostringstream md;
  md << "# Results: the thesis's experiments and ours\n\n";
  md << "Generated by `" << command << "` at commit " << gitCommit() << " on " << utcNow()
     << " from the campaign folders below; do not edit by hand (edit the notes file and regenerate).\n\n";
  md << "Success rates carry 95 % Wilson score intervals. \"Settled\" values are means over the second half "
        "of each successful flight. The thesis's figures are copied from its text (§4.2), per cell, into the "
        "campaign files (`thesis:`).\n\n";
  const fs::path out_dir = fs::absolute(fs::path(out_file)).parent_path();
  std::map<std::string, int> name_count;
  for (const auto& d : dirs) {
    ++name_count[campaignInfoFromJson(readJsonFile((fs::path(d) / kCampaignFile).string()).at("campaign")).name];
  }
  for (const auto& d : dirs) {
    const std::string name = campaignInfoFromJson(readJsonFile((fs::path(d) / kCampaignFile).string()).at("campaign")).name;
    md << campaignSectionMarkdown(d, name_count[name] > 1, out_dir);
  }
  if (!notes_file.empty()) {
    const std::string notes = readWhole(notes_file);
    if (notes.empty()) throw std::runtime_error(notes_file + ": missing or empty notes file");
    md << notes;
    if (notes.back() != '\n') md << "\n";
  }
  return md.str();
}

}  // namespace rmpcatch::campaign
