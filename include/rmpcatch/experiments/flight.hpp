#pragma once
// One closed-loop flight: physics (sim::World) + target path + camera/detector
// + planner + tracking controller, stepped on one integer time base, with the
// outcome rules of SPEC and the per-flight metrics. Writing files is optional
// (campaigns keep only the summary row).
#include <cstdint>
#include <limits>
#include <string>

#include "rmpcatch/experiments/scenario.hpp"

namespace rmpcatch {

/// How a flight ended (summary.json "outcome").
enum class Outcome { kFollowed, kCaught, kLost, kCrashed, kTimeout, kDiverged };
const char* outcomeName(Outcome o);

struct FlightMetrics {
  Outcome outcome = Outcome::kTimeout;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;   ///< sim time / wall time
  double min_ground_clearance_m = std::numeric_limits<double>::infinity();
  double position_rms_error_m = 0.0;  ///< carrier vs commanded trajectory, over control updates
  double time_to_catch_s = std::numeric_limits<double>::quiet_NaN();
  double mean_distance_m = 0.0;       ///< carrier-target distance, mean over log samples
  double final_distance_m = 0.0;
  std::uint64_t physics_steps = 0;
};

struct FlightOptions {
  std::string out_dir;     ///< empty: write nothing
  bool write_log = true;   ///< log.csv (100 Hz time series) when out_dir is set
  bool overwrite = false;  ///< allow replacing a previous flight in out_dir
};

/// Runs the flight. Throws ConfigError / sim::ModelError for bad input and
/// std::runtime_error when an output file cannot be written.
FlightMetrics runFlight(const ScenarioParams& scenario, const FlightOptions& options = {});

}  // namespace rmpcatch
