#pragma once
// A scenario: everything one flight needs, loaded and range-checked from a
// Config in one place. The runner takes only this struct.
#include <cstdint>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/control/controller_params.hpp"
#include "rmpcatch/experiments/config.hpp"
#include "rmpcatch/experiments/load_perception.hpp"
#include "rmpcatch/planner/params.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch {

struct OutcomeParams {
  double lost_after_s = 1.0;
  double catch_horizontal_m = 0.6;
  double catch_vertical_m = 0.25;
  double max_distance_m = 1000.0;
  double max_speed_mps = 100.0;
};

struct ScenarioParams {
  std::string name = "demo";
  std::uint64_t seed = 1;
  double duration_s = 40.0;
  std::string pilot = "planner";  ///< planner | waypoints | hover
  bool catch_enabled = true;

  Vec3 carrier_start = Vec3(0, 0, 10);
  double carrier_yaw_rad = 0.0;
  double cruise_speed_mps = 3.0;
  double hold_s = 1.0;
  std::vector<Vec3> carrier_waypoints;

  std::string target_start = "relative";  ///< relative | absolute
  double target_distance_min_m = 5.0;
  double target_distance_max_m = 15.0;
  double target_pixel_error_px = 200.0;
  Vec3 target_position = Vec3(3, 0, 16);
  sim::TargetPathParams target_path;

  sim::WorldParams world;
  double motors_off_at_s = -1.0;  ///< failure injection; negative = never
  double planner_rate_hz = 10.0;
  double log_rate_hz = 100.0;
  OutcomeParams outcome;
  control::ControllerParams controller;
  planner::PlannerParams planner;
  PerceptionConfig perception;

  /// The resolved configuration this was loaded from (for summary.json).
  Config config;
};

/// Loads and checks every section. Throws ConfigError (one line) on bad input.
ScenarioParams loadScenario(const Config& config);

/// Defaults + optional scenario file + --set overrides, then loadScenario.
ScenarioParams loadScenario(const std::string& scenario_file, const std::vector<std::string>& sets);

/// Physics steps per period of a rate; throws ConfigError naming `key` when the
/// rate does not divide the physics rate.
int stepsPerPeriod(double rate_hz, double timestep_s, const ConfigNode& node, const std::string& key);

}  // namespace rmpcatch
