// The files of a leader-db folder: labels.json per database, leader_db.json,
// PNG images (leader_internal.h).
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "leader_paper_internal.h"
#include "uavtb/core/atomic_file.h"

namespace uavtb::workflows::leader_internal {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kLabelsVersion = 1;

Json SceneJson(const LeaderSceneOptions& s) {
  Json j;
  j["world"] = s.world_file.empty() ? std::string("studio.xml") : s.world_file.string();
  j["camera"] = "world/db";
  j["width"] = s.width;
  j["height"] = s.height;
  j["fovy_deg"] = s.fovy_deg;
  j["range_m"] = s.range_m;
  j["size_m"] = s.size_m;
  j["azimuth_deg"] = s.azimuth_deg;
  j["elevation_deg"] = s.elevation_deg;
  return j;
}

LeaderSceneOptions SceneFrom(const Json& j) {
  LeaderSceneOptions s;
  const std::string world = j.at("world").get<std::string>();
  if (world != "studio.xml") s.world_file = world;
  s.width = j.at("width").get<int>();
  s.height = j.at("height").get<int>();
  s.fovy_deg = j.at("fovy_deg").get<double>();
  s.range_m = j.at("range_m").get<double>();
  s.size_m = j.at("size_m").get<double>();
  s.azimuth_deg = j.at("azimuth_deg").get<double>();
  s.elevation_deg = j.at("elevation_deg").get<double>();
  return s;
}

// The labels file's content, checked: every view names a known class and a
// file inside the folder.
DbLabels LabelsFrom(const Json& j) {
  if (j.at("version").get<int>() != kLabelsVersion) throw std::runtime_error("unknown version");
  DbLabels l;
  l.database = j.at("database").get<int>();
  l.classes = j.at("classes").get<std::vector<std::string>>();
  if (!j.at("grid").is_null()) {
    l.grid = {j["grid"].at("first_deg").get<double>(), j["grid"].at("step_deg").get<double>(),
              j["grid"].at("count").get<int>()};
  }
  l.scene = SceneFrom(j.at("scene"));
  for (const Json& v : j.at("views")) {
    ViewLabel x;
    x.image = v.at("image").get<std::string>();
    x.mask = v.at("mask").get<std::string>();
    x.class_name = v.at("class").get<std::string>();
    x.object = v.at("object").get<int>();
    x.view = v.at("view").get<int>();
    x.angles = {v.at("pitch_deg").get<double>(), v.at("yaw_deg").get<double>(),
                v.at("roll_deg").get<double>()};
    const auto box = v.at("box").get<std::vector<int>>();
    if (box.size() != 4) throw std::runtime_error("box must hold x, y, width, height");
    x.box = cv::Rect(box[0], box[1], box[2], box[3]);
    x.object_px = v.at("object_px").get<int>();
    x.m00 = v.at("m00").get<double>();
    x.mask_iou = v.at("mask_iou").get<double>();
    if (x.object < 0 || x.object >= static_cast<int>(l.classes.size()) ||
        l.classes[x.object] != x.class_name) {
      throw std::runtime_error("view " + x.image + ": object index and class disagree");
    }
    for (const std::string* f : {&x.image, &x.mask}) {
      if (f->empty() || fs::path(*f).is_absolute() || f->find("..") != std::string::npos) {
        throw std::runtime_error("view file '" + *f + "' is not inside the folder");
      }
    }
    l.views.push_back(x);
  }
  return l;
}

}  // namespace

fs::path DbFolder(const fs::path& root, int db) { return root / ("db" + std::to_string(db)); }

perception::PoseTableOptions TableOptions(perception::MomentKind kind, double range_m) {
  perception::PoseTableOptions o;
  o.signature.kind = kind;
  o.reference_range_m = range_m;
  return o;
}

Status WriteLabels(const fs::path& path, const DbLabels& l) {
  Json j;
  j["version"] = kLabelsVersion;
  j["database"] = l.database;
  j["name"] = "Database-" + std::to_string(l.database);
  if (l.grid.count > 0) {
    j["grid"] = {
        {"first_deg", l.grid.first_deg}, {"step_deg", l.grid.step_deg}, {"count", l.grid.count}};
  } else {
    j["grid"] = nullptr;
  }
  j["scene"] = SceneJson(l.scene);
  j["binarisation"] = "ForegroundMask (scenarios/leader_db.h) of the colour image";
  j["tables"] = Json::array();
  for (const KindInfo& k : kKinds) j["tables"].push_back({{"method", k.method}, {"file", k.file}});
  j["classes"] = l.classes;
  // One view a line: a Database-1 file stays readable at 1331 views.
  std::string views;
  for (const ViewLabel& v : l.views) {
    views += views.empty() ? "\n  " : ",\n  ";
    views += Json({{"image", v.image},
                   {"mask", v.mask},
                   {"class", v.class_name},
                   {"object", v.object},
                   {"view", v.view},
                   {"pitch_deg", v.angles.pitch_deg},
                   {"yaw_deg", v.angles.yaw_deg},
                   {"roll_deg", v.angles.roll_deg},
                   {"box", {v.box.x, v.box.y, v.box.width, v.box.height}},
                   {"object_px", v.object_px},
                   {"m00", v.m00},
                   {"mask_iou", std::round(v.mask_iou * 1e4) / 1e4}})
                 .dump();
  }
  j["views"] = Json::array();
  std::string text = j.dump(1);
  // The dump ends with "[]\n}"; the views go between the brackets.
  const size_t at = text.rfind("[]");
  text.replace(at, 2, "[" + views + "\n ]");
  return WriteFileAtomic(path, text + "\n");
}

StatusOr<DbLabels> ReadLabels(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    return Status::Error(path.string() + " not found: render the databases with uavtb leader-db");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return LabelsFrom(Json::parse(text.str()));
  } catch (const std::exception& e) {
    return Status::Error(path.string() + ": not a leader-db labels file (" + e.what() + ")");
  }
}

Status WriteIndex(const fs::path& root) {
  Json j;
  j["paper"] =
      "Mandava, Regentova & Selvaraj, Real-time on-board object tracking for cooperative flight "
      "control";
  j["databases"] = Json::array();
  for (int db = 1; db <= 3; ++db) {
    std::error_code ec;
    const fs::path labels = DbFolder(root, db) / kLabelsFile;
    if (!fs::is_regular_file(labels, ec)) continue;
    auto l = ReadLabels(labels);
    if (!l.ok()) return Status::Internal(l.status().message());
    j["databases"].push_back({{"database", db},
                              {"folder", DbFolder("", db).string()},
                              {"classes", l->classes},
                              {"images", l->views.size()},
                              {"labels", (DbFolder("", db) / kLabelsFile).string()}});
  }
  return WriteFileAtomic(root / kIndexFile, j.dump(2) + "\n");
}

}  // namespace uavtb::workflows::leader_internal
