#pragma once
// Reads the `cue:` section (config/sim.yaml is its schema and defaults) into
// flight::CueParams: the ground cue sensor and its track manager.
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/flight/params.hpp"

namespace rmpcatch::config {

/// Every key is required (the embedded defaults provide them). Throws
/// ConfigError naming file, key and range.
flight::CueParams loadCue(const ConfigNode& cue);

}  // namespace rmpcatch::config
