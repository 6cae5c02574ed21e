// rmpcatch._core.campaign and report: `rmpcatch campaign` and `rmpcatch
// report` from Python (docs/PYTHON.md "Campaigns"). The work is the campaign
// layer's, through the launcher the CLI calls too (launchCampaign,
// reportCommandLine, resultsReport).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "python_pilot.hpp"
#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/campaign/launch.hpp"
#include "rmpcatch/campaign/replay.hpp"
#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/runner/output.hpp"

namespace rmpcatch::python {

namespace {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

// Set once a flight that may render (the rendered detector) was made here: Mesa's
// threads then exist in this process, and a forked worker that renders would
// miss them (runCampaign's rule: fork before any GL context).
std::atomic<bool> g_rendered{false};

py::dict progressDict(const CampaignProgress& p) {
  py::dict d;
  d["total"] = p.total;
  d["done"] = p.done;
  d["successes"] = p.successes;
  d["failed"] = p.failed;
  d["already_done"] = p.already_done;
  d["elapsed_s"] = p.elapsed_s;
  return d;
}

py::dict flyCampaign(const std::string& file, const std::optional<std::string>& out, int jobs,
                     const std::vector<std::string>& sets, bool resume, const py::object& progress, bool plots,
                     double progress_period_s) {
  if (!(progress_period_s > 0.0)) {
    throw ConfigError("progress_period_s: must be > 0, got " + formatNumber(progress_period_s));
  }
  requireNonEmptyPath(out, "out", "None: renders/campaign-<name>");
  const CampaignRequest request{file, out.value_or(""), jobs, resume, "", sets};

  // The callback runs on this thread with the GIL taken back. An exception in
  // it (or a Ctrl-C seen there) cancels the campaign: no new flight starts,
  // flights in the air finish and are recorded, summary.md is written; then
  // the exception reaches the caller.
  std::atomic<bool> cancel{false};
  std::unique_ptr<py::error_already_set> failure;
  auto prepare = [&](const Campaign& camp, CampaignRunOptions& o) {
    bool renders = false;
    for (const auto& sc : camp.scenarios) {
      renders = renders || sc.perception.detector == flight::PerceptionParams::Detector::kRendered;
    }
    if (renders && g_rendered.load()) {
      throw std::runtime_error(
          "campaign: this process has already flown a rendered-detector flight (OSMesa), so its forked workers "
          "cannot render; fly this campaign from a fresh process (e.g. subprocess or multiprocessing's spawn "
          "context)");
    }
    bool python = false;
    for (const auto& sc : camp.scenarios) python = python || sc.pilot.kind == flight::kHostedPilotKind;
    // The workers are forks of this interpreter: fork as os.fork does, so a
    // Python pilot runs in each worker under that worker's own GIL.
    if (python) setPythonForkHooks(o.before_fork, o.after_fork_parent, o.after_fork_child);
    o.quiet = true;
    o.plots = plots;
    // The end report's default re-flights fly in this process: a rendered one
    // would give the interpreter a GL context, after which no campaign could
    // fork renderers; so a rendered campaign's report flies none here
    // (rmpcatch.replay() or `rmpcatch report DIR --html SITE` make them).
    if (renders) o.replay_failures = 0;
    o.progress_period_s = progress_period_s;
    o.cancel = &cancel;
    o.on_progress = [&](const CampaignProgress& p, bool final) {
      py::gil_scoped_acquire gil;
      if (failure) return;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress.is_none()) progress(progressDict(p), final);
      } catch (py::error_already_set& e) {
        failure = std::make_unique<py::error_already_set>(std::move(e));
        cancel.store(true);
      }
    };
  };
  CampaignLaunch launch;
  withoutGilPythonAdvice([&] { launch = launchCampaign(request, prepare); });
  if (failure) throw std::move(*failure);
  const CampaignRunResult& r = launch.result;
  py::dict d = progressDict(r.progress);
  d["out"] = launch.options.out_dir;
  d["name"] = launch.name;
  d["first_error"] = r.first_error;
  d["retried"] = r.retried;
  d["plots_warning"] = r.plots_warning;
  d["html_warning"] = r.html_warning;
  d["replays_flown"] = r.html_reflown;
  d["cancelled"] = r.cancelled;
  d["command"] = launch.options.command;
  return d;
}

std::string report(const std::vector<std::string>& dirs, const std::optional<std::string>& out,
                   const std::optional<std::string>& notes) {
  const std::string cmd = reportCommandLine(dirs, out.value_or(""), notes.value_or(""));
  std::string md;
  {
    py::gil_scoped_release nogil;
    md = resultsReport(dirs, out ? *out : "RESULTS.md", cmd, notes.value_or(""));
    if (out) writeFileAtomic(*out, md);
  }
  return md;
}

py::dict replay(const std::string& dir, const std::string& flight, const std::optional<std::string>& out, bool force) {
  ReplayResult r;
  {
    py::gil_scoped_release nogil;
    r = replayCampaignFlight(dir, flight, out.value_or(""), force);
  }
  if (r.detector == "rendered") noteRendered();  // this process now has a GL context: no campaign may fork after it
  py::dict d;
  d["dir"] = r.dir;
  d["flight"] = r.id;
  d["outcome"] = r.outcome;
  d["columns_compared"] = r.columns_compared;
  d["reused"] = r.reused;
  d["hash_differs"] = r.hash_differs;
  return d;
}

}  // namespace

void noteRendered() { g_rendered.store(true); }

void noteFlight(const flight::FlightParams& params) {
  if (params.perception.detector == flight::PerceptionParams::Detector::kRendered) g_rendered.store(true);
}

void bindCampaign(py::module_& m) {
  m.def("campaign", &flyCampaign, py::arg("file"), py::arg("out"), py::arg("jobs"), py::arg("sets"), py::arg("resume"),
        py::arg("progress"), py::arg("plots"), py::arg("progress_period_s"),
        "Fly a campaign as `rmpcatch campaign` does; returns the run's counts.");
  m.def("report", &report, py::arg("dirs"), py::arg("out"), py::arg("notes"),
        "The results page of campaign folders as `rmpcatch report` writes it.");
  m.def("replay", &replay, py::arg("dir"), py::arg("flight"), py::arg("out"), py::arg("force"),
        "Fly one campaign flight again into a folder for its 3D replay, as `rmpcatch replay` does.");
}

}  // namespace rmpcatch::python
