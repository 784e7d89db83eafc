// Atomic output: write to a temporary name beside the target, then rename, so
// a killed run never leaves a half file that looks whole.
#pragma once

#include <filesystem>
#include <string_view>

#include "uavtb/core/status.h"

namespace uavtb {

Status WriteFileAtomic(const std::filesystem::path& path, std::string_view contents);

// Temporary name used for `path` while it is being written ("<name>.tmp-<pid>").
std::filesystem::path TempPathFor(const std::filesystem::path& path);

// Renames a finished temporary file onto its final name.
Status CommitTempFile(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace uavtb
