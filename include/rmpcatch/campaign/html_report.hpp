#pragma once
// The HTML report: a static site a person browses from disk (file://, no
// network): per campaign an overview (success per cell and pilot with 95 %
// Wilson intervals, success against target speed per pilot, outcomes, capture
// speed and miss distributions, the feasibility bound's "of feasible"), a
// sortable and filterable flight table, and a page per flight (10 Hz series of
// a campaign flight; for a `rmpcatch run` folder with log.csv also a 3D replay
// drawn with Debian's three.js). docs/CAMPAIGNS.md "HTML report".
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rmpcatch::campaign {

struct HtmlReport {
  std::string dir;                ///< the site folder written
  std::size_t campaigns = 0;      ///< campaign folders in it
  std::size_t flight_rows = 0;    ///< rows of the flight tables
  std::size_t flight_pages = 0;   ///< flights with a page (series or log)
  std::size_t replays = 0;        ///< flights with a 3D replay (a log.csv)
  std::size_t reflown = 0;        ///< campaign flights flown again for a replay by this report
  std::vector<std::string> replay_errors;  ///< one line per campaign flight whose replay could not be made
  std::string warning;            ///< e.g. three.js not installed: pages without the 3D view ("" = none)
};

/// The report's re-flights when `replay_failures` is not given: one failed
/// flight per failing cell, worst cell first, at most this many per campaign
/// (so that a newcomer's report has a failed flight's 3D replay without asking
/// for one; docs/CAMPAIGNS.md "Replaying a campaign flight").
inline constexpr std::size_t kDefaultReplayFailures = 5;

/// What the report flies again (campaign/replay.hpp). `replay_failures` unset:
/// the default above; 0 and no successes: the report flies nothing, it shows
/// the replays already in DIR/replays and, for every other flight, the
/// one-line command that makes its replay.
struct HtmlReportOptions {
  /// failed flights to replay per campaign, one per cell in turn, worst cell first (unset: kDefaultReplayFailures, one per cell)
  std::optional<std::size_t> replay_failures;
  std::size_t replay_successes = 0;  ///< successful ones, in the same order
  bool lock = true;                  ///< take each campaign folder's shared lock while flying (false: the caller holds it)
};

/// Where a campaign writes its site: DIR/report.
std::string defaultHtmlDir(const std::string& results_dir);

/// Writes the site for `dirs` (campaign results folders, with campaign.json and
/// results.csv, or flight folders of `rmpcatch run`, with summary.json and
/// log.csv) into `site`: index.html, flight.html, data/*.js, vendor/ (three.js
/// and its licence). The site is built in a staging folder beside `site` and
/// renamed into place; an existing `site` is replaced only when it is a report
/// this function wrote (it holds the marker file `.rmpcatch-report`), never
/// another folder. Bad input (a folder that is neither, a malformed or
/// truncated file) throws ConfigError naming the file.
HtmlReport writeHtmlReport(const std::vector<std::string>& dirs, const std::string& site,
                           const HtmlReportOptions& options = {});

/// The report's marker file inside a site folder.
inline constexpr const char* kHtmlReportMarker = ".rmpcatch-report";

}  // namespace rmpcatch::campaign
