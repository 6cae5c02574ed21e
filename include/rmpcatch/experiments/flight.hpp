#pragma once
// A flight as `rmpcatch run` and the campaigns fly it: a flight::Flight from a
// loaded scenario, with the metrics observer, and (when writing to a folder)
// log.csv, summary.json and the videos. The closed loop itself is src/flight/.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "rmpcatch/experiments/scenario.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"

namespace rmpcatch::experiments {

using flight::FlightMetrics;
using flight::FlightResources;
using flight::kNaN;
using flight::Outcome;
using flight::outcomeName;
using flight::SeriesSample;

struct FlightOptions {
  std::string out_dir;      ///< empty: write nothing
  bool write_log = true;    ///< log.csv (100 Hz time series) when out_dir is set
  bool overwrite = false;   ///< allow replacing a previous flight in out_dir
  bool video = false;       ///< camera.mp4 + chase.mp4 in out_dir
  bool keep_series = false; ///< fill FlightMetrics::series
  /// When set, receives log.csv's text (also without out_dir), e.g. for the Python module.
  std::string* log_csv = nullptr;
};

/// The flight::Flight of a loaded scenario (its off-screen buffer sized for the
/// detector, plus the videos when `with_video`), with `pilot` when given, else
/// the registry's pilot.kind. A parameter that does not fit the model is a
/// ConfigError naming file and key, like every other bad input.
std::unique_ptr<flight::Flight> makeFlight(const ScenarioParams& scenario, bool with_video = false,
                                           std::unique_ptr<flight::Pilot> pilot = nullptr,
                                           FlightResources* resources = nullptr);

/// Runs the flight. Throws ConfigError / sim::ModelError for bad input and
/// std::runtime_error when an output file cannot be written. A failing video
/// encoder does not stop the flight: the summary is written, then the error is
/// rethrown as render::VideoError.
FlightMetrics runFlight(const ScenarioParams& scenario, const FlightOptions& options = {},
                        FlightResources* resources = nullptr);

/// The summary.json document of a flight.
nlohmann::json summaryJson(const ScenarioParams& scenario, const FlightMetrics& m);

}  // namespace rmpcatch::experiments
