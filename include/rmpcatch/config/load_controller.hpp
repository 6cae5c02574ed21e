#pragma once
// Reads the `controller:` section of the configuration (config/controller.yaml
// is its schema and defaults) into the control layer's parameter struct.
#include "rmpcatch/control/controller_params.hpp"
#include "rmpcatch/config/config.hpp"

namespace rmpcatch::config {

/// Every key is required (the embedded defaults provide them); throws
/// ConfigError naming file, key and allowed range for a bad value.
control::ControllerParams loadControllerParams(const ConfigNode& controller_section);

}  // namespace rmpcatch::config
