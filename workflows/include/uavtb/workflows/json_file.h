// JSON files of the workflows (reports, records, baselines, indexes): read
// with one clear error naming the file, written atomically with a trailing
// newline (two-space indent), so a killed process leaves no half file.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "uavtb/core/status.h"

namespace uavtb::workflows {

using Json = nlohmann::ordered_json;

// The parsed file. Errors (Status::Error): "<file>: not found",
// "<file>: not JSON: <parser's message>".
StatusOr<Json> ReadJsonFile(const std::filesystem::path& file);

// dump(2) + "\n" through WriteFileAtomic.
Status WriteJsonFile(const std::filesystem::path& file, const Json& json);

}  // namespace uavtb::workflows
