// Private pieces of `uavtb tune` (tune.h): the tunable gains, the spec
// reader's helpers and the outputs, shared by tune.cc, tune_spec.cc and
// tune_outputs.cc.
#pragma once

#include <optional>
#include <string_view>

#include "uavtb/control/formation_controller.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/workflows/tune.h"

namespace uavtb::workflows::tune_internal {

inline constexpr double kFailedCost = 1e9;  // a run without a report (or a NaN metric)

// The FormationOptions field behind a tunable key, and its YAML block.
struct GainField {
  double control::FormationOptions::*member = nullptr;
  const char* block = nullptr;  // "gains" | "limits"
};
std::optional<GainField> FindGain(std::string_view key);
// Every tunable key (formation gains and limits).
yaml_reader::Keys GainKeys();

// tune.csv, best.yaml, tune.json and the plots in r.out_dir (atomically).
Status WriteOutputs(const TuneSpec& spec, const TuneResult& r);

}  // namespace uavtb::workflows::tune_internal
