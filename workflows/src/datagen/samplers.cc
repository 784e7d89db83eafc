// Randomised values of a datagen spec (docs/datagen.md, Randomisation): the
// samplers ({uniform: [lo, hi]}, {integer: [...]}, {choice: [...]}) inside
// injector templates, and the [lo, hi] ranges of the randomize block.
#include <yaml-cpp/yaml.h>

#include "datagen_internal.h"
#include "uavtb/scenarios/config/yaml_reader.h"

namespace uavtb::workflows::datagen_internal {

using yaml_reader::Map;
using yaml_reader::Value;

constexpr std::string_view kSamplers[] = {"uniform", "integer", "choice"};

namespace {

bool IsSampler(const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) return false;
  const std::string key = n.begin()->first.as<std::string>();
  for (auto s : kSamplers) {
    if (key == s) return true;
  }
  return false;
}

}  // namespace

// Replaces every sampler in `n` (a clone) by a value: drawn from `rng`, or
// the low / high end when `rng` is null (`high` picks which), so a spec's
// extremes are validated when it is loaded. Keys are visited in document
// order, which fixes the order of the draws.
void Substitute(YAML::Node n, Rng* rng, bool high, std::string* error) {
  if (!n.IsMap()) return;
  std::vector<std::string> keys;
  for (auto it = n.begin(); it != n.end(); ++it) keys.push_back(it->first.as<std::string>());
  for (const std::string& key : keys) {
    if (!error->empty()) return;
    YAML::Node v = n[key];
    if (!IsSampler(v)) {
      Substitute(v, rng, high, error);
      continue;
    }
    const std::string kind = v.begin()->first.as<std::string>();
    const YAML::Node args = v.begin()->second;
    if (!args.IsSequence() || args.size() == 0 || (kind != "choice" && args.size() != 2)) {
      *error = key + ": " + kind + " takes " + (kind == "choice" ? "a list" : "[low, high]");
      return;
    }
    if (kind == "choice") {
      const std::size_t i = rng ? static_cast<std::size_t>(rng->UniformInt(
                                      0, static_cast<std::int64_t>(args.size()) - 1))
                                : (high ? args.size() - 1 : 0);
      n[key] = YAML::Clone(args[i]);
      continue;
    }
    double lo = 0, hi = 0;
    try {
      lo = args[0].as<double>();
      hi = args[1].as<double>();
    } catch (const YAML::Exception&) {
      *error = key + ": " + kind + " bounds must be numbers";
      return;
    }
    if (hi < lo) {
      *error = key + ": " + kind + " needs low <= high, got [" + FormatNumber(lo) + ", " +
               FormatNumber(hi) + "]";
      return;
    }
    if (kind == "integer") {
      const auto a = static_cast<std::int64_t>(std::ceil(lo)),
                 b = static_cast<std::int64_t>(std::floor(hi));
      if (b < a) {
        *error = key + ": integer range [" + FormatNumber(lo) + ", " + FormatNumber(hi) +
                 "] holds no integer";
        return;
      }
      n[key] = rng ? rng->UniformInt(a, b) : (high ? b : a);
    } else {
      n[key] = rng ? rng->Uniform(lo, hi) : (high ? hi : lo);
    }
  }
}

// `key: [low, high]` as a DrawRange.
void ReadDraw(const Map& m, std::string_view key, DrawRange& out, const yaml_reader::Range& each,
              bool integer) {
  const std::optional<Value> v = m.Get(key);
  if (!v) return;
  const auto list = v->AsList();
  if (!list) return;
  if (list->size() != 2) {
    v->Fail("a range is [low, high], got " + std::to_string(list->size()) + " values");
    return;
  }
  out.lo = (*list)[0].AsNumber(each).value_or(0);
  out.hi = (*list)[1].AsNumber(each).value_or(0);
  out.integer = integer;
  out.given = true;
  if (!v->failed() && out.hi < out.lo) {
    v->Fail("high must be >= low, got [" + FormatNumber(out.lo) + ", " + FormatNumber(out.hi) +
            "]");
  }
}

}  // namespace uavtb::workflows::datagen_internal
