// Reading a sweep spec (docs/sweep.md, Spec).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/workflows/sweep.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using scenarios::ScenarioOverride;
using yaml_reader::Document;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::Value;

constexpr int kMaxAxes = 3;
constexpr int kMaxRuns = 100000;

// A YAML value as the text --set takes: scalars as written, the rest in flow style.
std::string YamlText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

// `set: {key: value, ...}` as overrides, in the file's order.
std::vector<ScenarioOverride> ReadSet(const Map& m) {
  std::vector<ScenarioOverride> out;
  const std::optional<Value> v = m.Get("set");
  if (!v) return out;
  if (!v->node().IsMap()) {
    v->Fail("expected a mapping of scenario keys to values, got " + v->Describe());
    return out;
  }
  for (const auto& kv : v->node()) out.push_back({kv.first.as<std::string>(), YamlText(kv.second)});
  return out;
}

class SpecParser {
 public:
  SpecParser(Document& doc, SweepSpec& spec, fs::path dir) : doc_(doc), spec_(spec), dir_(dir) {}

  void Parse(const Value& top) {
    const std::optional<Map> m =
        Map::Open(top, {"name", "tags", "scenario", "seeds", "set", "variants", "metrics", "axes"},
                  {"scenario", "metrics", "axes"});
    if (!m) return;
    if (m->Has("name")) m->ReadName("name", spec_.name, /*allow_dash=*/true);
    if (const std::optional<Value> tags = m->Get("tags")) {
      for (const Value& item : tags->AsList().value_or(std::vector<Value>{})) {
        const std::optional<std::string> tag = item.AsString();
        if (!tag) return;
        if (!yaml_reader::IsIdentifier(*tag, /*allow_dash=*/true)) {
          item.Fail("a tag is a name ([A-Za-z0-9_-]+), got '" + *tag + "'");
          return;
        }
        spec_.tags.push_back(*tag);
      }
    }
    std::string file;
    m->Read("scenario", file);
    const std::vector<ScenarioOverride> set = ReadSet(*m);
    if (doc_.failed()) return;
    const fs::path scenario = Resolve(*m->Get("scenario"), file);
    if (doc_.failed()) return;
    if (const std::optional<Value> variants = m->Get("variants")) {
      for (const Value& item : variants->AsList().value_or(std::vector<Value>{})) {
        ParseVariant(item, scenario, set);
        if (doc_.failed()) return;
      }
      if (spec_.variants.empty()) variants->Fail("variants must list at least one variant");
    } else {
      auto s = LoadScenarioFile(scenario, set);
      if (!s.ok()) {
        m->Get("scenario")->Fail(s.status().message());
        return;
      }
      spec_.variants.push_back({s->name, scenario, set});
    }
    if (doc_.failed()) return;
    ParseSeeds(*m);
    ParseMetrics(*m->Get("metrics"));
    for (const Value& item : m->Get("axes")->AsList().value_or(std::vector<Value>{})) {
      ParseAxis(item);
      if (doc_.failed()) return;
    }
    if (spec_.axes.empty()) m->Get("axes")->Fail("axes must list at least one axis");
    if (static_cast<int>(spec_.axes.size()) > kMaxAxes) {
      m->Get("axes")->Fail("at most " + std::to_string(kMaxAxes) + " axes");
    }
    if (doc_.failed()) return;
    CheckGrid(*m->Get("axes"));
  }

 private:
  fs::path Resolve(const Value& v, const std::string& file) {
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir_ / file;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) v.Fail("scenario file '" + p.string() + "' not found");
    return fs::absolute(p, ec).lexically_normal();
  }

  void ParseVariant(const Value& item, const fs::path& scenario,
                    const std::vector<ScenarioOverride>& set) {
    const std::optional<Map> m = Map::Open(item, {"name", "scenario", "set"}, {"name"});
    if (!m) return;
    SweepVariant v;
    m->ReadName("name", v.name, /*allow_dash=*/true);
    for (const SweepVariant& other : spec_.variants) {
      if (other.name == v.name) m->Get("name")->Fail("variant '" + v.name + "' is listed twice");
    }
    v.scenario = scenario;
    if (m->Has("scenario")) {
      std::string file;
      m->Read("scenario", file);
      if (!doc_.failed()) v.scenario = Resolve(*m->Get("scenario"), file);
    }
    v.set = set;
    for (const ScenarioOverride& o : ReadSet(*m)) v.set.push_back(o);
    if (doc_.failed()) return;
    if (auto s = LoadScenarioFile(v.scenario, v.set); !s.ok()) item.Fail(s.status().message());
    spec_.variants.push_back(std::move(v));
  }

  void ParseSeeds(const Map& m) {
    if (const std::optional<Value> list = m.Get("seeds")) {
      std::set<std::uint64_t> seen;
      for (const Value& item : list->AsList().value_or(std::vector<Value>{})) {
        const std::optional<std::uint64_t> seed = item.AsUint64();
        if (!seed) return;
        if (!seen.insert(*seed).second)
          item.Fail("seed " + std::to_string(*seed) + " is listed twice");
        spec_.seeds.push_back(*seed);
      }
      if (spec_.seeds.empty() && !doc_.failed()) list->Fail("seeds must list at least one seed");
      return;
    }
    // The first variant's scenario: its seeds, else its seed.
    auto s = LoadScenarioFile(spec_.variants.front().scenario, spec_.variants.front().set);
    if (s.ok()) spec_.seeds = s->seeds.empty() ? std::vector<std::uint64_t>{s->seed} : s->seeds;
  }

  void ParseMetrics(const Value& list) {
    Keys known(KnownMetrics().begin(), KnownMetrics().end());
    for (const Value& item : list.AsList().value_or(std::vector<Value>{})) {
      const std::optional<Map> m = Map::Open(item, {"metric", "min", "max"}, {"metric"});
      if (!m) return;
      SweepMetric metric;
      m->ReadChoice("metric", metric.metric, known, "metric");
      m->Read("min", metric.min);
      m->Read("max", metric.max);
      if (!doc_.failed() && metric.min && metric.max && *metric.max < *metric.min) {
        item.Fail("max must be >= min");
      }
      for (const SweepMetric& other : spec_.metrics) {
        if (other.metric == metric.metric && !doc_.failed()) {
          m->Get("metric")->Fail("metric '" + metric.metric + "' is listed twice");
        }
      }
      if (doc_.failed()) return;
      spec_.metrics.push_back(metric);
    }
    if (spec_.metrics.empty() && !doc_.failed()) list.Fail("metrics must list at least one metric");
  }

  void ParseAxis(const Value& item) {
    const std::optional<Map> m = Map::Open(item, {"key", "levels", "label"}, {"key", "levels"});
    if (!m) return;
    SweepAxis a;
    a.line = item.line();
    m->Read("key", a.key);
    m->Read("label", a.label);
    if (a.label.empty()) a.label = a.key;
    for (const SweepAxis& other : spec_.axes) {
      if (other.key == a.key && !doc_.failed())
        m->Get("key")->Fail("key '" + a.key + "' is swept twice");
    }
    const std::optional<Value> levels = m->Get("levels");
    for (const Value& level : levels->AsList().value_or(std::vector<Value>{})) {
      a.levels.push_back(YamlText(level.node()));
    }
    if (a.levels.empty() && !doc_.failed()) levels->Fail("levels must list at least one value");
    if (doc_.failed()) return;
    // Every level must load in every variant: the key and its values are
    // checked before anything runs.
    for (size_t k = 0; k < a.levels.size(); ++k) {
      if (a.levels[k] == "none") continue;
      for (const SweepVariant& v : spec_.variants) {
        std::vector<ScenarioOverride> set = v.set;
        set.push_back({a.key, a.levels[k]});
        if (auto s = LoadScenarioFile(v.scenario, set); !s.ok()) {
          const std::vector<Value> items = levels->AsList().value_or(std::vector<Value>{});
          items[k].Fail("variant '" + v.name + "': " + s.status().message());
          return;
        }
      }
    }
    spec_.axes.push_back(std::move(a));
  }

  // The combined keys of every grid point must load too (two axes that
  // reach into the same injector entry, say).
  void CheckGrid(const Value& axes) {
    const std::vector<SweepPoint> grid = SweepGrid(spec_);
    const double runs =
        static_cast<double>(grid.size()) * spec_.variants.size() * spec_.seeds.size();
    if (runs > kMaxRuns) {
      axes.Fail("the grid has " + FormatNumber(runs) + " runs, more than " +
                std::to_string(kMaxRuns));
      return;
    }
    if (spec_.axes.size() < 2) return;
    for (const SweepPoint& p : grid) {
      for (const SweepVariant& v : spec_.variants) {
        const int variant = static_cast<int>(&v - spec_.variants.data());
        if (auto s = LoadScenarioFile(v.scenario, SweepPointOverrides(spec_, variant, p));
            !s.ok()) {
          axes.Fail("variant '" + v.name + "': " + s.status().message());
          return;
        }
      }
    }
  }

  Document& doc_;
  SweepSpec& spec_;
  fs::path dir_;
};

}  // namespace

bool SweepMetric::Passes(double value) const {
  if (!bounded()) return true;
  if (std::isnan(value)) return false;
  return (!min || value >= *min) && (!max || value <= *max);
}

std::vector<ScenarioOverride> SweepPointOverrides(const SweepSpec& spec, int variant,
                                                  const SweepPoint& point) {
  std::vector<ScenarioOverride> set = spec.variants[variant].set;
  for (size_t i = 0; i < point.size(); ++i) {
    const std::string& level = spec.axes[i].levels[point[i]];
    if (level != "none") set.push_back({spec.axes[i].key, level});
  }
  return set;
}

std::vector<SweepPoint> SweepGrid(const SweepSpec& spec) {
  std::vector<SweepPoint> grid = {{}};
  for (const SweepAxis& a : spec.axes) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : grid) {
      for (int k = 0; k < static_cast<int>(a.levels.size()); ++k) {
        SweepPoint q = p;
        q.push_back(k);
        next.push_back(std::move(q));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

std::optional<int> BreakdownLevel(const SweepMetric& metric,
                                  const std::vector<std::vector<double>>& values) {
  if (!metric.bounded()) return std::nullopt;
  for (size_t level = 0; level < values.size(); ++level) {
    int failing = 0;
    for (const double v : values[level]) failing += !metric.Passes(v);
    if (2 * failing > static_cast<int>(values[level].size())) return static_cast<int>(level);
  }
  return std::nullopt;
}

StatusOr<SweepSpec> LoadSweepSpec(const fs::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(InputErrorMessage(name, 0, "", "sweep spec not found"));
  std::stringstream text;
  text << in.rdbuf();
  SweepSpec spec;
  spec.source = path;
  spec.text = text.str();
  spec.name = path.stem().string();
  StatusOr<YAML::Node> root = yaml_reader::ParseMappingDocument(spec.text, name);
  if (!root.ok()) return root.status();
  Document doc(name);
  try {
    SpecParser(doc, spec, path.parent_path())
        .Parse(Value(doc, root.value(), "", root.value().Mark().line + 1));
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (doc.failed()) return doc.status();
  return spec;
}

}  // namespace uavtb::workflows
