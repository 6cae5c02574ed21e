// rmpcatch command line. Thin: parses arguments, calls the experiments layer,
// maps errors to exit codes (2 = bad input, 1 = runtime failure).
#include <CLI/CLI.hpp>

#include <signal.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/sim/world.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

struct RunArgs {
  std::string scenario;
  std::string out;
  std::string seed;  ///< as typed: checked by the scenario.seed rule (one parser for CLI, YAML and Python)
  bool seed_given = false;
  std::vector<std::string> sets;
  bool force = false;
  bool no_log = false;
  bool quiet = false;
  bool video = false;
};

std::atomic<bool> g_cancel{false};

// First SIGINT/SIGTERM/SIGHUP: stop the flight at the next step and remove what
// it had staged; any second one of them ends the process at once.
void onRunSignal(int) {
  g_cancel.store(true);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
}

int runCommand(const RunArgs& a) {
  rmpcatch::config::Config c = rmpcatch::config::Config::defaults();
  if (!a.scenario.empty()) c.overlayFile(a.scenario);
  for (const auto& set : a.sets) c.overlaySet(set);
  if (a.seed_given) c.overlayKey("scenario.seed", YAML::Node(a.seed), "--seed");
  const rmpcatch::config::ScenarioParams s = rmpcatch::config::loadScenario(c);
  rmpcatch::runner::FlightOptions o;
  std::unique_ptr<rmpcatch::runner::FlightFolder> folder;
  if (a.out.empty()) {
    // The default folder never replaces an earlier flight, nor one another
    // process is writing: renders/<name>-<seed>, then -<seed>.2, -<seed>.3, ...
    // (an explicit --out refuses instead, unless --force).
    const std::string base = "renders/" + s.name + "-" + std::to_string(s.seed);
    if (a.force) folder = std::make_unique<rmpcatch::runner::FlightFolder>(base, true);
    for (int i = 1; !folder; ++i) {
      if (i > 100000) throw std::runtime_error(base + ": no free folder name");
      folder = rmpcatch::runner::FlightFolder::tryClaim(i == 1 ? base : base + "." + std::to_string(i));
    }
  } else {
    folder = std::make_unique<rmpcatch::runner::FlightFolder>(a.out, a.force);
  }
  o.folder = folder.get();
  o.write_log = !a.no_log;
  o.video = a.video;
  o.cancel = &g_cancel;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, onRunSignal);
  rmpcatch::flight::FlightMetrics m;
  try {
    m = rmpcatch::runner::runFlight(s, o);
  } catch (const rmpcatch::runner::FlightCancelled&) {
    const std::string dir = folder->dir();
    folder.reset();  // the staging folder goes
    std::fprintf(stderr, "rmpcatch: interrupted: nothing written to %s\n", dir.c_str());
    return 130;
  }
  const std::string& out_dir = folder->dir();
  if (!a.quiet) {
    std::printf("%s: %s after %.2f s (wall %.2f s, %.1fx real time), min clearance %.2f m, plan error at 1 s %.2f m",
                out_dir.c_str(), rmpcatch::flight::outcomeName(m.outcome), m.sim_time_s, m.wall_time_s, m.real_time_factor,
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
  run_cmd->add_option_function<std::string>(
      "--seed", [&run](const std::string& v) { run.seed = v; run.seed_given = true; },
      "Flight seed, 0 ... 18446744073709551615 (overrides scenario.seed)");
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
  } catch (const rmpcatch::config::ConfigError& e) {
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
