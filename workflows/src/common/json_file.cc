#include "uavtb/workflows/json_file.h"

#include <fstream>
#include <sstream>

#include "uavtb/core/atomic_file.h"

namespace uavtb::workflows {

StatusOr<Json> ReadJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Status::Error(file.string() + ": not found");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const Json::exception& e) {
    return Status::Error(file.string() + ": not JSON: " + e.what());
  }
}

Status WriteJsonFile(const std::filesystem::path& file, const Json& json) {
  return WriteFileAtomic(file, json.dump(2) + "\n");
}

}  // namespace uavtb::workflows
