#include "rmpcatch/campaign/launch.hpp"

#include <memory>
#include <vector>

#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/output.hpp"

namespace rmpcatch::campaign {

std::string shellWord(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t'\"$`\\[]{}*?;&|<>()") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string campaignCommandLine(const CampaignRequest& r) {
  using runner::recordedPath;
  std::string cmd = "rmpcatch campaign " + shellWord(recordedPath(r.file));
  if (!r.out.empty()) cmd += " --out " + shellWord(recordedPath(r.out));
  cmd += " --jobs " + std::to_string(r.jobs);
  if (r.resume) cmd += " --resume";
  if (!r.shard.empty()) cmd += " --shard " + shellWord(r.shard);
  for (const auto& s : r.sets) cmd += " --set " + shellWord(s);
  return cmd;
}

std::string reportCommandLine(const std::vector<std::string>& dirs, const std::string& out, const std::string& notes) {
  using runner::recordedPath;
  std::string cmd = "rmpcatch report";
  for (const auto& d : dirs) cmd += " " + shellWord(recordedPath(d));
  if (!out.empty()) cmd += " --out " + shellWord(recordedPath(out));
  if (!notes.empty()) cmd += " --notes " + shellWord(recordedPath(notes));
  return cmd;
}

CampaignLaunch launchCampaign(const CampaignRequest& request,
                              const std::function<void(const Campaign&, CampaignRunOptions&)>& prepare) {
  if (request.jobs < 1 || request.jobs > 256) {
    throw config::ConfigError("--jobs: must be in [1, 256], got " + std::to_string(request.jobs));
  }
  const Shard shard = request.shard.empty() ? Shard{} : parseShard(request.shard);
  auto loaded = std::make_unique<const Campaign>(loadCampaign(request.file, request.sets));  // validates every cell first
  const Campaign& camp = *loaded;
  CampaignLaunch launch;
  launch.name = camp.info.name;
  CampaignRunOptions& o = launch.options;
  o.out_dir = request.out.empty() ? "renders/campaign-" + camp.info.name : request.out;
  o.jobs = request.jobs;
  o.resume = request.resume;
  o.shard = shard;
  o.command = campaignCommandLine(request);
  if (prepare) prepare(camp, o);
  launch.result = runCampaign(camp, o);
  if (request.keep_campaign) {
    // Reachable to the end and never destroyed, not even by the exit handlers
    // (a leak checker at exit still finds it held).
    static auto* kept = new std::vector<const Campaign*>;
    kept->push_back(loaded.release());
  }
  return launch;
}

}  // namespace rmpcatch::campaign
