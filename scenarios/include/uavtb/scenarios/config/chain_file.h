// Injector chains in a file of their own (`uavtb inject --chain`), read
// with the scenario file's rules and messages.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// An injector chain on its own, in a YAML file:
//   seed: 1                  # optional, default 1
//   camera: follower/nose    # optional: the stream instance, default "image"
//   injectors:               # required, applied in order
//     - {type: gaussian_noise, variance: 0.01}
struct ChainFile {
  std::filesystem::path source;
  std::uint64_t seed = 1;
  std::string camera = "image";
  std::vector<InjectorConfig> injectors;
};
StatusOr<ChainFile> LoadChainFile(const std::filesystem::path& path);
StatusOr<ChainFile> LoadChainText(const std::string& yaml, const std::string& source_name);

}  // namespace uavtb::scenarios
