// The datagen spec file (docs/datagen.md, Spec): parsing and validation, and
// the per-sequence draws of randomised injector entries.
#include <fstream>
#include <sstream>

#include "datagen_internal.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/sim/airframes.h"
#include "uavtb/workflows/datagen.h"

namespace uavtb::workflows {
namespace {

using datagen_internal::ReadDraw;
using datagen_internal::Substitute;

namespace fs = std::filesystem;
using yaml_reader::Document;
using yaml_reader::Map;
using yaml_reader::Value;

class SpecParser {
 public:
  SpecParser(Document& doc, DatagenSpec& spec) : doc_(doc), spec_(spec) {}

  void Parse(const Value& top) {
    const std::optional<Map> m = Map::Open(
        top,
        {"name", "scenario", "seed", "sequences", "frames_per_sequence", "camera", "frame_rate_hz",
         "warmup_s", "flight", "images", "depth", "masks", "segmentation", "labels", "randomize"},
        {"scenario"});
    if (!m) return;
    m->ReadName("name", spec_.name, true);
    LoadScenario(*m);
    m->Read("seed", spec_.seed);
    m->Read("sequences", spec_.sequences, yaml_reader::Closed(1, 100000));
    m->Read("frames_per_sequence", spec_.frames_per_sequence, yaml_reader::Closed(1, 1000000));
    m->Read("frame_rate_hz", spec_.frame_rate_hz, yaml_reader::AboveUpTo(0, 1000));
    m->Read("warmup_s", spec_.warmup_s, yaml_reader::AtLeast(0));
    m->ReadChoice("flight", spec_.flight, {"path", "closed_loop"}, "flight mode");
    ReadCamera(*m);
    if (auto images = m->Get("images")) {
      if (const auto im = Map::Open(*images, {"format", "jpeg_quality", "msaa_samples"})) {
        im->ReadChoice("format", spec_.image_format, {"png", "jpg"}, "image format");
        im->Read("jpeg_quality", spec_.jpeg_quality, yaml_reader::Closed(1, 100));
        if (im->Has("msaa_samples")) {
          int samples = 0;
          im->Read("msaa_samples", samples, yaml_reader::Closed(0, 16));
          spec_.msaa_samples = samples;
        }
      }
    }
    m->Read("depth", spec_.depth);
    m->Read("masks", spec_.masks);
    m->ReadChoice("segmentation", spec_.segmentation, {"rle", "polygon"}, "segmentation format");
    if (auto labels = m->Get("labels")) {
      if (const auto l = Map::Open(*labels, {"min_visible_fraction", "min_box_px",
                                             "difficult_visible_fraction", "difficult_box_px"})) {
        LabelFilter& f = spec_.filter;
        l->Read("min_visible_fraction", f.min_visible_fraction, yaml_reader::Closed(0, 1));
        l->Read("min_box_px", f.min_box_px, yaml_reader::AtLeast(1));
        l->Read("difficult_visible_fraction", f.difficult_visible_fraction,
                yaml_reader::Closed(0, 1));
        l->Read("difficult_box_px", f.difficult_box_px, yaml_reader::AtLeast(0));
      }
    }
    if (auto r = m->Get("randomize")) ReadRandomize(*r);
    if (spec_.name.empty()) spec_.name = spec_.source.stem().string();
  }

 private:
  void LoadScenario(const Map& m) {
    std::string file;
    m.Read("scenario", file);
    if (doc_.failed()) return;
    spec_.scenario_file = spec_.source.parent_path() / file;
    std::error_code ec;
    if (!fs::is_regular_file(spec_.scenario_file, ec)) {
      m.Get("scenario")->Fail("scenario file '" + spec_.scenario_file.string() + "' not found");
      return;
    }
    auto s = LoadScenarioFile(spec_.scenario_file);
    if (!s.ok()) {
      doc_.Fail(0, "", s.status().message());
      return;
    }
    spec_.scenario = std::move(s.value());
  }

  void ReadCamera(const Map& m) {
    if (doc_.failed()) return;
    m.Read("camera", spec_.camera);
    const auto& cams = spec_.scenario.cameras;
    if (spec_.camera.empty()) {
      for (const auto& c : cams) {
        if (c.perception && spec_.camera.empty()) spec_.camera = c.vehicle + "/" + c.name;
      }
      if (spec_.camera.empty() && !cams.empty())
        spec_.camera = cams[0].vehicle + "/" + cams[0].name;
      if (spec_.camera.empty()) m.Get("scenario")->Fail("the scenario has no camera");
      return;
    }
    yaml_reader::Keys names;
    std::vector<std::string> storage;
    for (const auto& c : cams) storage.push_back(c.vehicle + "/" + c.name);
    for (const auto& n : storage) {
      if (n == spec_.camera) return;
      names.push_back(n);
    }
    m.Get("camera")->Fail("no camera '" + spec_.camera + "' in the scenario" +
                          yaml_reader::SuggestionSuffix(spec_.camera, names));
  }

  void ReadRandomize(const Value& v) {
    const auto r = Map::Open(v, {"worlds", "airframe", "livery", "offset", "speed", "camera",
                                 "environment", "injectors"});
    if (!r) return;
    DatagenRandomization& out = spec_.randomize;
    if (auto worlds = r->Get("worlds")) {
      for (const Value& w : worlds->AsList().value_or(std::vector<Value>{})) {
        const std::string file = w.AsString().value_or("");
        if (doc_.failed()) return;
        fs::path p = spec_.source.parent_path() / file;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) p = DataRoot() / "worlds" / file;
        if (!fs::is_regular_file(p, ec)) {
          w.Fail("world file '" + file + "' not found");
          return;
        }
        out.worlds.push_back(fs::absolute(p));
      }
    }
    if (auto airframe = r->Get("airframe")) ReadAirframe(*airframe);
    if (auto livery = r->Get("livery")) {
      if (const auto l = Map::Open(*livery, {"vehicle", "min", "max"}, {"vehicle"})) {
        l->Read("vehicle", out.livery_vehicle);
        l->Read("min", out.livery_min, yaml_reader::Closed(0, 1));
        l->Read("max", out.livery_max, yaml_reader::Closed(0, 1));
        CheckVehicle(*l->Get("vehicle"), out.livery_vehicle);
      }
    }
    if (auto offset = r->Get("offset")) {
      if (const auto o = Map::Open(*offset, {"x", "y", "z"})) {
        const char* axes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) ReadDraw(*o, axes[i], out.offset[i], yaml_reader::kAnyNumber);
      }
      if (!doc_.failed() && CaptureController() == nullptr) {
        offset->Fail(
            "the capture camera's vehicle has no formation controller whose offset to draw");
      }
    }
    ReadDraw(*r, "speed", out.speed, yaml_reader::Above(0));
    if (auto env = r->Get("environment")) ReadEnvironment(*env);
    if (auto cam = r->Get("camera")) {
      if (const auto c = Map::Open(*cam, {"fovy_deg", "pitch_deg"})) {
        ReadDraw(*c, "fovy_deg", out.fovy_deg, yaml_reader::Exclusive(1, 170));
        ReadDraw(*c, "pitch_deg", out.camera_pitch_deg, yaml_reader::Closed(-90, 90));
      }
    }
    if (auto inj = r->Get("injectors")) ReadInjectors(*inj);
  }

  // randomize.environment: ranges for the scenario's environment keys, a
  // list of ground materials, a ground tint range. Both ends of every range,
  // and every ground, must suit every world a sequence may fly in.
  void ReadEnvironment(const Value& v) {
    const auto e = Map::Open(v, {"time_of_day_h", "sun_elevation_deg", "sun_azimuth_deg",
                                 "sun_intensity", "ambient", "ground", "ground_tint"});
    if (!e) return;
    DatagenRandomization& out = spec_.randomize;
    ReadDraw(*e, "time_of_day_h", out.time_of_day_h, yaml_reader::Closed(0, 24));
    ReadDraw(*e, "sun_elevation_deg", out.sun_elevation_deg, yaml_reader::Closed(1, 90));
    ReadDraw(*e, "sun_azimuth_deg", out.sun_azimuth_deg, yaml_reader::Closed(-360, 360));
    ReadDraw(*e, "sun_intensity", out.sun_intensity, yaml_reader::Closed(0, 3));
    ReadDraw(*e, "ambient", out.ambient, yaml_reader::Closed(0, 3));
    if (auto grounds = e->Get("ground")) {
      for (const Value& g : grounds->AsList().value_or(std::vector<Value>{})) {
        out.grounds.push_back(g.AsString().value_or(""));
      }
      if (!doc_.failed() && out.grounds.empty()) grounds->Fail("name at least one material");
    }
    if (auto tint = e->Get("ground_tint")) {
      if (const auto t = Map::Open(*tint, {"min", "max"}, {"min", "max"})) {
        t->Read("min", out.ground_tint_min, yaml_reader::Closed(0, 3));
        t->Read("max", out.ground_tint_max, yaml_reader::Closed(0, 3));
        out.ground_tint = true;
      }
    }
    if (doc_.failed()) return;
    if (out.time_of_day_h.given && (out.sun_elevation_deg.given || out.sun_azimuth_deg.given)) {
      e->Get("time_of_day_h")->Fail("draw either a time of day or sun angles, not both");
      return;
    }
    // Each end of each range, and each ground, on every world.
    std::vector<fs::path> worlds = out.worlds;
    if (worlds.empty()) worlds.push_back(spec_.scenario.world_file);
    struct Probe {
      std::string key;
      sim::EnvironmentOptions options;
    };
    std::vector<Probe> probes;
    const sim::EnvironmentOptions base = spec_.scenario.environment;
    for (bool high : {false, true}) {
      const auto end = [&](const DrawRange& d) { return high ? d.hi : d.lo; };
      sim::EnvironmentOptions o = base;
      if (out.time_of_day_h.given) {
        o.time_of_day_h = end(out.time_of_day_h);
        o.sun_elevation_deg.reset();
        o.sun_azimuth_deg.reset();
        probes.push_back({"time_of_day_h", o});
      }
      if (out.sun_elevation_deg.given || out.sun_azimuth_deg.given) {
        o.time_of_day_h.reset();
        if (out.sun_elevation_deg.given) o.sun_elevation_deg = end(out.sun_elevation_deg);
        if (!o.sun_elevation_deg) o.sun_elevation_deg = 45;  // azimuth alone: at any height
        if (out.sun_azimuth_deg.given) o.sun_azimuth_deg = end(out.sun_azimuth_deg);
        probes.push_back(
            {out.sun_elevation_deg.given ? "sun_elevation_deg" : "sun_azimuth_deg", o});
      }
      if (out.sun_intensity.given) {
        o = base;
        o.sun_intensity = end(out.sun_intensity);
        probes.push_back({"sun_intensity", o});
      }
    }
    for (const std::string& g : out.grounds) {
      sim::EnvironmentOptions o = base;
      o.ground = g;
      probes.push_back({"ground", o});
    }
    if (out.ground_tint) {
      sim::EnvironmentOptions o = base;
      o.ground_tint = out.ground_tint_max;
      probes.push_back({"ground_tint", o});
    }
    for (const fs::path& w : worlds) {
      for (const Probe& p : probes) {
        if (const Status st = sim::CheckEnvironmentForWorld(p.options, w); !st.ok()) {
          std::string what = st.message();
          if (what.rfind(p.key + ": ", 0) == 0) what = what.substr(p.key.size() + 2);
          e->Get(p.key)->Fail(what + " (world " + w.filename().string() + ")");
          return;
        }
      }
    }
  }

  // randomize.airframe: {vehicle, classes: [..] | all, size_m: [lo, hi]}.
  void ReadAirframe(const Value& v) {
    const auto a = Map::Open(v, {"vehicle", "classes", "size_m"}, {"vehicle", "classes"});
    if (!a) return;
    DatagenRandomization& out = spec_.randomize;
    a->Read("vehicle", out.airframe_vehicle);
    CheckVehicle(*a->Get("vehicle"), out.airframe_vehicle);
    const Value classes = *a->Get("classes");
    yaml_reader::Keys known;
    for (const auto& c : sim::AirframeCatalogue()) known.push_back(c.name);
    if (classes.node().IsScalar() && classes.node().as<std::string>("") == "all") {
      out.airframe_classes.assign(known.begin(), known.end());
    } else {
      for (const Value& c : classes.AsList().value_or(std::vector<Value>{})) {
        const std::string name = c.AsString().value_or("");
        if (doc_.failed()) return;
        if (!sim::FindAirframe(name)) {
          c.Fail("unknown airframe class '" + name + "'" +
                 yaml_reader::SuggestionSuffix(name, known));
          return;
        }
        out.airframe_classes.push_back(name);
      }
      if (!doc_.failed() && out.airframe_classes.empty())
        classes.Fail("name at least one class, or all");
    }
    ReadDraw(*a, "size_m", out.airframe_size_m, yaml_reader::Above(0));
    if (!doc_.failed() && out.airframe_vehicle == spec_.camera.substr(0, spec_.camera.find('/'))) {
      a->Get("vehicle")->Fail(
          "the capture camera's own vehicle cannot wear an airframe (its camera "
          "would sit inside it)");
    }
  }

  void CheckVehicle(const Value& v, const std::string& name) {
    yaml_reader::Keys names;
    for (const auto& veh : spec_.scenario.vehicles) {
      if (veh.name == name) return;
      names.push_back(veh.name);
    }
    if (!doc_.failed())
      v.Fail("no vehicle '" + name + "'" + yaml_reader::SuggestionSuffix(name, names));
  }

  const ControllerConfig* CaptureController() const {
    const std::string vehicle = spec_.camera.substr(0, spec_.camera.find('/'));
    for (const auto& c : spec_.scenario.controllers) {
      if (c.vehicle == vehicle) return &c;
    }
    return nullptr;
  }

  void ReadInjectors(const Value& v) {
    for (const Value& item : v.AsList().value_or(std::vector<Value>{})) {
      if (doc_.failed()) return;
      InjectorTemplate t;
      t.line = item.line();
      YAML::Node entry = YAML::Clone(item.node());
      if (entry.IsMap() && entry["probability"]) {
        const Value p(doc_, entry["probability"], item.path() + ".probability", item.line());
        t.probability = p.AsNumber(yaml_reader::Closed(0, 1)).value_or(0);
        entry.remove("probability");
      }
      if (entry.IsMap() && entry["type"]) t.type = entry["type"].as<std::string>("");
      YAML::Emitter e;
      e << YAML::Flow << entry;
      t.yaml = e.c_str();
      // Both ends of every range must make a valid injector.
      for (bool high : {false, true}) {
        if (doc_.failed()) return;
        std::string error;
        YAML::Node drawn = YAML::Clone(entry);
        Substitute(drawn, nullptr, high, &error);
        if (!error.empty()) {
          item.Fail(error);
          return;
        }
        // The drawn copy has no source marks: its problem is reported at the entry's line.
        Document scratch(doc_.file());
        InjectorConfig config;
        ParseInjector(Value(scratch, drawn, item.path(), item.line()), config);
        if (scratch.failed()) {
          doc_.Fail(item.line(), scratch.first_key(),
                    scratch.first_what() +
                        (high ? " (the high end of its ranges)" : " (the low end of its ranges)"));
        }
      }
      spec_.randomize.injectors.push_back(std::move(t));
    }
  }

  Document& doc_;
  DatagenSpec& spec_;
};

}  // namespace

StatusOr<DatagenSpec> LoadDatagenSpec(const fs::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(InputErrorMessage(name, 0, "", "datagen spec not found"));
  std::stringstream text;
  text << in.rdbuf();
  StatusOr<YAML::Node> root = yaml_reader::ParseMappingDocument(text.str(), name);
  if (!root.ok()) return root.status();
  Document doc(name);
  DatagenSpec spec;
  spec.source = path;
  spec.text = text.str();
  try {
    SpecParser(doc, spec).Parse(Value(doc, root.value(), "", root.value().Mark().line + 1));
  } catch (const YAML::Exception& e) {
    doc.Fail(e.mark.line + 1, "", e.msg);
  }
  if (doc.failed()) return doc.status();
  return spec;
}

StatusOr<Shard> ParseShard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 ||
      s.index < 0 || s.index >= s.count) {
    return Status::Error("--shard: expected i/N with 0 <= i < N, got '" + text + "'");
  }
  return s;
}

namespace datagen_internal {

StatusOr<InjectorConfig> DrawInjector(const DatagenSpec& spec, const InjectorTemplate& t,
                                      Rng& rng) {
  YAML::Node entry = YAML::Load(t.yaml);
  std::string error;
  Substitute(entry, &rng, false, &error);
  Document doc(spec.source.string());
  InjectorConfig config;
  if (error.empty()) ParseInjector(Value(doc, entry, "randomize.injectors", t.line), config);
  if (!error.empty()) doc.Fail(t.line, "randomize.injectors", error);
  if (doc.failed()) return doc.status();
  return config;
}

}  // namespace datagen_internal
}  // namespace uavtb::workflows
