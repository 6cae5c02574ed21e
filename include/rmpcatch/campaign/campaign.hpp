#pragma once
// A campaign: a grid of cells (scenario variants) x seeds, flown in parallel,
// with results appended flight by flight so that an interrupted campaign loses
// nothing. docs/CAMPAIGNS.md documents the YAML schema and the outputs.
//
// The definition (CampaignInfo) is plain data that is also written to
// DIR/campaign.json, so that summaries, merges and reports need only the
// results folder; the validated scenarios are kept beside it for flying.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmpcatch/config/scenario.hpp"

namespace rmpcatch::sim {
class SceneCache;
}  // namespace rmpcatch::sim

namespace rmpcatch::campaign {

using config::ScenarioParams;

/// What counts as a successful flight (SPEC "The experiments").
/// kLanded: the engagement from the pad's success (outcome `landed`: caught,
/// carried home and landed; carrier.start: pad with mission.return).
enum class SuccessCriterion { kFollowed, kCaught, kNotCrashed, kLanded };
const char* successName(SuccessCriterion c);  ///< "followed", "caught", "not_crashed", "landed"

/// The thesis's figures for one cell, as text (e.g. "15/15", "≥12/15", "≈300").
struct ThesisFigures {
  std::string success;
  std::string pixel_error_px;      ///< where the pixel error settles
  std::string horizontal_error_m;  ///< where the horizontal error settles
  std::string distance_m;          ///< where the distance settles
  std::string note;
  bool empty() const {
    return success.empty() && pixel_error_px.empty() && horizontal_error_m.empty() && distance_m.empty() &&
           note.empty();
  }
};

struct CampaignCell {
  std::string name;       ///< unique; [A-Za-z0-9._+-]
  std::string group;      ///< plots: cells of one group share a panel
  std::string label;      ///< plots: the line of this cell within its group
  int flights = 0;        ///< seeds of this cell
  /// The cell's own seed (`cells[].seed`), used instead of the campaign's for
  /// its flights; absent: the campaign's.
  std::optional<std::uint64_t> seed;
  SuccessCriterion success = SuccessCriterion::kFollowed;
  std::string scenario_file;  ///< the base scenario file as resolved
  /// Value of each campaign key column (CampaignInfo::key_columns) in this
  /// cell's resolved configuration, as YAML text.
  std::vector<std::string> key_values;
  ThesisFigures thesis;
  int image_width_px = 2048, image_height_px = 1536;  ///< plots: the image frame
  double duration_s = 0.0;
};

struct CampaignInfo {
  std::string name;
  std::string description;
  std::string file;               ///< the campaign YAML as given
  std::uint64_t seed = 1;
  bool common_seeds = false;      ///< true: flight i has the same seed in every cell
  std::vector<std::string> key_columns;  ///< dotted keys varied across cells
  std::vector<CampaignCell> cells;
  /// Figure name → cells it shows (plots.py); see docs/CAMPAIGNS.md.
  std::map<std::string, std::vector<std::string>> plots;
  /// The modes of the cells' pilots (Pilot::modeNames), each name once, in
  /// order of first appearance: results.csv's time_in_mode_s.<mode> columns.
  std::vector<std::string> modes;
  /// A folder written before the pilots' own mode columns (campaign.json
  /// without "modes"): its results.csv has the five columns time_follow_s ...
  /// time_recover_distance_s, which held mode index 0..4 of any pilot.
  /// Readable (summary, report, merge), never resumed or appended to.
  bool legacy_mode_columns = false;
  /// A cell flies the engagement from the pad (carrier.start: pad): results.csv
  /// then has the engagement, net and cue columns (kEngagementColumns) before
  /// `detector`; every other campaign's header is as before.
  bool engagement_columns = false;
  /// Hash of everything that determines the flights (resolved configurations,
  /// seeds, criteria): resume and merge refuse folders of another campaign.
  std::string hash;

  std::size_t flightCount() const;
  int cellIndex(const std::string& name) const;  ///< -1 if unknown
};

/// Scenes the campaign keeps of those compiled to check its cells' models
/// (the last ones checked, when there are more).
inline constexpr std::size_t kCampaignScenes = 8;

struct Campaign {
  CampaignInfo info;
  std::vector<ScenarioParams> scenarios;  ///< one per cell, validated; seed set per flight
  /// The scenes compiled to check the cells' models (at most kCampaignScenes):
  /// each worker starts its scene cache with them, so a flight whose scene was
  /// checked does not compile it again (a forked worker shares the parent's).
  std::shared_ptr<sim::SceneCache> scenes;
};

/// Loads and validates a campaign file: every cell's scenario is loaded (and
/// range-checked) here, before anything flies. `sets` ("dotted.key=value") are
/// applied to every cell last. Throws ConfigError (one line: file, key, allowed).
Campaign loadCampaign(const std::string& file, const std::vector<std::string>& sets = {});
/// The same from YAML text; `origin` names it in errors, `base_dir` resolves
/// relative scenario paths.
Campaign loadCampaignText(const std::string& text, const std::string& origin, const std::string& base_dir,
                          const std::vector<std::string>& sets = {});

/// One flight of a campaign. `global` numbers the flights cell by cell (cell 0's
/// flights first); shards split on it.
struct FlightRef {
  int cell = 0;
  int index = 0;
  std::uint64_t global = 0;
  std::uint64_t seed = 0;
};

/// scenario.seed of flight `index` of cell `cell`: deriveSeed(deriveSeed(seed,
/// cell), index), or deriveSeed(seed, index) with common seeds. Independent of
/// --jobs, shards and the order flights complete in.
std::uint64_t campaignFlightSeed(const CampaignInfo& c, int cell, int index);
std::vector<FlightRef> campaignFlights(const CampaignInfo& c);

/// `--shard K/N`: run flights with global % N == K - 1.
struct Shard {
  int k = 1;
  int n = 1;
  bool contains(std::uint64_t global) const { return global % static_cast<std::uint64_t>(n) == static_cast<std::uint64_t>(k - 1); }
  bool whole() const { return n == 1; }
};
/// Parses "K/N" (1 <= K <= N); throws ConfigError.
Shard parseShard(const std::string& text);

/// Progress of a running campaign (for the progress display).
struct CampaignProgress {
  std::size_t total = 0;        ///< flights this run will fly
  std::size_t done = 0;         ///< flights this run recorded, those that ended in error included
  std::size_t successes = 0;   ///< of all recorded flights (this run and before)
  std::size_t failed = 0;       ///< of `done`: ended in error (recorded as such; --resume flies them again)
  std::size_t already_done = 0; ///< recorded before this run (--resume)
  double elapsed_s = 0.0;
};

struct CampaignRunOptions {
  std::string out_dir;
  int jobs = 1;                 ///< worker processes (docs/CAMPAIGNS.md "Worker processes")
  bool resume = false;
  Shard shard;
  bool quiet = false;
  bool plots = true;            ///< run scripts/plots.py at the end (skipped for a shard)
  bool html = true;             ///< write the HTML report into out_dir/report at the end (skipped for a shard)
  /// The end report flies again this many failed / successful flights into
  /// out_dir/replays for their 3D replay (campaign/replay.hpp; 0: none);
  /// replay_failures unset: one per failing cell, worst cell first, at most
  /// kDefaultReplayFailures (html_report.hpp).
  std::optional<std::size_t> replay_failures;
  std::size_t replay_successes = 0;
  std::string command;          ///< the command line, for campaign.json / summary.md
  /// Called from the main thread about every `progress_period_s`, and once at the end.
  std::function<void(const CampaignProgress&, bool final)> on_progress;
  double progress_period_s = 0.5;
  /// Stop after this many flights of this run have been recorded (tests:
  /// a deliberate interruption). 0 = no limit.
  std::size_t stop_after = 0;
  /// When set (e.g. by SIGINT/SIGTERM), no new flight starts; running flights
  /// finish and are recorded, then the summary is written.
  const std::atomic<bool>* cancel = nullptr;
  /// A host interpreter's fork hooks, called on the main thread around each
  /// worker's fork (the Python module's: the GIL and PyOS_BeforeFork /
  /// PyOS_AfterFork_*, as os.fork does, so a Python pilot can run in the
  /// worker); empty: none.
  std::function<void()> before_fork, after_fork_parent, after_fork_child;
};

struct CampaignRunResult {
  CampaignProgress progress;
  std::string first_error;      ///< "cell#index: message" of the first flight that ended in error
  std::size_t retried = 0;      ///< error rows of earlier runs dropped by --resume to be flown again
  std::string plots_warning;    ///< why plots were not made ("" = made or not asked)
  std::string html_warning;     ///< why the HTML report was not (fully) written ("" = written or not asked)
  bool html_written = false;    ///< the end report DIR/report was written
  std::size_t html_reflown = 0; ///< flights its replays flew again (the default: failed ones, worst cell first)
  bool cancelled = false;       ///< stopped by options.cancel before every flight was flown
};

/// Flies the campaign into options.out_dir: results.csv and series.csv appended
/// flight by flight, then summary.md (and the plots). Without `resume`, a
/// non-empty out_dir is an error (results are never overwritten); with it, only
/// flights missing from results.csv, or recorded with outcome error, are flown.
/// Flights fly in `jobs` forked worker processes, so a MuJoCo error, an
/// exception or a crash costs one flight (an error row), never the campaign;
/// call it before the process has threads or a GL context. Throws ConfigError
/// / runtime_error.
CampaignRunResult runCampaign(const Campaign& campaign, const CampaignRunOptions& options);

/// Writes DIR/report (the HTML report, campaign/html_report.hpp), flying
/// `replay_failures` failed (unset: the report's default) and `replay_successes` successful flights again for
/// their replay (`lock`: take DIR's shared lock for that; false when the caller
/// holds its lock); returns "" or why it was not (fully) written (the results
/// stay complete either way); `reflown` (when given): how many flights it flew.
std::string writeCampaignHtml(const std::string& dir, std::optional<std::size_t> replay_failures = std::nullopt,
                              std::size_t replay_successes = 0, bool lock = true,
                              std::size_t* reflown = nullptr);

/// Runs scripts/plots.py on a results folder; returns "" or why no plots were made.
std::string runPlotsScript(const std::string& dir, bool quiet);

/// The progress display of the CLI: a bar on a terminal, periodic plain lines
/// otherwise.
std::function<void(const CampaignProgress&, bool)> makeProgressPrinter(const std::string& name, bool tty);

}  // namespace rmpcatch::campaign
