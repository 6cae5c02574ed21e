#pragma once
// A flight as `rmpcatch run` and the campaigns fly it: a flight::Flight from a
// loaded scenario, with the metrics observer, and (when writing to a folder)
// log.csv, summary.json and the videos. The closed loop itself is src/flight/.
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "rmpcatch/runner/output.hpp"
#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"

namespace rmpcatch::runner {

using config::ScenarioParams;

using flight::FlightMetrics;
using flight::FlightResources;
using flight::kNaN;
using flight::Outcome;
using flight::outcomeName;
using flight::SeriesSample;

/// The flight was stopped by FlightOptions::cancel (a signal); nothing was written.
class FlightCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FlightOptions {
  std::string out_dir;      ///< empty: write nothing (claimed as a FlightFolder for the flight)
  /// A folder the caller has claimed already (e.g. `run`'s default folder); then out_dir is unused.
  FlightFolder* folder = nullptr;
  /// Checked every physics step: when it turns true the flight stops and
  /// FlightCancelled is thrown (the staging folder is removed).
  const std::atomic<bool>* cancel = nullptr;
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

/// Compiles the scene the scenario flies (its model file, terrain, decoys),
/// without flying or rendering, into `scenes`: throws sim::ModelError for a
/// model MuJoCo refuses; the checked scene stays in the cache (compiled there
/// unless it holds one of the same key), for flights to reuse.
void checkModel(const ScenarioParams& scenario, sim::SceneCache& scenes);
/// What checkModel compiles, as a key: equal keys, the same model.
std::string modelKey(const ScenarioParams& scenario);

/// Runs the flight. Throws ConfigError / sim::ModelError for bad input,
/// FolderBusy / FolderTaken for an output folder another process writes or
/// that holds a flight, and std::runtime_error when an output file cannot be
/// written. The folder receives the whole flight at the end or nothing. A
/// failing video encoder does not stop the flight: the summary is written
/// (without the failed videos), then the error is rethrown as render::VideoError.
/// `pilot`, when given, flies instead of the registry's pilot.kind (e.g. a
/// pilot written in Python); the scenario's pilot.kind should then name it.
FlightMetrics runFlight(const ScenarioParams& scenario, const FlightOptions& options = {},
                        FlightResources* resources = nullptr, std::unique_ptr<flight::Pilot> pilot = nullptr);

/// The summary.json document of a flight.
nlohmann::json summaryJson(const ScenarioParams& scenario, const FlightMetrics& m);

}  // namespace rmpcatch::runner
