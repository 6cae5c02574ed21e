#pragma once
// One closed-loop flight: physics (sim::World) + target path + camera/detector
// + planner + tracking controller, stepped on one integer time base, with the
// outcome rules of SPEC and the per-flight metrics. Writing files is optional
// (campaigns keep only the summary row).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmpcatch/experiments/scenario.hpp"
#include "rmpcatch/planner/params.hpp"

namespace rmpcatch {

namespace render {
class Renderer;
}

/// How a flight ended (summary.json "outcome").
enum class Outcome { kFollowed, kCaught, kLost, kCrashed, kTimeout, kDiverged, kError };
const char* outcomeName(Outcome o);

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A 10 Hz sample of the quantities the campaign plots show over time.
struct SeriesSample {
  double t_s = 0.0;
  int mode = 0;                    ///< planner::Mode as int
  double pixel_error_px = kNaN;    ///< |u, v| of the true target in the real (tilted) camera, noise-free
  double horizontal_error_m = 0.0; ///< carrier-target horizontal distance
  double distance_m = 0.0;
  double altitude_m = 0.0;         ///< carrier clearance above terrain
  double target_clearance_m = 0.0; ///< target height above terrain
  double u_px = kNaN, v_px = kNaN; ///< zero-tilt (A.12) image position of the truth, as the mode switches see it
};

struct FlightMetrics {
  Outcome outcome = Outcome::kTimeout;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;   ///< sim time / wall time
  double loop_wall_time_s = 0.0;   ///< wall time of the stepping loop alone (no model load, no file output)
  double min_ground_clearance_m = std::numeric_limits<double>::infinity();
  double position_rms_error_m = 0.0;  ///< carrier vs commanded trajectory, over control updates
  double time_to_catch_s = kNaN;
  double mean_distance_m = 0.0;       ///< carrier-target distance, mean over log samples
  double final_distance_m = 0.0;
  double mean_pixel_error_px = kNaN;  ///< mean |u, v| of the valid detections (real camera)
  double mean_horizontal_error_m = 0.0;
  std::array<double, planner::kModeCount> time_in_mode_s{};
  std::uint64_t physics_steps = 0;
  // Camera and detector.
  std::string detector = "analytic";
  long camera_frames = 0;
  double detection_rate_hz = 0.0;     ///< camera frames per simulated second
  double valid_detection_fraction = 0.0;
  double max_detection_gap_s = 0.0;   ///< longest time without a valid detection
  /// Rendered detector only: rendered minus analytic (noise-free) over frames
  /// where both are valid.
  double mean_render_analytic_diff_px = kNaN, max_render_analytic_diff_px = kNaN;
  double mean_render_analytic_diff_d_m = kNaN, max_render_analytic_diff_d_m = kNaN;
  long replans = 0;
  double mean_replan_us = 0.0;        ///< wall time of one replanning
  int video_frames = 0;
  std::vector<SeriesSample> series;   ///< 10 Hz samples (FlightOptions::keep_series)
};

struct FlightOptions {
  std::string out_dir;      ///< empty: write nothing
  bool write_log = true;    ///< log.csv (100 Hz time series) when out_dir is set
  bool overwrite = false;   ///< allow replacing a previous flight in out_dir
  bool video = false;       ///< camera.mp4 + chase.mp4 in out_dir
  bool keep_series = false; ///< fill FlightMetrics::series
};

/// Kept across flights by a campaign worker: making a render context costs
/// 0.2–0.5 s, so one renderer per worker is re-bound to each flight's model.
struct FlightResources {
  FlightResources();
  ~FlightResources();
  std::unique_ptr<render::Renderer> renderer;
};

/// Runs the flight. Throws ConfigError / sim::ModelError for bad input and
/// std::runtime_error when an output file cannot be written. A failing video
/// encoder does not stop the flight: the summary is written, then the error is
/// rethrown as render::VideoError.
FlightMetrics runFlight(const ScenarioParams& scenario, const FlightOptions& options = {},
                        FlightResources* resources = nullptr);

/// The summary.json document of a flight.
nlohmann::json summaryJson(const ScenarioParams& scenario, const FlightMetrics& m);

}  // namespace rmpcatch
