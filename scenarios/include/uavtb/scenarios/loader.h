// Scenario loader and validator. Everything is checked before the first
// step: unknown keys, wrong types, out-of-range values, missing files and
// references to undefined vehicles or cameras. The first problem found is
// returned as one message "file:line: key 'k': what" (core InputErrorMessage).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/scenarios/config/overrides.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// The metric names an expectation may name (docs/scenarios.md, Metrics); the
// runner computes each of them.
const std::vector<std::string>& KnownMetrics();

// Where worlds/ and scenarios/ live: $UAVTB_DATA_DIR if set, else the source tree.
std::filesystem::path DataRoot();

// Loads and validates a scenario file. Relative file references (world,
// vehicle template) resolve against the scenario file's folder first, then
// against DataRoot()/worlds; the resolved paths are absolute. `overrides`
// change keys of the document before it is validated (config/overrides.h);
// a message about the result names them.
StatusOr<Scenario> LoadScenarioFile(const std::filesystem::path& path,
                                    const std::vector<ScenarioOverride>& overrides = {});

// Same, from text; `source_name` is used in messages and `base_dir` for paths.
StatusOr<Scenario> LoadScenarioText(const std::string& yaml, const std::string& source_name,
                                    const std::filesystem::path& base_dir,
                                    const std::vector<ScenarioOverride>& overrides = {});

// The default scenario (scenarios/leader_follower.yaml, compiled in).
StatusOr<Scenario> LoadDefaultScenario(const std::vector<ScenarioOverride>& overrides = {});
const std::string& DefaultScenarioText();

}  // namespace uavtb::scenarios
