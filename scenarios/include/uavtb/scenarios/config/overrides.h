// Changing keys of a scenario file without editing it: `uavtb run --set
// KEY=VALUE`, and the axes of `uavtb sweep`. KEY is a path into the YAML
// document, VALUE any YAML value ("truth", "0.02", "[1, 2]", "{a: 1}"):
//
//   navigation.model=truth                      a mapping key (made if absent)
//   vehicles[leader].autopilot.turn_radius_m=40  the list entry whose `name` is leader
//   cameras[follower/nose].rate_hz=30            a camera by "<vehicle>/<name>" (or its
//                                                name alone when that is unique)
//   cameras[0].injectors[gaussian_noise].variance=0.02   an entry by index, or by `type`
//   cameras[nose].injectors[+motion_blur].length=9        a new entry {type: motion_blur}
//                                                         appended to the list (made if absent)
//
// The file with its overrides then loads as any scenario file: every value
// is validated, and a bad one is reported with the key and "--set".
#pragma once

#include <string>
#include <vector>

#include "uavtb/core/status.h"

namespace YAML {
class Node;
}

namespace uavtb::scenarios {

struct ScenarioOverride {
  std::string key;    // "navigation.model"
  std::string value;  // YAML text
};

// "KEY=VALUE" -> {KEY, VALUE}. Errors: no '=', an empty key.
StatusOr<ScenarioOverride> ParseOverride(const std::string& text);

// Applies one override to a scenario document's root mapping. Errors name
// the key: a selector that matches nothing or more than one entry, an index
// out of range, a path through a value that is not a mapping or list, a
// value that is not YAML.
Status ApplyOverride(YAML::Node& root, const ScenarioOverride& override);

// "--set k=v --set k2=v2", for messages.
std::string DescribeOverrides(const std::vector<ScenarioOverride>& overrides);

}  // namespace uavtb::scenarios
