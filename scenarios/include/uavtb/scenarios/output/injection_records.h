// What the injectors applied to a frame, as JSON: the one writer behind a
// run's injections.jsonl, datagen's per-frame pose files and `uavtb inject`'s
// records (docs/outputs.md, injections.jsonl).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtb/core/tick.h"
#include "uavtb/render/inject/injector.h"

namespace uavtb::scenarios {

// [{"injector": "gaussian_noise", "params": {"variance": 0.01, ...}}, ...],
// in chain order, each record's parameters in the order it drew them.
nlohmann::ordered_json InjectionRecordsJson(const std::vector<render::InjectionRecord>& records);

// One line of injections.jsonl: {"t_us": t, "camera": camera, "injectors": [...]}\n.
std::string InjectionLine(Tick t, const std::string& camera,
                          const std::vector<render::InjectionRecord>& records);

}  // namespace uavtb::scenarios
