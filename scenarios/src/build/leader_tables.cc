// Perception pipelines of a scenario's cameras, and the leader_moments
// tables rendered at build time: the target's airframe (the testbed
// quadrotor's catalogue twin, quad_x_450, when it wears none) as an actor
// at the target's start position in the scenario's own world (its sky, sun
// and haze), heading east, seen by a camera with the follower camera's
// intrinsics from where the formation puts the follower (the controller's
// offset, scaled to db_range_m when that is given), at every (pitch, yaw,
// roll) of the Database-1 or -2 grid, one actor keyframe per physics step
// so that each render shows one pose. The angles are the leader's attitude
// in its heading frame, R = Rz(yaw) Ry(pitch) Rx(roll): pitch > 0 lowers
// the nose (a multirotor in forward flight: the grids are one-sided, and
// this is the side a follower sees), yaw > 0 turns it left, roll > 0 lowers
// the right side. Each silhouette is cut from its colour render against a
// render of the empty sky by the pipeline's own segmentation
// (CutLeaderSilhouette), so entries and observations lose the same
// sub-pixel parts (a rotor disc edge-on) and range from area is not biased
// by them; m00 is the coverage-weighted area.
#include "build/leader_tables.h"

#include <opencv2/imgproc.hpp>

#include "build/dm642_latency.h"
#include "uavtb/core/frames.h"
#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios {
namespace {

namespace fs = std::filesystem;
using perception::PoseAngles;

constexpr char kLutCamera[] = "lut";
constexpr double kRigStep_s = 0.002;

perception::MomentKind KindOf(const std::string& name) {
  if (name == "hu" || name == "hu_lut") return perception::MomentKind::kHu;
  if (name == "crm" || name == "crm_lut") return perception::MomentKind::kComplexRadial;
  return perception::MomentKind::kZernike;
}

const VehicleConfig& Target(const Scenario& s, const std::string& target) {
  for (const VehicleConfig& v : s.vehicles) {
    if (v.name == target) return v;
  }
  return s.vehicles.front();  // the loader checked the target exists
}

sim::AirframeSkin TargetSkin(const Scenario& s, const std::string& target) {
  const VehicleConfig& v = Target(s, target);
  return v.airframe ? *v.airframe : sim::AirframeSkin{"quad_x_450", 0.0};
}

// Where the table's camera sits relative to the leader, in its heading
// frame: the offset of the controller that follows through this camera
// (20 m straight behind without one), scaled to db_range_m when given.
Vec3 TableOffset(const Scenario& s, const CameraConfig& c) {
  Vec3 offset(-20, 0, 0);
  for (const ControllerConfig& ctl : s.controllers) {
    const Vec3& o = ctl.formation.offset_leader_frame;
    if (ctl.vehicle == c.vehicle && ctl.camera == c.name && o.norm() > 0) offset = o;
  }
  const double range = c.perception->leader_moments.db_range_m;
  return range > 0 ? Vec3(offset.normalized() * range) : offset;
}

StatusOr<LeaderViews> RenderLeaderViews(const Scenario& s, const sim::AirframeSkin& skin,
                                        const Vec3& livery, const Vec3& at,
                                        const perception::PoseGrid& grid, const Vec3& offset,
                                        const sim::CameraMount& intrinsics,
                                        const perception::LeaderMomentsOptions& segment) {
  sim::WorldSpec spec;
  spec.world_file = s.world_file;
  spec.vehicle_template = s.vehicle_template;
  spec.timestep_s = kRigStep_s;
  LeaderViews views;
  views.poses = perception::GridPoses(grid);
  sim::ActorSpec actor;
  actor.name = "leader";
  actor.airframe = skin;
  actor.rgb = livery;
  const Tick step = FromSeconds(kRigStep_s);
  for (size_t k = 0; k < views.poses.size(); ++k) {
    const PoseAngles& a = views.poses[k];
    actor.times_s.push_back(ToSeconds(static_cast<Tick>(k) * step));
    actor.positions.push_back(at);
    actor.rpy_deg.push_back(Vec3(a.roll_deg, -a.pitch_deg, a.yaw_deg));
  }
  spec.actors = {actor};
  sim::CameraMount camera = intrinsics;
  camera.name = kLutCamera;
  camera.pos_body = at + offset;
  const Vec3 look = -offset;
  camera.rpy_deg = Vec3(0, RadToDeg(std::atan2(look.z(), look.head<2>().norm())),
                        RadToDeg(std::atan2(look.y(), look.x())));
  spec.world_cameras = {camera};
  auto world = sim::World::Create(spec);
  if (!world.ok()) return world.status();
  auto renderer = render::Renderer::Create(*world.value());
  if (!renderer.ok()) return renderer.status();
  sim::World& w = *world.value();
  const int label = w.objects().front().label_id;
  const std::string name = std::string(sim::kWorldCameraOwner) + "/" + kLutCamera;
  render::RenderRequest colour_only;
  colour_only.labels = false;
  auto grey = [&]() -> StatusOr<cv::Mat> {
    auto frame = renderer.value()->Render(w, name, colour_only, nullptr);
    if (!frame.ok()) return frame.status();
    cv::Mat out;
    cv::cvtColor(frame.value().image, out, cv::COLOR_BGR2GRAY);
    return out;
  };
  w.SetVisible(label, false);
  auto sky = grey();
  if (!sky.ok()) return sky.status();
  w.SetVisible(label, true);
  for (size_t k = 0; k < views.poses.size(); ++k) {
    if (k > 0) w.Step();
    auto image = grey();
    if (!image.ok()) return image.status();
    auto cut = perception::CutLeaderSilhouette(image.value(), sky.value(), segment);
    if (!cut) {
      return Status::Error("leader table: airframe " + skin.class_name +
                           " shows no silhouette at " + FormatNumber(offset.norm()) +
                           " m (pitch, yaw, roll " + FormatNumber(views.poses[k].pitch_deg) + ", " +
                           FormatNumber(views.poses[k].yaw_deg) + ", " +
                           FormatNumber(views.poses[k].roll_deg) + ")");
    }
    views.masks.push_back(std::move(cut->mask));
    views.areas_px.push_back(cut->area_px);
  }
  return views;
}

// What the rendered silhouettes depend on: airframe, colour, grid, range,
// intrinsics and the segmentation options.
std::string ViewsKey(const Scenario& s, const CameraConfig& c, const Vec3& offset) {
  const LeaderMomentsConfig& cfg = c.perception->leader_moments;
  const sim::AirframeSkin skin = TargetSkin(s, c.perception->target);
  const Vec3 livery = Target(s, c.perception->target).livery_rgb;
  const perception::LeaderMomentsOptions& o = cfg.options;
  std::string key = skin.class_name;
  for (const double v :
       {skin.size_m, livery.x(), livery.y(), livery.z(), static_cast<double>(cfg.db_grid),
        offset.x(), offset.y(), offset.z(), c.mount.fovy_deg, static_cast<double>(c.mount.width),
        static_cast<double>(c.mount.height), static_cast<double>(o.threshold),
        static_cast<double>(o.close_kernel_px), static_cast<double>(o.min_area_px),
        static_cast<double>(o.merge_gap_px)}) {
    key += '|';
    key += FormatNumber(v);
  }
  return key;
}

// The built table of `kind` for one camera (rendered once per distinct
// airframe, grid, viewpoint and intrinsics; built once per kind).
StatusOr<std::shared_ptr<const perception::PoseTable>> BuiltTable(const Scenario& s,
                                                                  const CameraConfig& c,
                                                                  perception::MomentKind kind,
                                                                  LeaderTables& cache) {
  const LeaderMomentsConfig& cfg = c.perception->leader_moments;
  const sim::AirframeSkin skin = TargetSkin(s, c.perception->target);
  const Vec3 offset = TableOffset(s, c);
  const std::string key = ViewsKey(s, c, offset);
  const bool dm642 = cfg.arithmetic == "dm642";
  const std::string table_key =
      key + "|" + std::to_string(static_cast<int>(kind)) + (dm642 ? "|dm642" : "");
  if (auto it = cache.tables.find(table_key); it != cache.tables.end()) return it->second;
  auto views_it = cache.views.find(key);
  if (views_it == cache.views.end()) {
    auto views = RenderLeaderViews(
        s, skin, Target(s, c.perception->target).livery_rgb,
        Target(s, c.perception->target).start_pos,
        cfg.db_grid == 1 ? perception::kDatabase1Grid : perception::kDatabase2Grid, offset, c.mount,
        cfg.options);
    if (!views.ok()) return views.status();
    views_it = cache.views.emplace(key, std::move(views).value()).first;
  }
  perception::PoseTableOptions options;
  options.signature.kind = kind;
  // The dm642 kernels' Zernike layout: the disk resampled to 64 x 64 cells
  // (dm642/zernike.h), so that the entries and the kernel's vectors agree.
  if (dm642) options.signature.vector.zernike.grid_size = DM642_ZERNIKE_GRID;
  options.reference_range_m = offset.norm();
  auto table = perception::CreatePoseTable(options);
  if (!table.ok()) return table.status();
  const LeaderViews& views = views_it->second;
  for (size_t k = 0; k < views.masks.size(); ++k) {
    perception::PoseEntry entry;
    entry.angles = views.poses[k];
    entry.signature = table.value()->signature().Compute(views.masks[k]);
    entry.theta_rad = perception::PrincipalAxisAngleRad(perception::ComputeMoments(views.masks[k]));
    entry.m00 = views.areas_px[k];
    if (Status st = table.value()->AddEntry(std::move(entry)); !st.ok()) return st;
  }
  std::shared_ptr<const perception::PoseTable> shared = std::move(table).value();
  cache.tables.emplace(table_key, shared);
  return shared;
}

StatusOr<perception::LeaderMomentsResources> Resources(const Scenario& s, const CameraConfig& c,
                                                       LeaderTables& cache) {
  const LeaderMomentsConfig& cfg = c.perception->leader_moments;
  perception::LeaderMomentsResources r;
  if (cfg.arithmetic == "dm642") r.kernels = perception::Dm642LeaderKernels();
  if (!cfg.needs_table()) return r;
  std::shared_ptr<const perception::PoseTable> file_table;
  if (!cfg.db_file.empty()) {
    auto loaded = perception::LoadPoseTable(cfg.db_file);
    if (!loaded.ok()) return loaded.status();
    file_table = std::move(loaded).value();
  }
  for (const auto& [choice, out] :
       {std::pair{cfg.identify, &r.identify_table}, std::pair{cfg.pose, &r.pose_table}}) {
    if (choice == "none") continue;
    if (file_table) {
      *out = file_table;
      continue;
    }
    auto table = BuiltTable(s, c, KindOf(choice), cache);
    if (!table.ok()) return table.status();
    *out = table.value();
  }
  if (cfg.arithmetic == "dm642") {
    for (auto* table : {&r.identify_table, &r.pose_table}) {
      if (!*table) continue;
      auto fixed = perception::CreateDm642PoseTable(*table);
      if (!fixed.ok()) return fixed.status();
      *table = std::move(fixed).value();
    }
  }
  return r;
}

}  // namespace

StatusOr<std::unique_ptr<perception::LeaderPipeline>> MakeLeaderMomentsPipeline(
    const Scenario& s, const CameraConfig& c, LeaderTables& cache) {
  const PerceptionConfig& p = *c.perception;
  auto resources = Resources(s, c, cache);
  if (!resources.ok()) {
    return Status::Error("camera " + c.vehicle + "/" + c.name + ": " +
                         resources.status().message());
  }
  auto pipeline =
      perception::CreateLeaderMomentsPipeline(p.leader_moments.options, resources.value());
  if (!pipeline.ok()) return pipeline.status();
  if (p.leader_moments.latency == "dm642_model") {
    auto model = MakeDm642Latency(p.leader_moments);
    if (!model.ok()) return model.status();
    return perception::CreateDm642TimedPipeline(std::move(pipeline).value(), model.value());
  }
  return std::unique_ptr<perception::LeaderPipeline>(std::move(pipeline).value());
}

}  // namespace uavtb::scenarios
