// Every injector a camera chain may name (docs/injectors.md): its YAML type,
// its option fields (option_fields.h) and its factory, in one table, so the
// loader, the builder and the `inject` command agree on the same list.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavtb/render/inject/injector.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// The injector types, in documentation order.
const yaml_reader::Keys& InjectorTypes();

// Parses one chain entry {type: <injector>, <its options>} into *out: the
// type first (with a suggestion), then the options that type accepts, then
// the options' own Validate(). Problems go to the item's document.
void ParseInjector(const yaml_reader::Value& item, InjectorConfig& out);

// Checks the order rules of a parsed chain: a sub-frame injector
// (exposure_blur, rolling_shutter) re-renders the scene, so it must come first
// and there may be only one. `items` are the chain's YAML entries.
void CheckChainOrder(const std::vector<yaml_reader::Value>& items,
                     const std::vector<InjectorConfig>& chain);

// A fresh injector with the config's options.
std::unique_ptr<render::Injector> MakeInjector(const InjectorConfig& config);

// The chain of a camera (a run's "<vehicle>/<camera>") or of a chain file:
// member i draws from Rng(seed, "inject.<name>", camera).
std::unique_ptr<render::InjectorChain> BuildChain(const std::vector<InjectorConfig>& injectors,
                                                  std::uint64_t seed, const std::string& camera);

}  // namespace uavtb::scenarios
