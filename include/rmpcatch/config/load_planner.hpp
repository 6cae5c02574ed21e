#pragma once
// Reads the `planner:` section of the configuration (config/planner.yaml is its
// schema and defaults) into the planner's parameter struct.
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/planner/params.hpp"

namespace rmpcatch::config {

/// Every key is required (the embedded defaults provide them); throws
/// ConfigError naming file, key and allowed range for a bad value, including
/// the cross-key rules (Table 3.1 speeds increasing, region fractions
/// inner < return < recover, exit thresholds on the right side of the enter ones).
planner::PlannerParams loadPlannerParams(const ConfigNode& planner_section);

}  // namespace rmpcatch::config
