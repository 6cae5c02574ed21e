#pragma once
// Reads the `pilot:` section of the configuration: pilot.kind (config/sim.yaml)
// and each registered pilot's own section pilot.<kind>, whose schema and
// defaults are the pilot's own (its loader, in its file: docs/PILOTS.md).
#include <yaml-cpp/yaml.h>

#include "rmpcatch/config/config.hpp"
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::config {

/// The defaults of one pilot's section, {key: value} in its loader's order
/// (null for an entry without a loader). A default outside its own range is a
/// std::logic_error (a pilot's bug, not the user's).
YAML::Node pilotSectionDefaults(const flight::PilotEntry& entry);
/// Every registered pilot's section defaults, {kind: {key: value}}, in
/// registry order: Config::defaults adds them under pilot:.
YAML::Node pilotSectionDefaults();

/// pilot.kind and every registered pilot's section (each is read, range-checked
/// and recorded, whichever pilot flies); throws ConfigError naming file, key
/// and allowed range.
flight::PilotParams loadPilotParams(const ConfigNode& pilot_section);

}  // namespace rmpcatch::config
