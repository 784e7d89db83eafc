#include "uavtb/sim/world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <regex>

#include "uavtb/core/frames.h"
#include "uavtb/core/log.h"
#include "uavtb/sim/mjcf_composer.h"

namespace uavtb::sim {
namespace {

constexpr char kScenarioFileName[] = "scenario.xml";

std::atomic<int> g_mujoco_warnings{0};

void OnMujocoWarning(const char* message) {
  g_mujoco_warnings.fetch_add(1);
  Log(LogLevel::kWarning, std::string("MuJoCo: ") + message);
}

// mju_user_warning is one process-wide hook; install it once.
void InstallWarningHandler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = &OnMujocoWarning; });
}

// mj_loadXML reports compiler warnings through its error buffer while still
// returning a model; they count as warnings like any other.
void ReportLoadWarning(const char* text) {
  if (text[0] != '\0') OnMujocoWarning(text);
}

// MuJoCo's messages span lines and spell the line number three ways ("line
// 3", "Line number=3", "line = 3"); make them one "file:line: message" line.
std::string FormatMujocoError(const std::string& file, const char* raw) {
  std::string message = std::regex_replace(std::string(raw), std::regex(R"(\s*\n\s*)"), "; ");
  message = std::regex_replace(message, std::regex(R"(^(; )+|(; )+$)"), "");
  message = std::regex_replace(message, std::regex(":; "), ": ");
  std::smatch line;
  if (std::regex_search(message, line, std::regex(R"([Ll]ine(?: number)?\s*=?\s*(\d+))"))) {
    return file + ":" + line[1].str() + ": " + message;
  }
  return file + ": " + message;
}

// The text of line `line` (1-based) of `text`, for errors in composed MJCF.
std::string LineOf(const std::string& text, int line) {
  size_t begin = 0;
  for (int i = 1; i < line && begin != std::string::npos; ++i) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return "";
  const size_t end = text.find('\n', begin);
  const std::string s = text.substr(begin, end == std::string::npos ? end : end - begin);
  const size_t first = s.find_first_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first);
}

// Compiles the base world on its own so that its errors point into its file.
Status CheckWorldFile(const std::filesystem::path& world_file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(world_file, ec)) {
    return Status::Error(world_file.string() + ": file not found");
  }
  char error[1024] = "";
  mjModel* m = mj_loadXML(world_file.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) return Status::Error(FormatMujocoError(world_file.string(), error));
  ReportLoadWarning(error);
  mj_deleteModel(m);
  return Status::Ok();
}

// Loads MJCF text through an in-memory file, as MuJoCo 2.2.2 has no
// load-from-string call.
StatusOr<mjModel*> LoadFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB of name tables: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kScenarioFileName, static_cast<int>(xml.size())) != 0) {
    return Status::Error("cannot create the in-memory scenario file");
  }
  const int index = mj_findFileVFS(vfs.get(), kScenarioFileName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kScenarioFileName, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) return Status::Error(FormatMujocoError(kScenarioFileName, error));
  ReportLoadWarning(error);
  return m;
}

// MuJoCo 2.2.2 keeps the activations of stateful actuators (ours: the motor
// filters) at the end of act[], in actuator order, after the stateless ones.
int ActIndex(const mjModel* m, int actuator_id) { return actuator_id - (m->nu - m->na); }

// Where t_s falls on an actor's path: between points k and k + 1, a fraction
// u of the way (k the last point and u 0 at and after its time).
struct PathPosition {
  size_t k = 0;
  double u = 0.0;
};

PathPosition Locate(const ActorSpec& a, double t_s) {
  if (t_s <= a.times_s.front()) return {0, 0.0};
  if (t_s >= a.times_s.back()) return {a.times_s.size() - 1, 0.0};
  const auto upper = std::upper_bound(a.times_s.begin(), a.times_s.end(), t_s);
  const size_t k = static_cast<size_t>(upper - a.times_s.begin()) - 1;
  return {k, (t_s - a.times_s[k]) / (a.times_s[k + 1] - a.times_s[k])};
}

Vec3 Lerp(const ActorSpec& a, const PathPosition& at) {
  if (at.u == 0.0) return a.positions[at.k];
  return a.positions[at.k] + at.u * (a.positions[at.k + 1] - a.positions[at.k]);
}

// Eigen's slerp takes the shorter arc between the two keyframes.
Quat Slerp(const ActorSpec& a, const PathPosition& at) {
  const Quat q = internal::ActorOrientation(a, at.k);
  if (at.u == 0.0) return q;
  return q.slerp(at.u, internal::ActorOrientation(a, at.k + 1)).normalized();
}

}  // namespace

void MjModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MjDataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

int MujocoWarningCount() { return g_mujoco_warnings.load(); }

Mat3 CameraMountRotation(const Vec3& rpy_deg) {
  return (Eigen::AngleAxisd(DegToRad(rpy_deg.z()), Vec3::UnitZ()) *
          Eigen::AngleAxisd(-DegToRad(rpy_deg.y()), Vec3::UnitY()) *
          Eigen::AngleAxisd(DegToRad(rpy_deg.x()), Vec3::UnitX()))
      .toRotationMatrix();
}

Quat CameraQuatInBody(const Vec3& rpy_deg) {
  Mat3 R_mount_mjcam;
  R_mount_mjcam.col(0) = -Vec3::UnitY();  // image right
  R_mount_mjcam.col(1) = Vec3::UnitZ();   // image up
  R_mount_mjcam.col(2) = -Vec3::UnitX();  // MuJoCo cameras look along their -z
  return Quat(CameraMountRotation(rpy_deg) * R_mount_mjcam).normalized();
}

StatusOr<std::unique_ptr<World>> World::Create(const WorldSpec& scenario_spec) {
  InstallWarningHandler();
  // The seeded content joins the scenario's actors before anything checks
  // names, so a generated name that clashes is reported like any other.
  WorldSpec spec = scenario_spec;
  if (spec.layout) {
    if (Status s = spec.layout->Validate(); !s.ok()) return Status::Error("layout: " + s.message());
    for (ActorSpec& a : LandingAreaActors(*spec.layout, spec.duration_s, spec.seed)) {
      spec.actors.push_back(std::move(a));
    }
  }
  if (spec.crowd) {
    if (Status s = spec.crowd->Validate(); !s.ok()) return Status::Error("crowd: " + s.message());
    const std::vector<ActorSpec> around = spec.actors;
    for (ActorSpec& a : CrowdActors(*spec.crowd, spec.duration_s, around, spec.seed)) {
      spec.actors.push_back(std::move(a));
    }
  }
  if (Status s = internal::ValidateWorldSpec(spec); !s.ok()) return s;
  if (spec.wind) {
    if (Status s = spec.wind->Validate(); !s.ok()) return Status::Error("wind: " + s.message());
  }
  const Tick timestep = FromSeconds(spec.timestep_s);
  if (timestep <= 0 || std::abs(ToSeconds(timestep) - spec.timestep_s) > 1e-12) {
    return Status::Error("timestep_s must be a whole number of microseconds");
  }
  if (Status s = CheckWorldFile(spec.world_file); !s.ok()) return s;
  StatusOr<std::string> world_xml = internal::ReadTextFile(spec.world_file);
  if (!world_xml.ok()) return world_xml.status();
  StatusOr<std::string> template_xml = internal::ReadTextFile(spec.vehicle_template);
  if (!template_xml.ok()) return template_xml.status();
  StatusOr<std::string> mjcf =
      internal::ComposeScenario(spec, world_xml.value(), template_xml.value());
  if (!mjcf.ok()) return mjcf.status();

  StatusOr<mjModel*> model = LoadFromString(mjcf.value());
  if (!model.ok()) {
    // The world compiled alone, so the fault is in the template or the spec;
    // quote the composed line, as the composed text is not kept on failure.
    const std::string& message = model.status().message();
    std::smatch line;
    std::string quote;
    if (std::regex_search(message, line, std::regex(R"(^scenario\.xml:(\d+):)"))) {
      quote = " [composed line: " + LineOf(mjcf.value(), std::stoi(line[1].str())) + "]";
    }
    return Status::Error("vehicle template " + spec.vehicle_template.string() + " composed with " +
                         spec.world_file.string() + ": " + message + quote);
  }
  if (Status s = internal::ApplyEnvironment(spec.environment, model.value()); !s.ok()) {
    mj_deleteModel(model.value());
    return Status::Error("environment: " + s.message());
  }
  if (spec.msaa_samples) model.value()->vis.quality.offsamples = *spec.msaa_samples;
  std::unique_ptr<World> world(new World());
  world->spec_ = spec;
  world->mjcf_ = std::move(mjcf).value();
  world->model_.reset(model.value());
  world->data_.reset(mj_makeData(world->model_.get()));
  world->timestep_ = timestep;
  if (spec.wind) world->wind_.emplace(*spec.wind, spec.seed);
  if (Status s = world->Bind(); !s.ok()) return s;

  // Spawn every vehicle in trimmed hover (rotor thrust = weight / 4), so an
  // airborne start does not drop while the motors spin up. On the ground the
  // extra thrust is below the weight, so it cannot lift the vehicle.
  mjModel* m = world->model_.get();
  mjData* d = world->data_.get();
  for (const VehicleHandles& h : world->handles_) {
    const double hover_n = m->body_subtreemass[h.body_id] * -m->opt.gravity[2] / 4.0;
    for (int id : h.actuator_ids) {
      const double thrust_n = std::clamp(hover_n, 0.0, m->actuator_ctrlrange[2 * id + 1]);
      d->ctrl[id] = thrust_n;
      d->act[ActIndex(m, id)] = thrust_n;
    }
  }
  world->MoveActors(0.0);
  mj_forward(m, d);
  return world;
}

Status World::Bind() {
  const mjModel* m = model_.get();
  objects_.clear();
  handles_.clear();
  actor_mocap_ids_.clear();
  for (const VehicleSpec& v : spec_.vehicles) {
    VehicleHandles h;
    h.body_id = mj_name2id(m, mjOBJ_BODY, (v.name + "/base").c_str());
    const int joint = mj_name2id(m, mjOBJ_JOINT, (v.name + "/root").c_str());
    if (h.body_id < 0 || joint < 0 || m->jnt_type[joint] != mjJNT_FREE) {
      return Status::Error(spec_.vehicle_template.string() +
                           ": the template needs a body '{{name}}/base' with a free joint "
                           "'{{name}}/root'");
    }
    h.qpos_adr = m->jnt_qposadr[joint];
    h.qvel_adr = m->jnt_dofadr[joint];
    for (int i = 0; i < 4; ++i) {
      const std::string name = v.name + "/motor" + std::to_string(i);
      h.actuator_ids[i] = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      if (h.actuator_ids[i] < 0) {
        return Status::Error(spec_.vehicle_template.string() + ": no actuator '" + name + "'");
      }
    }
    handles_.push_back(h);
    objects_.push_back({static_cast<int>(objects_.size()) + 1, v.name, "vehicle", h.body_id, {}});
  }
  for (const ActorSpec& a : spec_.actors) {
    const int body = mj_name2id(m, mjOBJ_BODY, a.name.c_str());
    actor_mocap_ids_.push_back(m->body_mocapid[body]);
    objects_.push_back({static_cast<int>(objects_.size()) + 1, a.name, "actor", body, {}});
  }
  // Every geom whose body lies in the object's subtree (body 0 is the world).
  for (int g = 0; g < m->ngeom; ++g) {
    for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b]) {
      const auto owner = std::find_if(objects_.begin(), objects_.end(),
                                      [b](const ObjectInfo& o) { return o.body_id == b; });
      if (owner != objects_.end()) {
        owner->geom_ids.push_back(g);
        break;
      }
    }
  }
  visible_.assign(objects_.size(), true);
  return Status::Ok();
}

World::Snapshot::Snapshot() = default;
World::Snapshot::~Snapshot() = default;
World::Snapshot::Snapshot(Snapshot&&) noexcept = default;
World::Snapshot& World::Snapshot::operator=(Snapshot&&) noexcept = default;

void World::Save(Snapshot& snapshot) const {
  if (snapshot.model != model_.get() || !snapshot.data) {
    snapshot.model = model_.get();
    snapshot.data.reset(mj_makeData(model_.get()));
  }
  mj_copyData(snapshot.data.get(), model_.get(), data_.get());
  snapshot.wind = wind_;
  snapshot.time = time_;
  snapshot.visible = visible_;
}

void World::Restore(const Snapshot& snapshot) {
  if (snapshot.model != model_.get() || !snapshot.data) {
    std::fprintf(stderr, "uavtb: World::Restore of a snapshot from another world\n");
    std::abort();  // a programming error, not an input error
  }
  mj_copyData(data_.get(), model_.get(), snapshot.data.get());
  wind_ = snapshot.wind;
  time_ = snapshot.time;
  visible_ = snapshot.visible;
}

void World::Step() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (wind_) wind_->Step(ToSeconds(timestep_));
  ApplyDrag();
  mj_step(m, d);
  time_ += timestep_;
  MoveActors(ToSeconds(time_));
  // mj_step leaves body poses at the start of the step; bring them (and the
  // cameras) to the new state so renders and labels refer to time().
  mj_kinematics(m, d);
  mj_camlight(m, d);
}

void World::ApplyDrag() {
  mjData* d = data_.get();
  for (size_t v = 0; v < handles_.size(); ++v) {
    const VehicleHandles& h = handles_[v];
    const QuadrotorParams& p = spec_.vehicles[v].params;
    const Vec3 v_world(d->qvel[h.qvel_adr], d->qvel[h.qvel_adr + 1], d->qvel[h.qvel_adr + 2]);
    // Linear (skin friction) plus quadratic (form) drag on the velocity
    // relative to the air. Applied at the centre of mass: no torque.
    const Vec3 v_air = v_world - wind_world();
    const Vec3 f_world = -p.drag_linear * v_air - p.drag_quadratic * v_air.norm() * v_air;
    mjtNum* xfrc = d->xfrc_applied + 6 * h.body_id;
    for (int i = 0; i < 3; ++i) {
      xfrc[i] = f_world[i];
      xfrc[3 + i] = 0.0;
    }
  }
}

void World::MoveActors(double t_s) {
  mjData* d = data_.get();
  for (size_t a = 0; a < spec_.actors.size(); ++a) {
    const ActorSpec& actor = spec_.actors[a];
    const PathPosition at = Locate(actor, t_s);
    const Vec3 p_world = Lerp(actor, at);
    mjtNum* pos = d->mocap_pos + 3 * actor_mocap_ids_[a];
    for (int i = 0; i < 3; ++i) pos[i] = p_world[i];
    if (actor.rpy_deg.empty()) continue;  // the body keeps its compiled (level) orientation
    const Quat q_world_body = Slerp(actor, at);
    mjtNum* quat = d->mocap_quat + 4 * actor_mocap_ids_[a];
    quat[0] = q_world_body.w();
    quat[1] = q_world_body.x();
    quat[2] = q_world_body.y();
    quat[3] = q_world_body.z();
  }
}

int World::VehicleIndex(const std::string& name) const {
  for (size_t v = 0; v < spec_.vehicles.size(); ++v) {
    if (spec_.vehicles[v].name == name) return static_cast<int>(v);
  }
  return -1;
}

VehicleState World::TrueState(int v) const {
  const VehicleHandles& h = handles_[v];
  const mjtNum* qpos = data_->qpos + h.qpos_adr;
  const mjtNum* qvel = data_->qvel + h.qvel_adr;
  VehicleState s;
  s.stamp = time_;
  s.p_world = Vec3(qpos[0], qpos[1], qpos[2]);
  s.q_world_body = Quat(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  // Free joint velocities: linear part in the world frame, angular part in the
  // body frame (what a body-fixed gyro reads); world_test checks both.
  s.v_world = Vec3(qvel[0], qvel[1], qvel[2]);
  s.w_body = Vec3(qvel[3], qvel[4], qvel[5]);
  return s;
}

void World::SetMotorCommands(int v, const std::array<double, 4>& thrust_n) {
  const mjModel* m = model_.get();
  for (int i = 0; i < 4; ++i) {
    const int id = handles_[v].actuator_ids[i];
    const double t = std::isfinite(thrust_n[i]) ? thrust_n[i] : 0.0;
    data_->ctrl[id] =
        std::clamp(t, m->actuator_ctrlrange[2 * id], m->actuator_ctrlrange[2 * id + 1]);
  }
}

void World::SetVisible(int label_id, bool visible) {
  if (label_id >= 1 && label_id <= static_cast<int>(visible_.size())) {
    visible_[label_id - 1] = visible;
  }
}

bool World::visible(int label_id) const {
  return label_id >= 1 && label_id <= static_cast<int>(visible_.size()) && visible_[label_id - 1];
}

Status World::SetCameraMount(int v, const std::string& camera, const Vec3& rpy_deg) {
  if (v < 0 || v >= num_vehicles()) {
    return Status::Error("SetCameraMount: no vehicle " + std::to_string(v));
  }
  VehicleSpec& vehicle = spec_.vehicles[v];
  const int id = CameraId(vehicle.name, camera);
  for (CameraMount& mount : vehicle.cameras) {
    if (mount.name != camera || id < 0) continue;
    mount.rpy_deg = rpy_deg;
    const Quat q = CameraQuatInBody(rpy_deg);
    mjtNum* quat = model_->cam_quat + 4 * id;
    quat[0] = q.w();
    quat[1] = q.x();
    quat[2] = q.y();
    quat[3] = q.z();
    mj_camlight(model_.get(), data_.get());  // cam_xpos / cam_xmat of the current state
    return Status::Ok();
  }
  return Status::Error("SetCameraMount: vehicle '" + vehicle.name + "' has no camera '" + camera +
                       "'");
}

int World::CameraId(const std::string& vehicle, const std::string& camera) const {
  return mj_name2id(model_.get(), mjOBJ_CAMERA, (vehicle + "/" + camera).c_str());
}

Vec3 World::ObjectPosition(int label_id) const {
  const mjtNum* x = data_->xpos + 3 * objects_[label_id - 1].body_id;
  return Vec3(x[0], x[1], x[2]);
}

Quat World::ObjectOrientation(int label_id) const {
  const mjtNum* q = data_->xquat + 4 * objects_[label_id - 1].body_id;
  return Quat(q[0], q[1], q[2], q[3]);
}

}  // namespace uavtb::sim
