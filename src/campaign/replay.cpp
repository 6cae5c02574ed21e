#include "rmpcatch/campaign/replay.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::campaign {

using config::ConfigError;

namespace {

/// Columns renamed since older folders were written: compared under the new
/// name (as scripts/compare_results.py does).
const std::map<std::string, std::string> kRenamed = {{"position_rms_error_m", "tracking_rms_vs_active_plan_m"}};

/// The campaign file as campaign.json records it (relative to the repository
/// when inside it): absolute, else from the working directory, else from the
/// source tree this binary was built from.
std::string resolveCampaignFile(const std::string& recorded, const std::string& json_path) {
  std::vector<std::string> tried;
  if (fs::path(recorded).is_absolute()) {
    tried.push_back(recorded);
  } else {
    tried.push_back(recorded);
#ifdef RMPCATCH_SOURCE_DIR
    tried.push_back((fs::path(RMPCATCH_SOURCE_DIR) / recorded).string());
#endif
  }
  for (const auto& t : tried) {
    if (fs::is_regular_file(t)) return t;
  }
  throw ConfigError(json_path + ": campaign.file " + recorded +
                    " not found (from the working directory or the repository): cannot fly its flights again");
}

/// The --set overrides of the campaign's recorded runs (every run of a folder
/// has its hash, so the first one's decide the flights).
std::vector<std::string> recordedSets(const nlohmann::json& doc) {
  std::vector<std::string> sets;
  for (const auto& run : doc.value("runs", nlohmann::json::array())) {
    const std::string cmd = run.value("command", "");
    if (cmd.empty()) continue;
    const std::vector<std::string> w = splitShellWords(cmd);
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (w[i] == "--set" && i + 1 < w.size()) {
        sets.push_back(w[++i]);
      } else if (w[i].rfind("--set=", 0) == 0) {
        sets.push_back(w[i].substr(6));
      }
    }
    break;
  }
  return sets;
}

/// The row a re-flown flight must reproduce, and which header names its columns.
struct RecordedRow {
  std::vector<std::string> header;
  std::vector<std::string> row;
};

RecordedRow recordedRow(const std::string& dir, const CampaignInfo& info, int cell, int index, const std::string& id) {
  const std::string rpath = (fs::path(dir) / kResultsFile).string();
  if (!fs::exists(rpath)) throw ConfigError(rpath + ": missing (not a campaign results folder?)");
  const CsvTable results = readCsv(rpath);
  const auto keys = rowKeys(info, results, rpath);
  for (std::size_t r = 0; r < keys.size(); ++r) {
    if (keys[r] != std::make_pair(cell, index)) continue;
    if (isErrorRow(results, results.rows[r])) {
      const int ec = results.column("error");
      throw ConfigError(rpath + ": flight " + id + " ended in error in the campaign (" +
                        (ec >= 0 ? results.rows[r][static_cast<std::size_t>(ec)] : std::string("?")) +
                        "): it has no result to replay; --resume flies it again");
    }
    return {results.header, results.rows[r]};
  }
  throw ConfigError(rpath + ": flight " + id + " is not recorded (allowed: a CELL.INDEX of a row of results.csv)");
}

/// Compares the re-flown row with the recorded one on every column both have
/// (wall_time_s aside); returns how many were compared, throws ReplayMismatch.
std::size_t compareRows(const RecordedRow& rec, const std::vector<std::string>& header,
                        const std::vector<std::string>& row, const std::string& dir, const std::string& id) {
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < header.size(); ++i) at[header[i]] = i;
  std::size_t compared = 0, differ = 0;
  std::string first;
  for (std::size_t i = 0; i < rec.header.size() && i < rec.row.size(); ++i) {
    std::string col = rec.header[i];
    if (col == "wall_time_s") continue;
    const auto rn = kRenamed.find(col);
    if (rn != kRenamed.end()) col = rn->second;
    const auto it = at.find(col);
    if (it == at.end()) continue;
    ++compared;
    if (row[it->second] == rec.row[i]) continue;
    if (!differ++) first = col + " recorded " + rec.row[i] + ", re-flown " + row[it->second];
  }
  if (differ) {
    throw ReplayMismatch(dir + ": flight " + id + " flown again does not reproduce its results.csv row (" + first +
                         (differ > 1 ? "; " + std::to_string(differ) + " of " + std::to_string(compared) +
                                           " columns differ"
                                     : std::string()) +
                         "): the code or the scenario files changed since the campaign; no replay written");
  }
  return compared;
}

/// The replay folder's record of which flight it is.
nlohmann::json replayRecord(const std::string& dir, const CampaignInfo& recorded, const std::string& id,
                            std::uint64_t seed, std::size_t compared) {
  return {{"campaign", recorded.name},   {"campaign_dir", runner::recordedPath(dir)},
          {"hash", recorded.hash},       {"flight", id},
          {"seed", std::to_string(seed)}, {"row_reproduced", true},
          {"columns_compared", compared}, {"command", replayCommandLine(dir, id)}};
}

/// The folder `out` holds the replay of this flight already (its record names
/// the campaign's hash, the flight and its seed, and the flight is whole).
bool holdsReplay(const fs::path& out, const CampaignInfo& recorded, const std::string& id, std::uint64_t seed) {
  const fs::path rec = out / kReplayRecordFile;
  if (!fs::is_regular_file(rec) || !fs::is_regular_file(out / "summary.json") || !fs::is_regular_file(out / "log.csv")) {
    return false;
  }
  try {
    const nlohmann::json j = readJsonFile(rec.string());
    return j.value("hash", "") == recorded.hash && j.value("flight", "") == id &&
           j.value("seed", "") == std::to_string(seed);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string replaysDir(const std::string& campaign_dir) { return (fs::path(campaign_dir) / "replays").string(); }

std::string defaultReplayDir(const std::string& campaign_dir, const std::string& id) {
  return (fs::path(replaysDir(campaign_dir)) / id).string();
}

std::string replayCommandLine(const std::string& campaign_dir, const std::string& id) {
  return "rmpcatch replay " + shellWord(runner::recordedPath(campaign_dir)) + " --flight " + shellWord(id);
}

std::pair<std::string, int> parseFlightId(const std::string& id, const std::string& what) {
  const std::size_t dot = id.rfind('.');
  const std::string idx = dot == std::string::npos ? "" : id.substr(dot + 1);
  if (dot == std::string::npos || dot == 0 || idx.empty() || idx.size() > 9 ||
      idx.find_first_not_of("0123456789") != std::string::npos) {
    throw ConfigError(what + ": '" + id + "' is not a flight (allowed: CELL.INDEX, e.g. linear_2ms.3, as the report's "
                      "flight table names it)");
  }
  return {id.substr(0, dot), std::stoi(idx)};
}

std::vector<std::string> splitShellWords(const std::string& line) {
  std::vector<std::string> words;
  std::string cur;
  bool in_word = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\'') {
      in_word = true;
      const std::size_t end = line.find('\'', i + 1);
      cur += line.substr(i + 1, (end == std::string::npos ? line.size() : end) - i - 1);
      i = end == std::string::npos ? line.size() : end;
    } else if (c == '"') {
      in_word = true;
      for (++i; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] == '\\' && i + 1 < line.size() && std::string("\"\\$`").find(line[i + 1]) != std::string::npos) ++i;
        cur += line[i];
      }
    } else if (c == '\\' && i + 1 < line.size()) {
      in_word = true;
      cur += line[++i];
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      in_word = true;
      cur += c;
    }
  }
  if (in_word) words.push_back(cur);
  return words;
}

ReplayResult replayCampaignFlight(const std::string& dir, const std::string& id, const std::string& out, bool force,
                                  bool lock) {
  const std::string json_path = (fs::path(dir) / kCampaignFile).string();
  if (!fs::is_directory(dir) || !fs::exists(json_path)) {
    throw ConfigError(dir + ": not a campaign results folder (no campaign.json)");
  }
  std::unique_ptr<runner::FileLock> held;
  if (lock) held = runner::lockResultsFolder(dir, runner::FileLock::Mode::kShared);
  const nlohmann::json doc = readJsonFile(json_path);
  CampaignInfo recorded;
  try {
    recorded = campaignInfoFromJson(doc.at("campaign"));
  } catch (const std::exception& e) {
    throw ConfigError(json_path + ": " + e.what());
  }
  const auto [cell_name, index] = parseFlightId(id, "--flight");
  const int rcell = recorded.cellIndex(cell_name);
  if (rcell < 0) throw ConfigError(json_path + ": campaign " + recorded.name + " has no cell " + cell_name + " (--flight " + id + ")");
  const RecordedRow rec = recordedRow(dir, recorded, rcell, index, id);

  // The campaign as its record names it: its file, the --set of its runs.
  const Campaign camp = loadCampaign(resolveCampaignFile(recorded.file, json_path), recordedSets(doc));
  const int cell = camp.info.cellIndex(cell_name);
  if (cell < 0 || index >= camp.info.cells[static_cast<std::size_t>(cell)].flights) {
    throw ConfigError(recorded.file + ": the campaign file no longer has flight " + id + " of " + json_path);
  }
  FlightRef ref;
  for (const FlightRef& f : campaignFlights(camp.info)) {
    if (f.cell == cell && f.index == index) ref = f;
  }

  ReplayResult res;
  res.id = id;
  res.dir = out.empty() ? defaultReplayDir(dir, id) : out;
  res.hash_differs = camp.info.hash != recorded.hash;
  const fs::path target(res.dir);
  if (!force && holdsReplay(target, recorded, id, ref.seed)) {
    res.reused = true;
    const nlohmann::json summary = readJsonFile((target / "summary.json").string());
    res.outcome = summary.value("outcome", "");
    res.detector = summary.value("detector", "");
    res.columns_compared = readJsonFile((target / kReplayRecordFile).string()).value("columns_compared", std::size_t{0});
    return res;
  }
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  runner::FlightFolder claim(res.dir, force);  // refuses a busy folder or one holding something else, before flying

  // Fly into a hidden folder beside it; only a flight that reproduces its row moves in.
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp = parent / ("." + target.filename().string() + ".reflight-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    ScenarioParams sp = camp.scenarios[static_cast<std::size_t>(cell)];
    sp.seed = ref.seed;
    runner::FlightOptions fo;
    fo.out_dir = tmp.string();
    fo.keep_series = true;  // as the campaign's workers fly it
    const runner::FlightMetrics m = runner::runFlight(sp, fo);
    res.columns_compared = compareRows(rec, resultsHeader(camp.info), resultsRow(camp.info, ref, m), dir, id);
    res.outcome = runner::outcomeName(m.outcome);
    res.detector = m.detector;
    runner::writeFileAtomic((tmp / kReplayRecordFile).string(),
                            replayRecord(dir, recorded, id, ref.seed, res.columns_compared).dump(2) + "\n");
    for (const auto& e : fs::directory_iterator(tmp)) fs::rename(e.path(), fs::path(claim.staging()) / e.path().filename());
    fs::remove_all(tmp);
    claim.commit();
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return res;
}

}  // namespace rmpcatch::campaign
