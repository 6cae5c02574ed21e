#pragma once
// The files of a campaign results folder and what is computed from them:
// results.csv (one row per flight), series.csv (10 Hz samples of every
// flight), campaign.json (the definition and the runs that wrote the folder),
// summary.md (per-cell success rates with 95% Wilson intervals), merging shard
// folders, and the thesis-vs-ours report (docs/RESULTS.md).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/runner/flight.hpp"

namespace rmpcatch::campaign {

using flight::FlightMetrics;
using flight::kNaN;
using flight::Outcome;

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
};
/// Wilson score interval of a binomial proportion (k successes of n), z = 1.96
/// for 95 %. n = 0 gives [0, 1].
Interval wilsonInterval(std::size_t k, std::size_t n, double z = 1.959963984540054);

/// A CSV file as written by the campaign (RFC 4180 quoting).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  bool truncated = false;          ///< the last line had no newline (an interrupted write) and was dropped
  std::size_t complete_bytes = 0;  ///< bytes up to the end of the last complete line
  int column(const std::string& name) const;  ///< -1 if absent
};
/// Reads `path` (a missing or empty file gives an empty table). A row whose
/// field count differs from the header's throws std::runtime_error, except the
/// truncated last line, which is dropped.
CsvTable readCsv(const std::string& path);
std::string csvField(const std::string& s);
std::string csvLine(const std::vector<std::string>& fields);

inline constexpr const char* kResultsFile = "results.csv";
inline constexpr const char* kSeriesFile = "series.csv";
inline constexpr const char* kCampaignFile = "campaign.json";
inline constexpr const char* kSummaryFile = "summary.md";

/// The column of the time in a pilot's mode: "time_in_mode_s.<mode>" (the
/// dotted path of summary.json's time_in_mode_s.<mode>; docs/METRICS.md).
std::string modeColumn(const std::string& mode);
/// results.csv's columns: the key columns, the outcome and timings, one
/// modeColumn per CampaignInfo::modes (the five legacy columns instead for an
/// old folder), the metrics, detector, wall_time_s and error.
std::vector<std::string> resultsHeader(const CampaignInfo& c);
std::vector<std::string> seriesHeader();
/// Success of a flight under the cell's criterion.
bool flightSucceeded(SuccessCriterion c, Outcome o);
/// The results.csv row of one flight (metrics with their series).
std::vector<std::string> resultsRow(const CampaignInfo& c, const FlightRef& f, const FlightMetrics& m);
/// The row of a flight that ended in error (a MuJoCo error, an exception, its
/// worker process dying): outcome "error", success 0, no metrics (nan), the
/// message in the last column, `error`.
std::vector<std::string> errorRow(const CampaignInfo& c, const FlightRef& f, const std::string& message,
                                  double wall_time_s);
/// A results.csv written before the `error` column existed gets an empty one
/// (rows padded); returns true when `t` changed. Other headers are left alone.
bool upgradeResultsTable(const CampaignInfo& c, CsvTable& t);
/// The row's outcome is "error".
bool isErrorRow(const CsvTable& t, const std::vector<std::string>& row);
/// The series.csv lines of one flight (each ends in '\n').
std::string seriesLines(const CampaignInfo& c, const FlightRef& f, const FlightMetrics& m);

/// campaign.json: {"campaign": {...}, "runs": [{command, commit, shard, started_utc}, ...]}.
nlohmann::json campaignInfoJson(const CampaignInfo& c);
CampaignInfo campaignInfoFromJson(const nlohmann::json& j);
nlohmann::json readJsonFile(const std::string& path);

/// (cell, index) of each row; throws std::runtime_error on a cell the campaign
/// does not have or an index out of range.
std::vector<std::pair<int, int>> rowKeys(const CampaignInfo& c, const CsvTable& results, const std::string& what);

/// Per-cell statistics of the results. Flights that ended in error are not
/// flights with a result: they are left out of n, the successes and the
/// interval, and counted in `errors` and `outcomes`.
struct CellStats {
  std::size_t n = 0;
  std::size_t successes = 0;
  std::size_t errors = 0;
  Interval ci;
  double mean_time_to_catch_s = kNaN;        ///< over caught flights
  double settled_pixel_error_px = kNaN;      ///< mean over successful flights
  double settled_horizontal_error_m = kNaN;
  double settled_distance_m = kNaN;
  double min_clearance_m = kNaN;             ///< minimum over all flights
  // Captures (caught flights): relative speed and horizontal miss at the catch.
  std::size_t captures = 0;
  double median_capture_speed_mps = kNaN, max_capture_speed_mps = kNaN;
  std::size_t captures_within_net = 0;  ///< horizontal miss below kNetRadiusM
  // The feasibility bound (results with the `feasible` column, catching cells):
  // flights a point mass of the airframe knowing the target's future could catch.
  bool has_feasibility = false;
  std::size_t feasible = 0;             ///< flights the bound calls feasible
  std::size_t successes_feasible = 0;   ///< of those, the successful ones ("k/feasible")
  // Tracking, means over all flights of the cell (docs/METRICS.md); NaN when
  // the results predate these columns.
  bool has_tracking = false;
  double plan_error_0p5s_m = kNaN, plan_error_1s_m = kNaN;
  double tracking_rms_vs_active_plan_m = kNaN;
  double accel_cmd_vs_achieved_rms_mps2 = kNaN;
  double time_at_limit_fraction = kNaN;          ///< time at a limit / flight time
  double max_planned_accel_mps2 = kNaN;          ///< maximum over the cell's flights
  double planned_outside_envelope_fraction = kNaN;
  std::vector<std::pair<std::string, int>> outcomes;  ///< outcome → count
};
std::vector<CellStats> cellStats(const CampaignInfo& c, const CsvTable& results);
/// Radius of the carrier's net ring (net_rim geoms of models/hexacopter.xml), for
/// the "within the net" count of captures.
inline constexpr double kNetRadiusM = 0.32;

/// summary.md text (header: campaign, runs with command and commit, flights
/// recorded of the total; then one table row per cell).
std::string summaryMarkdown(const CampaignInfo& c, const nlohmann::json& runs, const CsvTable& results,
                            std::size_t expected);
/// Rewrites DIR/summary.md from DIR/campaign.json + DIR/results.csv.
void writeSummary(const std::string& dir);

/// The commit of the first of `dirs` inside a git work tree (HEAD's hash, +
/// "-dirty" when a tracked file differs from it; untracked files do not count),
/// or "unknown". One `git status` process a folder tried, no shell.
std::string gitCommitIn(const std::vector<std::string>& dirs);
/// gitCommitIn of the current folder, then the source tree's.
std::string gitCommit();
std::string utcNow();  ///< ISO 8601, seconds

struct MergeReport {
  std::size_t rows = 0;
  std::vector<std::string> missing;  ///< "cell#index" of flights no folder holds
  std::vector<std::string> errors;   ///< "cell#index" of flights that ended in error
};
/// Combines shard folders into `out` (which must not hold results): same
/// campaign hash everywhere, no flight twice. Writes results.csv (sorted),
/// series.csv, campaign.json (all runs) and summary.md.
MergeReport mergeCampaignDirs(const std::string& out, const std::vector<std::string>& dirs);

/// docs/RESULTS.md: per campaign folder, the thesis's figures and ours side by
/// side, with the commands and commits; plot links relative to `out_file`;
/// `notes_file` (markdown, optional) is appended.
std::string resultsReport(const std::vector<std::string>& dirs, const std::string& out_file,
                          const std::string& command, const std::string& notes_file);

}  // namespace rmpcatch::campaign
