// `uavtb leader-db`: Databases 1-3 of the leader-tracking paper rendered in
// the studio world (leader_db.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <vector>

#include "leader_paper_internal.h"
#include "uavtb/render/renderer.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/sim/airframes.h"
#include "uavtb/sim/world.h"
#include "uavtb/workflows/leader_paper.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using namespace leader_internal;

constexpr char kObject[] = "object";
constexpr char kCamera[] = "db";
constexpr int kDefaultDb3Classes = 35;
// The leader wears the testbed's leader livery (VehicleSpec's default); the
// Database-3 objects the catalogue's light grey.
const Vec3 kLeaderRgb(1.0, 0.35, 0.0);
const Vec3 kObjectRgb(0.86, 0.87, 0.89);

// One database to render: every class at every view.
struct DbPlan {
  int db = 0;
  std::vector<std::string> classes;
  std::vector<perception::PoseAngles> views;
  perception::PoseGrid grid;  // count 0 for Database-3
  Vec3 rgb;
};

fs::path WorldFile(const LeaderSceneOptions& s) {
  return s.world_file.empty() ? DataRoot() / "worlds" / "studio.xml" : s.world_file;
}

Status ValidateGrid(const perception::PoseGrid& g, const char* name) {
  if (!(g.count >= 1 && g.count <= 100) || !std::isfinite(g.first_deg) ||
      !(g.step_deg > 0 && g.step_deg <= 90)) {
    return Status::Error(std::string(name) +
                         ": the grid needs 1 to 100 values and a step in (0, 90] deg");
  }
  return Status::Ok();
}

// The world camera at (azimuth, elevation, range) looking at the origin:
// the look direction is minus the position, i.e. yaw = azimuth + 180 deg,
// pitch = -elevation in the CameraMount convention (sim/world.h).
sim::CameraMount DbCamera(const LeaderSceneOptions& s) {
  const double az = s.azimuth_deg * M_PI / 180, el = s.elevation_deg * M_PI / 180;
  sim::CameraMount cam;
  cam.name = kCamera;
  cam.pos_body =
      s.range_m * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  cam.rpy_deg = Vec3(0, -s.elevation_deg, s.azimuth_deg + 180);
  cam.fovy_deg = s.fovy_deg;
  cam.width = s.width;
  cam.height = s.height;
  return cam;
}

// One actor wearing the class, holding view k at t = k steps: its keyframes
// sit on the physics clock's own instants (ToSeconds of whole steps), so
// after k steps it shows view k exactly.
StatusOr<std::unique_ptr<sim::World>> StudioWorld(
    const LeaderSceneOptions& s, const std::string& class_name, const Vec3& rgb,
    const std::vector<perception::PoseAngles>& views) {
  sim::WorldSpec spec;
  spec.world_file = WorldFile(s);
  spec.vehicle_template = DataRoot() / "worlds" / "quadrotor.xml";
  sim::ActorSpec actor;
  actor.name = kObject;
  actor.rgb = rgb;
  actor.airframe = sim::AirframeSkin{class_name, s.size_m};
  const Tick step = FromSeconds(spec.timestep_s);
  for (size_t k = 0; k < views.size(); ++k) {
    actor.times_s.push_back(ToSeconds(static_cast<Tick>(k) * step));
    actor.positions.push_back(Vec3::Zero());
    // ActorSpec: (roll, pitch, yaw), R_world_body = Rz(yaw) Ry(-pitch) Rx(roll).
    actor.rpy_deg.push_back(Vec3(views[k].roll_deg, views[k].pitch_deg, views[k].yaw_deg));
  }
  spec.actors = {actor};
  spec.world_cameras = {DbCamera(s)};
  return sim::World::Create(spec);
}

std::string AnglesText(const perception::PoseAngles& a) {
  return "pitch " + FormatNumber(a.pitch_deg) + ", yaw " + FormatNumber(a.yaw_deg) + ", roll " +
         FormatNumber(a.roll_deg) + " deg";
}

class DbWriter {
 public:
  DbWriter(const LeaderDbOptions& o, const DbPlan& plan, ProgressBar& progress)
      : o_(o), plan_(plan), progress_(progress), dir_(DbFolder(o.out_dir, plan.db)) {}

  Status Run(double* render_ms_sum) {
    // A database folder is leader-db's own: an earlier, larger database
    // must not leave images that labels.json no longer lists. labels.json
    // goes first and comes back last, so a folder without it is incomplete.
    std::error_code ec;
    fs::remove(dir_ / kLabelsFile, ec);
    fs::remove_all(dir_ / "images", ec);
    fs::remove_all(dir_ / "masks", ec);
    fs::create_directories(dir_ / "images", ec);
    fs::create_directories(dir_ / "masks", ec);
    if (ec) return Status::Internal("cannot create " + (dir_ / "images").string());
    for (const KindInfo& k : kKinds) {
      auto table = perception::CreatePoseTable(TableOptions(k.kind, o_.scene.range_m));
      if (!table.ok()) return Status::Internal(table.status().message());
      tables_.push_back(std::move(table).value());
    }
    labels_.database = plan_.db;
    labels_.classes = plan_.classes;
    labels_.grid = plan_.grid;
    labels_.scene = o_.scene;
    for (size_t c = 0; c < plan_.classes.size(); ++c) {
      if (Status st = RenderClass(static_cast<int>(c), render_ms_sum); !st.ok()) return st;
    }
    for (size_t k = 0; k < tables_.size(); ++k) {
      if (Status st = perception::SavePoseTable(*tables_[k], dir_ / kKinds[k].file); !st.ok()) {
        return Status::Internal(st.message());
      }
    }
    return WriteLabels(dir_ / kLabelsFile, labels_);
  }

 private:
  Status RenderClass(int object, double* render_ms_sum) {
    const std::string& name = plan_.classes[object];
    auto world = StudioWorld(o_.scene, name, plan_.rgb, plan_.views);
    if (!world.ok()) return Status::Internal(world.status().message());
    sim::World& w = *world.value();
    auto renderer = render::Renderer::Create(w);
    if (!renderer.ok()) return Status::Internal(renderer.status().message());
    render::RenderRequest request;
    request.segmentation = true;
    request.visibility = false;
    const int label_id = w.objects().at(0).label_id;
    for (size_t v = 0; v < plan_.views.size(); ++v) {
      if (v > 0) w.Step();
      render::GroundTruth truth;
      auto frame = renderer.value()->Render(w, std::string(sim::kWorldCameraOwner) + "/" + kCamera,
                                            request, &truth);
      if (!frame.ok()) return Status::Internal(frame.status().message());
      const render::RenderTimings& t = renderer.value()->last_timings();
      *render_ms_sum += t.scene_ms + t.rgb_ms + t.segmentation_ms + t.labels_ms;
      if (Status st =
              AddView(object, static_cast<int>(v), frame->image, truth.object_id == label_id);
          !st.ok()) {
        return st;
      }
      progress_.Add();
    }
    return Status::Ok();
  }

  Status AddView(int object, int v, const cv::Mat& image, const cv::Mat& segmentation) {
    const perception::PoseAngles& a = plan_.views[v];
    const std::string& name = plan_.classes[object];
    const cv::Rect box = cv::boundingRect(segmentation);
    if (box.empty() || box.x == 0 || box.y == 0 || box.br().x == image.cols ||
        box.br().y == image.rows) {
      return Status::Error(name + " at " + AnglesText(a) +
                           (box.empty() ? " is not in view" : " touches the image border") +
                           ": increase --range (now " + FormatNumber(o_.scene.range_m) +
                           " m) or --fovy");
    }
    const cv::Mat fg = ForegroundMask(image);
    for (auto& table : tables_) {
      if (Status st = table->Add(object, a, fg); !st.ok()) {
        return Status::Error(name + " at " + AnglesText(a) + ": no foreground (" + st.message() +
                             ")");
      }
    }
    char stem[32];
    std::snprintf(stem, sizeof stem, "_%04d.png", v);
    ViewLabel l;
    l.image = "images/" + name + stem;
    l.mask = "masks/" + name + stem;
    l.class_name = name;
    l.object = object;
    l.view = v;
    l.angles = a;
    l.box = box;
    l.object_px = cv::countNonZero(segmentation);
    l.m00 = cv::countNonZero(fg);
    const int both = cv::countNonZero(fg & segmentation), any = cv::countNonZero(fg | segmentation);
    l.mask_iou = any > 0 ? static_cast<double>(both) / any : 0;
    if (Status st = WritePng(dir_ / l.image, image); !st.ok()) return st;
    if (Status st = WritePng(dir_ / l.mask, segmentation); !st.ok()) return st;
    labels_.views.push_back(l);
    return Status::Ok();
  }

  const LeaderDbOptions& o_;
  const DbPlan& plan_;
  ProgressBar& progress_;
  fs::path dir_;
  std::vector<std::unique_ptr<perception::PoseTable>> tables_;
  DbLabels labels_;
};

std::vector<std::string> Db3Classes(const LeaderDbOptions& o) {
  if (!o.db3_classes.empty()) return o.db3_classes;
  std::vector<std::string> names;
  for (const auto& c : sim::AirframeCatalogue()) {
    if (static_cast<int>(names.size()) == kDefaultDb3Classes) break;
    names.push_back(c.name);
  }
  return names;
}

}  // namespace

Status LeaderSceneOptions::Validate() const {
  if (width < 16 || width > 2048 || height < 16 || height > 2048) {
    return Status::Error("image size must be 16 to 2048 pixels a side, got " +
                         std::to_string(width) + " x " + std::to_string(height));
  }
  if (!(fovy_deg >= 1 && fovy_deg <= 120)) {
    return Status::Error("--fovy must be in [1, 120] deg, got " + FormatNumber(fovy_deg));
  }
  if (!(range_m > 0 && range_m <= 400)) {
    return Status::Error("--range must be in (0, 400] m, got " + FormatNumber(range_m));
  }
  if (!(size_m > 0 && size_m <= 100)) {
    return Status::Error("--size must be in (0, 100] m, got " + FormatNumber(size_m));
  }
  if (!std::isfinite(azimuth_deg) || !(std::abs(elevation_deg) < 90)) {
    return Status::Error("--elevation must be within (-90, 90) deg and --azimuth finite");
  }
  std::error_code ec;
  if (!world_file.empty() && !fs::is_regular_file(world_file, ec)) {
    return Status::Error("world file " + world_file.string() + " not found");
  }
  return Status::Ok();
}

Status LeaderDbOptions::Validate() const {
  if (out_dir.empty()) return Status::Error("--out: an output folder is needed");
  if (Status st = scene.Validate(); !st.ok()) return st;
  if (databases.empty()) return Status::Error("--databases: at least one of 1, 2, 3");
  std::set<int> seen;
  for (int d : databases) {
    if (d < 1 || d > 3 || !seen.insert(d).second) {
      return Status::Error("--databases: each of 1, 2, 3 at most once, got " + std::to_string(d));
    }
  }
  if (sim::FindAirframe(leader_class) == nullptr) {
    return Status::Error("--leader: '" + leader_class +
                         "' is not a class of the airframe catalogue (docs/airframes.md)");
  }
  if (Status st = ValidateGrid(db1_grid, "Database-1"); !st.ok()) return st;
  if (Status st = ValidateGrid(db2_grid, "Database-2"); !st.ok()) return st;
  std::set<std::string> names;
  for (const std::string& c : db3_classes) {
    if (sim::FindAirframe(c) == nullptr) {
      return Status::Error("Database-3: '" + c + "' is not a class of the airframe catalogue");
    }
    if (!names.insert(c).second) return Status::Error("Database-3: class '" + c + "' twice");
  }
  if (db3_views.empty()) return Status::Error("Database-3: at least one view");
  for (const auto& v : db3_views) {
    if (!std::isfinite(v.pitch_deg) || !std::isfinite(v.yaw_deg) || !std::isfinite(v.roll_deg)) {
      return Status::Error("Database-3: view angles must be finite");
    }
  }
  return Status::Ok();
}

StatusOr<LeaderDbResult> WriteLeaderDatabases(const LeaderDbOptions& o) {
  if (Status st = o.Validate(); !st.ok()) return st;
  std::vector<DbPlan> plans;
  for (int db : o.databases) {
    DbPlan p;
    p.db = db;
    if (db == 3) {
      p.classes = Db3Classes(o);
      p.views = o.db3_views;
      p.rgb = kObjectRgb;
    } else {
      p.classes = {o.leader_class};
      p.grid = db == 1 ? o.db1_grid : o.db2_grid;
      p.views = perception::GridPoses(p.grid);
      p.rgb = kLeaderRgb;
    }
    plans.push_back(p);
  }
  std::sort(plans.begin(), plans.end(),
            [](const DbPlan& a, const DbPlan& b) { return a.db < b.db; });
  long total = 0;
  for (const DbPlan& p : plans) total += static_cast<long>(p.classes.size() * p.views.size());
  ProgressBar progress(o.progress, total, "images");
  double render_ms = 0;
  for (const DbPlan& p : plans) {
    if (Status st = DbWriter(o, p, progress).Run(&render_ms); !st.ok()) {
      progress.Done();
      return st;
    }
  }
  progress.Done();
  if (Status st = WriteIndex(o.out_dir); !st.ok()) return st;
  LeaderDbResult r;
  r.images = static_cast<int>(total);
  r.wall_s = progress.Seconds();
  r.render_ms = total > 0 ? render_ms / total : 0;
  return r;
}

}  // namespace uavtb::workflows
