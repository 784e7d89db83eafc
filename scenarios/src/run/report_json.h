// report.json (deterministic: metrics, expectations, verdicts, rates) and
// timing.json (wall-clock: real-time factor, per-stage timings), kept apart
// so the same scenario and seed give a byte-identical report.json.
#pragma once

#include <string>

#include "build/builder.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

std::string ReportJson(const Scenario& scenario, const RunState& run, const RunResult& result);
std::string TimingJson(const Scenario& scenario, const RunResult& result);

}  // namespace uavtb::scenarios
