// rmpcatch command line. Thin: parses arguments, calls the experiments layer,
// maps errors to exit codes (2 = bad input, 1 = runtime failure).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "rmpcatch/experiments/flight.hpp"
#include "rmpcatch/experiments/scenario.hpp"
#include "rmpcatch/sim/world.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

struct RunArgs {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::vector<std::string> sets;
  bool force = false;
  bool no_log = false;
  bool quiet = false;
  bool video = false;
};

// A flight MuJoCo stopped half-way has no summary.json or log.csv (runFlight
// writes them last); what it leaves is videos cut short, and the folder.
void discardUnfinishedFlight(const std::string& dir, bool folder_existed, bool video) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (video) {
    for (const char* f : {"camera.mp4", "chase.mp4"}) fs::remove(fs::path(dir) / f, ec);
  }
  if (!folder_existed && fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

int runCommand(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed_given) sets.push_back("scenario.seed=" + std::to_string(a.seed));
  const rmpcatch::experiments::ScenarioParams s = rmpcatch::experiments::loadScenario(a.scenario, sets);
  rmpcatch::experiments::FlightOptions o;
  if (a.out.empty()) {
    // The default folder never replaces an earlier flight: renders/<name>-<seed>,
    // then -<seed>.2, -<seed>.3, ... (an explicit --out refuses instead, unless --force).
    const std::string base = "renders/" + s.name + "-" + std::to_string(s.seed);
    o.out_dir = base;
    for (int i = 2; !a.force && std::filesystem::exists(o.out_dir + "/summary.json"); ++i) {
      o.out_dir = base + "." + std::to_string(i);
    }
  } else {
    o.out_dir = a.out;
  }
  o.overwrite = a.force;
  o.write_log = !a.no_log;
  o.video = a.video;
  const bool folder_existed = std::filesystem::exists(o.out_dir);
  rmpcatch::flight::FlightMetrics m;
  try {
    m = rmpcatch::experiments::runFlight(s, o);
  } catch (const rmpcatch::sim::SimulationError&) {
    discardUnfinishedFlight(o.out_dir, folder_existed, a.video);
    throw;  // main(): the one-line message, exit 1
  }
  if (!a.quiet) {
    std::printf("%s: %s after %.2f s (wall %.2f s, %.1fx real time), min clearance %.2f m, plan error at 1 s %.2f m",
                o.out_dir.c_str(), rmpcatch::flight::outcomeName(m.outcome), m.sim_time_s, m.wall_time_s, m.real_time_factor,
                m.min_ground_clearance_m, m.plan_error_1s_m);
    if (m.camera_frames > 0) {
      std::printf(", detector %s, %.0f%% frames valid, mean distance %.2f m", m.detector.c_str(),
                  100.0 * m.valid_detection_fraction, m.mean_distance_m);
    }
    if (m.video_frames > 0) std::printf(", %d video frames", m.video_frames);
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rmpcatch: physics-in-the-loop simulator of an RMP-planned drone-catching drone"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Fly one scenario and write summary.json and log.csv");
  run_cmd->add_option("scenario", run.scenario,
                      "Scenario YAML (keys: docs/CONFIG.md); omitted = the embedded default (the demo)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out, "Output folder (default renders/<scenario.name>-<seed>/)");
  run_cmd->add_option_function<std::uint64_t>(
      "--seed", [&run](std::uint64_t v) { run.seed = v; run.seed_given = true; },
      "Flight seed (overrides scenario.seed)");
  run_cmd->add_option("--set", run.sets, "Override a key: --set target.speed_mps=4 (repeatable)")
      ->type_name("KEY=VALUE");
  run_cmd->add_flag("--force", run.force, "Replace a flight already in the output folder");
  run_cmd->add_flag("--video", run.video, "Also write camera.mp4 (up camera + mode overlay) and chase.mp4 (needs ffmpeg)");
  run_cmd->add_flag("--no-log", run.no_log, "Do not write log.csv");
  run_cmd->add_flag("-q,--quiet", run.quiet, "Print nothing on success");
  const auto campaign_cmds = rmpcatch::app::addCampaignCommands(app);  // campaign, merge, report
  const rmpcatch::app::Command config_cmd = rmpcatch::app::addConfigCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*run_cmd) return runCommand(run);
    if (*config_cmd.sub) return config_cmd.run();
    for (const auto& c : campaign_cmds) {
      if (*c.sub) return c.run();
    }
  } catch (const rmpcatch::experiments::ConfigError& e) {
    std::fprintf(stderr, "rmpcatch: %s\n", e.what());
    return kExitBadInput;
  } catch (const rmpcatch::sim::ModelError& e) {
    std::fprintf(stderr, "rmpcatch: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rmpcatch: %s\n", e.what());
    return kExitFailure;
  }
  return 0;
}
