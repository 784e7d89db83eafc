// PNG plots of a run: top-down trajectories and formation error over time.
#pragma once

#include <filesystem>

#include "run/recorder.h"
#include "uavtb/core/status.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

Status WriteRunPlots(const Scenario& scenario, const Recorder& recorder,
                     const std::filesystem::path& out_dir);

}  // namespace uavtb::scenarios
