// Scenario keys that dress vehicles and actors as catalogue airframes and
// turn actors along their paths (docs/scenarios.md, Airframes), private to
// the loader. Problems go to the node's document, as everywhere in the loader.
#pragma once

#include <optional>

#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {

// `airframe: {class: <catalogue name>, size_m: <m>}` of `parent`: nullopt
// when the key is absent or after reporting a problem (an unknown class with
// the closest catalogue name, a negative size).
std::optional<sim::AirframeSkin> ReadAirframeSkin(const yaml_reader::Map& parent);

// The optional `rpy_deg` of path point `index` (0-based) of `actor`, whose
// times_s already holds the earlier points: every point has one or none does.
void ReadPathOrientation(const yaml_reader::Map& point, size_t index, sim::ActorSpec& actor);

// sim::kWorldCameraOwner ("world") names the world cameras' owner, so no
// vehicle or actor may take it; reported at `name`.
void RejectReservedName(const yaml_reader::Value& name, const std::string& value);

}  // namespace uavtb::scenarios
