// Chain files for `uavtb inject` (config/chain_file.h).
#include "uavtb/scenarios/config/chain_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "uavtb/core/atomic_file.h"
#include "uavtb/core/tick.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/config/yaml_reader.h"

namespace uavtb::scenarios {

namespace fs = std::filesystem;
using yaml_reader::Document;
using yaml_reader::Map;
using yaml_reader::Value;

StatusOr<ChainFile> LoadChainText(const std::string& yaml, const std::string& source_name) {
  StatusOr<YAML::Node> root = yaml_reader::ParseMappingDocument(yaml, source_name);
  if (!root.ok()) return root.status();
  Document doc(source_name);
  ChainFile chain;
  chain.source = source_name;
  try {
    const Value top(doc, root.value(), "", root.value().Mark().line + 1);
    if (const std::optional<Map> m =
            Map::Open(top, {"seed", "camera", "injectors"}, {"injectors"})) {
      m->Read("seed", chain.seed);
      m->Read("camera", chain.camera);
      const std::vector<Value> items = m->Get("injectors")->AsList().value_or(std::vector<Value>{});
      for (const Value& item : items) {
        if (doc.failed()) break;
        ParseInjector(item, chain.injectors.emplace_back());
      }
      CheckChainOrder(items, chain.injectors);
    }
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (doc.failed()) return doc.status();
  return chain;
}

StatusOr<ChainFile> LoadChainFile(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    return Status::Error(InputErrorMessage(name, 0, "", "chain file not found"));
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) return Status::Error(InputErrorMessage(name, 0, "", "cannot read the chain file"));
  return LoadChainText(text.str(), name);
}

}  // namespace uavtb::scenarios
