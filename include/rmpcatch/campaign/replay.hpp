#pragma once
// The replay of one campaign flight: a campaign keeps no per-flight log, so a
// flight's 3D replay is made by flying it again, alone, from the campaign's
// record (campaign.json: its file and the --set of its runs; the cell; the
// flight's seed) into a `rmpcatch run` folder with log.csv and replay.csv
// (default DIR/replays/CELL.INDEX). The flights are deterministic, so the
// re-flown flight must give its results.csv row bit for bit (every column both
// rows have but wall_time_s); a flight that does not is an error
// (ReplayMismatch) and no folder is kept. `rmpcatch replay` and the HTML
// report's re-flights (html_report.hpp, HtmlReportOptions) both call
// replayCampaignFlight. docs/CAMPAIGNS.md "Replaying a campaign flight".
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace rmpcatch::campaign {

/// The re-flown flight differs from its results.csv row (one line: the flight,
/// the first differing column, both values, how many differ).
class ReplayMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a campaign folder keeps its replays: DIR/replays.
std::string replaysDir(const std::string& campaign_dir);
/// The default folder of flight `id` ("CELL.INDEX"): DIR/replays/CELL.INDEX.
std::string defaultReplayDir(const std::string& campaign_dir, const std::string& id);
/// The file a replay folder holds beside summary.json: which campaign flight it is.
inline constexpr const char* kReplayRecordFile = "campaign_flight.json";

/// The one-line command that makes flight `id`'s replay: `rmpcatch replay DIR --flight ID`.
std::string replayCommandLine(const std::string& campaign_dir, const std::string& id);

/// Splits `id` ("CELL.INDEX", the cell's name may hold dots) into the cell and
/// the index; throws ConfigError naming `what` when it is not of that form.
std::pair<std::string, int> parseFlightId(const std::string& id, const std::string& what);

/// The words of a command line as shellWord writes them (single quotes, '\'';
/// also double quotes and backslashes).
std::vector<std::string> splitShellWords(const std::string& line);

struct ReplayResult {
  std::string dir;             ///< the replay folder (summary.json, log.csv, replay.csv, campaign_flight.json)
  std::string id;              ///< CELL.INDEX
  std::string outcome;         ///< the re-flown flight's (= the row's) outcome
  std::string detector;        ///< its detector as flown ("rendered": the process made a GL context)
  std::size_t columns_compared = 0;  ///< results.csv columns found equal
  bool reused = false;         ///< the folder held this flight's replay already: not flown again
  bool hash_differs = false;   ///< the campaign file as it is now hashes differently than the record (the row still matched)
};

/// Flies flight `id` of the campaign results folder `campaign_dir` again into
/// `out` (default defaultReplayDir), checks it against its results.csv row and
/// writes the folder (whole, or nothing). A folder that already holds this
/// flight's replay (its campaign_flight.json names this campaign's hash and
/// flight) is reused unless `force`; one holding anything else is refused
/// (FolderTaken) unless `force`. `lock`: take the campaign folder's shared lock
/// while reading and flying (false only for a caller that holds its lock, e.g.
/// the report written at the end of the campaign). Throws ConfigError (not a
/// campaign, no such flight, a flight that ended in error), ReplayMismatch, and
/// what runFlight throws.
ReplayResult replayCampaignFlight(const std::string& campaign_dir, const std::string& id, const std::string& out = "",
                                  bool force = false, bool lock = true);

}  // namespace rmpcatch::campaign
