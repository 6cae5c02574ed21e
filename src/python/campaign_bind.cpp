// rmpcatch._core.campaign and report: `rmpcatch campaign` and `rmpcatch
// report` from Python (docs/PYTHON.md "Campaigns"). The work is the
// experiments layer's (runCampaign, resultsReport), as for the CLI.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "rmpcatch/experiments/campaign.hpp"
#include "rmpcatch/experiments/campaign_results.hpp"
#include "rmpcatch/experiments/output.hpp"
#include "rmpcatch/experiments/output.hpp"

namespace rmpcatch::python {

namespace {

using namespace rmpcatch::experiments;

// Set once a flight that may render (the rendered detector) was made here: Mesa's
// threads then exist in this process, and a forked worker that renders would
// miss them (runCampaign's rule: fork before any GL context).
std::atomic<bool> g_rendered{false};

/// A shell word, as the CLI records its command line.
std::string word(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t'\"$`\\[]{}*?;&|<>()") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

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

py::dict campaign(const std::string& file, const std::optional<std::string>& out, int jobs,
                  const std::vector<std::string>& sets, bool resume, const py::object& progress, bool plots,
                  double progress_period_s) {
  if (jobs < 1 || jobs > 256) throw ConfigError("--jobs: must be in [1, 256], got " + std::to_string(jobs));
  if (!(progress_period_s > 0.0)) {
    throw ConfigError("progress_period_s: must be > 0, got " + std::to_string(progress_period_s));
  }
  requireNonEmptyPath(out, "out", "None: renders/campaign-<name>");
  const Campaign camp = loadCampaign(file, sets);  // validates every cell first
  bool renders = false;
  for (const auto& sc : camp.scenarios) renders = renders || sc.perception.detector == flight::PerceptionParams::Detector::kRendered;
  if (renders && g_rendered.load()) {
    throw std::runtime_error(
        "campaign: this process has already flown a rendered-detector flight (OSMesa), so its forked workers cannot "
        "render; fly this campaign from a fresh process (e.g. subprocess or multiprocessing's spawn context)");
  }
  CampaignRunOptions o;
  o.out_dir = out ? *out : "renders/campaign-" + camp.info.name;
  o.jobs = jobs;
  o.resume = resume;
  o.quiet = true;
  o.plots = plots;
  o.progress_period_s = progress_period_s;
  // The command line of the CLI that does the same (campaign.json, summary.md).
  std::string cmd = "rmpcatch campaign " + word(experiments::recordedPath(file));
  if (out) cmd += " --out " + word(experiments::recordedPath(*out));
  cmd += " --jobs " + std::to_string(jobs);
  if (resume) cmd += " --resume";
  for (const auto& s : sets) cmd += " --set " + word(s);
  if (!plots) cmd += " --no-plots";
  o.command = cmd;

  // The callback runs on this thread with the GIL taken back. An exception in
  // it (or a Ctrl-C seen there) cancels the campaign: no new flight starts,
  // flights in the air finish and are recorded, summary.md is written; then
  // the exception reaches the caller.
  std::atomic<bool> cancel{false};
  std::unique_ptr<py::error_already_set> failure;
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
  CampaignRunResult r;
  withoutGilPythonAdvice([&] { r = runCampaign(camp, o); });
  if (failure) throw std::move(*failure);
  py::dict d = progressDict(r.progress);
  d["out"] = o.out_dir;
  d["name"] = camp.info.name;
  d["first_error"] = r.first_error;
  d["retried"] = r.retried;
  d["plots_warning"] = r.plots_warning;
  d["cancelled"] = r.cancelled;
  d["command"] = cmd;
  return d;
}

std::string report(const std::vector<std::string>& dirs, const std::optional<std::string>& out,
                   const std::optional<std::string>& notes) {
  std::string cmd = "rmpcatch report";
  for (const auto& d : dirs) cmd += " " + word(experiments::recordedPath(d));
  if (out) cmd += " --out " + word(experiments::recordedPath(*out));
  if (notes) cmd += " --notes " + word(*notes);
  std::string md;
  {
    py::gil_scoped_release nogil;
    md = resultsReport(dirs, out ? *out : "RESULTS.md", cmd, notes.value_or(""));
    if (out) writeFileAtomic(*out, md);
  }
  return md;
}

}  // namespace

void noteFlight(const flight::FlightParams& params) {
  if (params.perception.detector == flight::PerceptionParams::Detector::kRendered) g_rendered.store(true);
}

void bindCampaign(py::module_& m) {
  m.def("campaign", &campaign, py::arg("file"), py::arg("out"), py::arg("jobs"), py::arg("sets"), py::arg("resume"),
        py::arg("progress"), py::arg("plots"), py::arg("progress_period_s"),
        "Fly a campaign as `rmpcatch campaign` does; returns the run's counts.");
  m.def("report", &report, py::arg("dirs"), py::arg("out"), py::arg("notes"),
        "The results page of campaign folders as `rmpcatch report` writes it.");
}

}  // namespace rmpcatch::python
