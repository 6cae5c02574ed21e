// `rmpcatch campaign`, `rmpcatch merge` and `rmpcatch report`: argument parsing
// and printing only; the work is the campaign layer's (launchCampaign, the
// launcher rmpcatch.campaign() shares; mergeCampaignDirs; resultsReport).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/html_report.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/campaign/replay.hpp"
#include "rmpcatch/runner/output.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::app {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

namespace {

struct CampaignArgs {
  std::string file;
  std::string out;
  int jobs = 1;
  bool resume = false;
  std::string shard;
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_plots = false;
  bool no_html = false;
  std::size_t replay_failures = 0;
  const CLI::Option* replay_failures_given = nullptr;  ///< count() 0: the report's default
  std::size_t replay_successes = 0;
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> dirs;
  bool quiet = false;
  bool no_plots = false;
  bool no_html = false;
  bool allow_missing = false;
};

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
  std::string notes;
  std::string html;
  std::size_t replay_failures = 0;
  const CLI::Option* replay_failures_given = nullptr;  ///< count() 0: the report's default
  std::size_t replay_successes = 0;
};

/// --replay-failures as given, or unset (the report's default: one failed flight per failing cell, up to a cap).
std::optional<std::size_t> givenFailures(const CLI::Option* o, std::size_t v) {
  return o && o->count() ? std::optional<std::size_t>(v) : std::nullopt;
}

struct ReplayArgs {
  std::string dir;
  std::string flight;
  std::string out;
  bool force = false;
  bool quiet = false;
};

std::atomic<bool> g_cancel{false};

constexpr int kCancelSignals[] = {SIGINT, SIGTERM, SIGHUP};

// First SIGINT/SIGTERM/SIGHUP: start no new flight, let running ones finish and
// be recorded (a cluster's time limit sends SIGTERM first); any second one of
// them, the same or another, ends the process at once.
void onCancelSignal(int) {
  g_cancel.store(true);
  for (int s : kCancelSignals) ::signal(s, SIG_DFL);
}

int campaignCommand(const CampaignArgs& a) {
  CampaignRequest request{a.file, a.out, a.jobs, a.resume, a.shard, a.sets};
  request.keep_campaign = true;  // the process ends after the run
  const CampaignLaunch launch = launchCampaign(request, [&a](const Campaign& camp, CampaignRunOptions& o) {
    o.quiet = a.quiet;
    o.plots = !a.no_plots;
    o.html = !a.no_html;
    o.replay_failures = givenFailures(a.replay_failures_given, a.replay_failures);
    o.replay_successes = a.replay_successes;
    if (!a.quiet) o.on_progress = makeProgressPrinter(camp.info.name, ::isatty(::fileno(stderr)) != 0);
    if (!a.quiet && !::isatty(::fileno(stderr))) o.progress_period_s = 2.0;
    o.cancel = &g_cancel;
    for (int s : kCancelSignals) ::signal(s, onCancelSignal);
  });
  for (int s : kCancelSignals) ::signal(s, SIG_DFL);
  const CampaignRunResult& r = launch.result;
  const CampaignRunOptions& o = launch.options;
  if (!r.plots_warning.empty()) std::fprintf(stderr, "rmpcatch: warning: %s\n", r.plots_warning.c_str());
  if (!r.html_warning.empty()) std::fprintf(stderr, "rmpcatch: warning: %s\n", r.html_warning.c_str());
  const auto& p = r.progress;
  if (!a.quiet) {
    const std::string retried =
        r.retried ? ", " + std::to_string(r.retried) + " of them flown again after an error" : std::string();
    std::printf("%s: %zu flights flown this run%s (%zu were already recorded), %zu of %zu recorded successes; %s/%s\n",
                launch.name.c_str(), p.done, retried.c_str(), p.already_done, p.successes, p.done + p.already_done,
                o.out_dir.c_str(), kSummaryFile);
    if (r.html_written) {
      const std::string flown =
          r.html_reflown ? "; " + std::to_string(r.html_reflown) +
                               " flights flown again for their 3D replay (failed ones, worst cell first)"
                         : std::string();
      std::printf("open %s/index.html in a browser%s\n", defaultHtmlDir(o.out_dir).c_str(), flown.c_str());
    }
  }
  if (r.cancelled) {
    std::fprintf(stderr, "rmpcatch: interrupted: %zu flights recorded in %s; --resume continues\n",
                 p.done + p.already_done, o.out_dir.c_str());
    return 130;
  }
  if (p.failed) {
    std::fprintf(stderr, "rmpcatch: %zu %s in error, recorded with outcome error (first: %s); --resume flies %s again\n",
                 p.failed, p.failed == 1 ? "flight ended" : "flights ended", r.first_error.c_str(),
                 p.failed == 1 ? "it" : "them");
    return 1;
  }
  return 0;
}

int mergeCommand(const MergeArgs& a) {
  const MergeReport rep = mergeCampaignDirs(a.out, a.dirs);
  if (!a.no_plots) {
    const std::string w = runPlotsScript(a.out, a.quiet);
    if (!w.empty()) std::fprintf(stderr, "rmpcatch: warning: %s\n", w.c_str());
  }
  if (!a.no_html) {
    const std::string w = writeCampaignHtml(a.out);
    if (!w.empty()) std::fprintf(stderr, "rmpcatch: warning: %s\n", w.c_str());
  }
  if (!a.quiet) std::printf("merged %zu flights from %zu folders into %s\n", rep.rows, a.dirs.size(), a.out.c_str());
  auto listed = [](const std::vector<std::string>& v) {
    std::string list;
    for (std::size_t i = 0; i < v.size() && i < 10; ++i) list += (i ? ", " : "") + v[i];
    return v.size() > 10 ? list + ", ..." : list;
  };
  if (!rep.missing.empty()) {
    std::fprintf(stderr, "rmpcatch: %zu flights missing (%s); fill them with: rmpcatch campaign FILE --resume --out %s\n",
                 rep.missing.size(), listed(rep.missing).c_str(), a.out.c_str());
  }
  if (!rep.errors.empty()) {
    std::fprintf(stderr,
                 "rmpcatch: %zu flights ended in error (%s); fly them again with: rmpcatch campaign FILE --resume --out %s\n",
                 rep.errors.size(), listed(rep.errors).c_str(), a.out.c_str());
  }
  if (!rep.missing.empty() || !rep.errors.empty()) return a.allow_missing ? 0 : 1;
  return 0;
}

int reportCommand(const ReportArgs& a) {
  if (!a.html.empty()) {
    HtmlReportOptions ho;
    ho.replay_failures = givenFailures(a.replay_failures_given, a.replay_failures);
    ho.replay_successes = a.replay_successes;
    const HtmlReport r = writeHtmlReport(a.dirs, a.html, ho);
    // Replays asked for and not made fail the command; the default's are best effort (a warning).
    const bool asked = ho.replay_failures.has_value() || ho.replay_successes;
    if (!r.warning.empty()) std::fprintf(stderr, "rmpcatch: warning: %s\n", r.warning.c_str());
    for (const auto& e : r.replay_errors) std::fprintf(stderr, "rmpcatch: %s%s\n", asked ? "" : "warning: ", e.c_str());
    std::printf("%s/index.html: %zu campaigns, %zu flights in the tables, %zu flight pages, %zu with a 3D replay"
                "%s\n",
                a.html.c_str(), r.campaigns, r.flight_rows, r.flight_pages, r.replays,
                r.reflown ? (" (" + std::to_string(r.reflown) + " flown again, each reproducing its row)").c_str() : "");
    // A flight that did not reproduce its row: the site is written, without its replay; exit 1.
    if (!r.replay_errors.empty() && asked) return 1;
    if (a.out.empty()) return 0;  // the markdown page only when asked for with --out
  }
  const std::string cmd = reportCommandLine(a.dirs, a.out, a.notes);
  const std::string md = resultsReport(a.dirs, a.out.empty() ? "RESULTS.md" : a.out, cmd, a.notes);
  if (a.out.empty()) {
    std::fputs(md.c_str(), stdout);
  } else {
    writeFileAtomic(a.out, md);
  }
  return 0;
}

int replayCommand(const ReplayArgs& a) {
  const ReplayResult r = replayCampaignFlight(a.dir, a.flight, a.out, a.force);
  if (!a.quiet) {
    if (r.reused) {
      std::printf("%s: the replay of %s is there already (%s); open it with rmpcatch report %s --html SITE\n",
                  r.dir.c_str(), r.id.c_str(), r.outcome.c_str(), shellWord(a.dir).c_str());
    } else {
      std::printf("%s: %s flown again (%s), its results.csv row reproduced (%zu columns)%s; "
                  "its 3D replay: rmpcatch report %s --html SITE\n",
                  r.dir.c_str(), r.id.c_str(), r.outcome.c_str(), r.columns_compared,
                  r.hash_differs ? " although the campaign file now hashes differently" : "",
                  shellWord(a.dir).c_str());
    }
  }
  return 0;
}

}  // namespace

std::vector<Command> addCampaignCommands(CLI::App& app) {
  std::vector<Command> cmds;

  auto ca = std::make_shared<CampaignArgs>();
  CLI::App* c = app.add_subcommand("campaign", "Fly a grid of scenario cells x seeds in parallel (docs/CAMPAIGNS.md)");
  c->add_option("campaign", ca->file, "Campaign YAML (e.g. config/campaigns/thesis_follow.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", ca->out, "Results folder (default renders/campaign-<name>/)");
  c->add_option("-j,--jobs", ca->jobs, "Parallel flights (worker processes, each with its own simulator and renderer)")
      ->check(CLI::Range(1, 256));
  c->add_flag("--resume", ca->resume,
              "Continue an interrupted campaign: fly only flights missing from results.csv or recorded as error");
  c->add_option("--shard", ca->shard, "Fly only shard K of N (flights with global index % N == K-1)")
      ->type_name("K/N");
  c->add_option("--set", ca->sets, "Override a key in every cell: --set detector.kind=rendered (repeatable)")
      ->type_name("KEY=VALUE");
  c->add_flag("-q,--quiet", ca->quiet, "No progress and no final line");
  c->add_flag("--no-plots", ca->no_plots, "Do not run scripts/plots.py at the end");
  c->add_flag("--no-html", ca->no_html, "Do not write the HTML report (DIR/report/index.html) at the end");
  ca->replay_failures_given =
      c->add_option("--replay-failures", ca->replay_failures,
                    "The end report flies this many failed flights again (one per cell in turn, worst cell first) into "
                    "DIR/replays for their 3D replay (default: one per failing cell, at most " +
                        std::to_string(kDefaultReplayFailures) + "; 0: none)")
          ->check(CLI::Range(0, 100000));
  c->add_option("--replay-successes", ca->replay_successes, "... and this many successful ones")
      ->check(CLI::Range(0, 100000));
  cmds.push_back({c, [ca] { return campaignCommand(*ca); }});

  auto ma = std::make_shared<MergeArgs>();
  CLI::App* m = app.add_subcommand("merge", "Combine shard folders of one campaign into one results folder");
  m->add_option("out", ma->out, "Merged results folder (must not exist or be empty)")->required();
  m->add_option("dirs", ma->dirs, "Shard results folders")->required()->check(CLI::ExistingDirectory);
  m->add_flag("-q,--quiet", ma->quiet, "Print only problems");
  m->add_flag("--no-plots", ma->no_plots, "Do not run scripts/plots.py");
  m->add_flag("--no-html", ma->no_html, "Do not write the HTML report (OUT/report/index.html)");
  m->add_flag("--allow-missing", ma->allow_missing, "Exit 0 even when flights are missing or ended in error");
  cmds.push_back({m, [ma] { return mergeCommand(*ma); }});

  auto ra = std::make_shared<ReportArgs>();
  CLI::App* r = app.add_subcommand("report", "Write the thesis-vs-ours results page from campaign folders");
  r->add_option("dirs", ra->dirs, "Campaign results folders")->required()->check(CLI::ExistingDirectory);
  r->add_option("--out", ra->out, "Markdown file to write (e.g. docs/RESULTS.md); default stdout");
  r->add_option("--notes", ra->notes, "Markdown appended verbatim (the discussion)")->check(CLI::ExistingFile);
  r->add_option("--html", ra->html,
                "Write the HTML report (static site: overview, flight table, flight pages, 3D replay) into this folder; "
                "DIRs may be campaign folders or rmpcatch run folders")
      ->type_name("SITE");
  ra->replay_failures_given =
      r->add_option("--replay-failures", ra->replay_failures,
                    "With --html: fly this many failed flights of each campaign again (one per cell in turn, worst "
                    "cell first) into DIR/replays for their 3D replay; each must reproduce its results.csv row "
                    "(default: one per failing cell, at most " +
                        std::to_string(kDefaultReplayFailures) + "; 0: none)")
          ->check(CLI::Range(0, 100000));
  r->add_option("--replay-successes", ra->replay_successes, "With --html: ... and this many successful ones")
      ->check(CLI::Range(0, 100000));
  cmds.push_back({r, [ra] { return reportCommand(*ra); }});

  auto pa = std::make_shared<ReplayArgs>();
  CLI::App* p = app.add_subcommand(
      "replay", "Fly one campaign flight again, alone, into a folder with log.csv and replay.csv for its 3D replay "
                "(it must reproduce its results.csv row)");
  p->add_option("dir", pa->dir, "Campaign results folder")->required()->check(CLI::ExistingDirectory);
  p->add_option("--flight", pa->flight, "The flight: CELL.INDEX, as the report's flight table names it")
      ->required()
      ->type_name("CELL.INDEX");
  p->add_option("--out", pa->out, "Flight folder to write (default DIR/replays/CELL.INDEX)");
  p->add_flag("--force", pa->force, "Fly it again even when the folder holds its replay (or replace what it holds)");
  p->add_flag("-q,--quiet", pa->quiet, "No final line");
  cmds.push_back({p, [pa] { return replayCommand(*pa); }});
  return cmds;
}

}  // namespace rmpcatch::app
