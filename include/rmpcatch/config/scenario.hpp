#pragma once
// A scenario: the flight's plain parameters (flight/params.hpp) loaded and
// range-checked from a Config in one place, plus the resolved configuration
// they came from (for summary.json).
#include <string>
#include <vector>

#include "rmpcatch/config/config.hpp"
#include "rmpcatch/flight/params.hpp"

namespace rmpcatch::config {

using flight::OutcomeParams;

struct ScenarioParams : flight::FlightParams {
  /// The resolved configuration this was loaded from (for summary.json).
  Config config;
};

/// Loads and checks every section. Throws ConfigError (one line) on bad input.
ScenarioParams loadScenario(const Config& config);
/// The same for a configuration the caller hands over: its tree is kept as it
/// is (not copied; the caller keeps no handle to it), with a fresh resolved
/// record. The result is that of loadScenario(const Config&).
ScenarioParams loadScenario(Config&& config);

/// Defaults + optional scenario file + --set overrides, then loadScenario.
ScenarioParams loadScenario(const std::string& scenario_file, const std::vector<std::string>& sets);

/// Physics steps per period of a rate; throws ConfigError (failAcross: `key` of
/// `node` and sim.timestep_s of `sim`) when the rate does not divide the physics rate.
int stepsPerPeriod(double rate_hz, double timestep_s, const ConfigNode& node, const std::string& key,
                   const ConfigNode& sim);

}  // namespace rmpcatch::config
