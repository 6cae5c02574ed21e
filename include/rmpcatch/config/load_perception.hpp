#pragma once
// Reads the `camera:`, `detector:` and `video:` sections (config/perception.yaml
// is their schema and defaults) into flight::PerceptionParams.
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/flight/params.hpp"

namespace rmpcatch::config {

/// `root` is the configuration's root node; every key is required (the embedded
/// defaults provide them). `thesis_world`: world.profile is thesis (the
/// `auto` keys follow it). Throws ConfigError naming file, key and range.
flight::PerceptionParams loadPerception(const ConfigNode& root, bool thesis_world);

}  // namespace rmpcatch::config
