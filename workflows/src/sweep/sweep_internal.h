// The parts of `uavtb sweep` (sweep.h): the grid's keys, the breakdown
// points and the outputs (outputs.cc).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavtb/workflows/json_file.h"
#include "uavtb/workflows/sweep.h"

namespace uavtb::workflows::sweep_internal {

// Every bounded metric's, and "all" metrics', breakdown per variant and per
// combination of the levels of the axes after the first.
std::vector<SweepBreakdown> Breakdowns(const SweepSpec& spec, const std::vector<SweepRun>& runs);

// sweep.csv, sweep.json, sweep_<metric>.png, report.html.
Status WriteOutputs(const SweepSpec& spec, const SweepResult& result);

// A level where plots put it: its number, 0 for none, else its index.
double LevelX(const SweepAxis& axis, int level);

std::string ReadText(const std::filesystem::path& p);

}  // namespace uavtb::workflows::sweep_internal
