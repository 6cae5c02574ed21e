#pragma once
// The one campaign launcher: `rmpcatch campaign` (src/app) and
// rmpcatch.campaign() (src/python) both name a campaign with a
// CampaignRequest and fly it with launchCampaign, so the defaults, the checks
// and the command line the records keep are the same for both. Also the
// shell quoting of every command line the project writes or runs.
#include <functional>
#include <string>
#include <vector>

#include "rmpcatch/campaign/campaign.hpp"

namespace rmpcatch::campaign {

/// What decides which flights fly and where their rows go.
struct CampaignRequest {
  std::string file;               ///< the campaign YAML
  std::string out;                ///< results folder; "" = renders/campaign-<name>
  int jobs = 1;                   ///< worker processes, [1, 256]
  bool resume = false;
  std::string shard;              ///< "" (all flights) or "K/N"
  std::vector<std::string> sets;  ///< --set overrides, applied to every cell
  /// The CLI, whose process ends after the run: the loaded campaign (its cells'
  /// configuration trees, scenarios and checked scenes) is left to the process's
  /// end instead of freed (freeing it was ~10 % of a one-flight campaign's CPU).
  /// Only memory: every file is written and closed before launchCampaign returns.
  bool keep_campaign = false;
};

/// `s` as one shell word: unchanged when it has no character a shell treats
/// specially, else in single quotes (a ' inside as '\'').
std::string shellWord(const std::string& s);

/// The command line that makes this request from the CLI, as campaign.json and
/// summary.md record it: paths inside the repository relative to it, and only
/// what decides the results (not -q, --no-plots, --no-html).
std::string campaignCommandLine(const CampaignRequest& request);

/// `rmpcatch report DIRS [--out OUT] [--notes NOTES]` as the results page records it
/// (an empty `out` or `notes` is left out).
std::string reportCommandLine(const std::vector<std::string>& dirs, const std::string& out, const std::string& notes);

struct CampaignLaunch {
  std::string name;            ///< the campaign's name
  CampaignRunOptions options;  ///< as flown (out_dir resolved, command recorded)
  CampaignRunResult result;
};

/// Loads the request's campaign (every cell validated before anything flies),
/// fills the run options the request decides (out_dir, jobs, resume, shard,
/// command), lets `prepare` add the caller's own (progress, cancel, plots,
/// html, quiet; it may refuse by throwing) and flies it with runCampaign.
/// Throws ConfigError for a bad request (file, key, --jobs, --shard).
CampaignLaunch launchCampaign(const CampaignRequest& request,
                              const std::function<void(const Campaign&, CampaignRunOptions&)>& prepare = {});

}  // namespace rmpcatch::campaign
