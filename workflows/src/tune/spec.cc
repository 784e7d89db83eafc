// Reading a tune spec (docs/tune.md).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tune_internal.h"
#include "uavtb/scenarios/config/option_fields.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/workflows/tune.h"

namespace uavtb::workflows {
namespace tune_internal {

using yaml_reader::Keys;

std::optional<GainField> FindGain(std::string_view key) {
  for (const auto& f : option_fields::kGainFields) {
    if (f.key == key)
      return GainField{std::get<double control::FormationOptions::*>(f.member), "gains"};
  }
  for (const auto& f : option_fields::kLimitFields) {
    if (f.key == key)
      return GainField{std::get<double control::FormationOptions::*>(f.member), "limits"};
  }
  return std::nullopt;
}

Keys GainKeys() {
  Keys keys;
  for (const auto& f : option_fields::kGainFields) keys.push_back(f.key);
  for (const auto& f : option_fields::kLimitFields) keys.push_back(f.key);
  return keys;
}

}  // namespace tune_internal

namespace {

namespace fs = std::filesystem;
using tune_internal::FindGain;
using tune_internal::GainKeys;
using yaml_reader::Document;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Value;

Keys Views(const std::vector<std::string>& names) { return Keys(names.begin(), names.end()); }

const Keys kMethods = {"grid",       "random", "bobyqa", "cobyla",
                       "neldermead", "sbplx",  "crs2",   "isres"};

std::vector<std::uint64_t> ReadSeeds(const Map& m, std::string_view key) {
  std::vector<std::uint64_t> seeds;
  if (auto list = m.Get(key)) {
    for (const Value& item : list->AsList().value_or(std::vector<Value>{})) {
      if (auto s = item.AsUint64()) seeds.push_back(*s);
    }
    if (seeds.empty() && !list->failed())
      list->Fail(std::string(key) + " must list at least one seed");
  }
  return seeds;
}

}  // namespace

StatusOr<TuneSpec> LoadTuneSpec(const fs::path& path) {
  const std::string name = path.string();
  std::ifstream in(path);
  if (!in) return Status::Error(InputErrorMessage(name, 0, "", "tune spec not found"));
  std::stringstream text;
  text << in.rdbuf();
  StatusOr<YAML::Node> root = yaml_reader::ParseMappingDocument(text.str(), name);
  if (!root.ok()) return root.status();
  Document doc(name);
  TuneSpec spec;
  spec.source = path;
  try {
    const Value top(doc, root.value(), "", root.value().Mark().line + 1);
    const std::optional<Map> m = Map::Open(top,
                                           {"scenario", "seeds", "held_out_seeds", "gains", "cost",
                                            "method", "budget", "grid_points", "seed"},
                                           {"scenario", "gains", "cost"});
    if (m) {
      std::string file;
      m->Read("scenario", file);
      spec.scenario_file = path.parent_path() / file;
      if (!doc.failed()) {
        std::error_code ec;
        if (!fs::is_regular_file(spec.scenario_file, ec)) {
          m->Get("scenario")->Fail("scenario file '" + spec.scenario_file.string() + "' not found");
        } else if (auto s = LoadScenarioFile(spec.scenario_file); !s.ok()) {
          return s.status();
        } else {
          spec.scenario = s.value();
          if (spec.scenario.controllers.empty() ||
              !spec.scenario.controllers.front().formation_type()) {
            m->Get("scenario")->Fail("the scenario has no formation controller to tune");
          }
        }
      }
      if (auto seeds = ReadSeeds(*m, "seeds"); !seeds.empty()) spec.seeds = seeds;
      spec.held_out_seeds = ReadSeeds(*m, "held_out_seeds");
      if (const std::optional<Map> g = Map::Open(*m->Get("gains"), GainKeys())) {
        for (const std::string_view key : GainKeys()) {
          const auto v = g->Get(key);
          if (!v) continue;
          const auto list = v->AsList();
          if (!list) break;
          if (list->size() != 2) {
            v->Fail("a gain is [low, high], got " + std::to_string(list->size()) + " values");
            break;
          }
          TuneGain gain{std::string(key), 0, 0, v->line()};
          gain.lo = (*list)[0].AsNumber().value_or(0);
          gain.hi = (*list)[1].AsNumber().value_or(0);
          if (!doc.failed() && !(gain.hi > gain.lo)) {
            v->Fail("high must be > low, got [" + FormatNumber(gain.lo) + ", " +
                    FormatNumber(gain.hi) + "]");
          }
          spec.gains.push_back(gain);
        }
        if (!doc.failed() && spec.gains.empty()) m->Get("gains")->Fail("name at least one gain");
      }
      if (const std::optional<Map> c = Map::Open(*m->Get("cost"), Views(KnownMetrics()))) {
        for (const std::string& metric : KnownMetrics()) {
          double w = 0;
          if (!c->Has(metric)) continue;
          c->Read(metric, w, yaml_reader::Above(0));
          spec.cost.push_back({metric, w});
        }
        if (!doc.failed() && spec.cost.empty()) m->Get("cost")->Fail("weight at least one metric");
      }
      m->ReadChoice("method", spec.method, kMethods, "tune method");
      m->Read("budget", spec.budget, yaml_reader::Closed(1, 100000));
      m->Read("grid_points", spec.grid_points, yaml_reader::Closed(1, 1000));
      m->Read("seed", spec.seed);
      if (!doc.failed() && spec.method == "grid") {
        double points = 1;
        for (size_t i = 0; i < spec.gains.size(); ++i) points *= spec.grid_points;
        if (points > spec.budget) {
          m->Get("method")->Fail("the grid has " + FormatNumber(points) +
                                 " points, more than the budget (" + std::to_string(spec.budget) +
                                 ")");
        }
      }
    }
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (doc.failed()) return doc.status();
  return spec;
}

}  // namespace uavtb::workflows
