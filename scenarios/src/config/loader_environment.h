// The scenario's `environment` block (docs/scenarios.md, Environment): sun,
// time of day, sky light and ground material, private to the loader.
#pragma once

#include <filesystem>
#include <optional>

#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/sim/environment.h"

namespace uavtb::scenarios {

// Reads `parent.environment` into `out` (absent: `out` unchanged) and checks
// it against `world_file` (unless empty): a ground material or sun light the
// world lacks. Problems are reported at the key they concern.
void ReadEnvironment(const yaml_reader::Map& parent, const std::filesystem::path& world_file,
                     sim::EnvironmentOptions& out);

}  // namespace uavtb::scenarios
