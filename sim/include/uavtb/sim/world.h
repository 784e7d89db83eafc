// World: the only user of mj_* stepping (ARCHITECTURE.md). Built from a
// WorldSpec: a base world MJCF from worlds/, N vehicles stamped from a vehicle
// template with name prefixes ("<vehicle>/..."), and scripted actors on mocap
// bodies. Vehicles move only by MuJoCo dynamics; only mocap actors are scripted.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/tick.h"
#include "uavtb/core/types.h"
#include "uavtb/sim/environment.h"
#include "uavtb/sim/layout.h"
#include "uavtb/sim/quadrotor.h"
#include "uavtb/sim/wind.h"

struct mjModel_;
struct mjData_;

namespace uavtb::sim {

// A camera fixed to a vehicle body. Zero rpy looks along body +x (forward) with
// image up along body +z and image right along body -y. rpy_deg = (roll, pitch,
// yaw) rotates the camera about body axes, applied yaw first, then pitch, then
// roll about the optical axis:
//
//   R_body_mount = Rz(yaw) * Ry(-pitch) * Rx(roll)
//
// where the mount frame is FLU-like (x = optical axis, y = image left, z =
// image up) and Rx/Ry/Rz are right-handed rotations about body x/y/z. So
// yaw > 0 turns the camera left, pitch > 0 tilts it up (nose up; the minus sign
// because a right-handed turn about +y (left) dips +x), pitch = -90 looks
// straight down with image up = body +x, and roll > 0 banks the camera right
// (its up vector tilts towards image right; the scene appears turned
// counter-clockwise in the image).
//
// Camera frames derived from it (columns = camera axes in the mount frame):
//   MuJoCo camera (looks along -z, up +y, right +x):  R_mount_mjcam = [-y | z | -x]
//                    i.e. xyaxes="0 -1 0 0 0 1" for zero rpy
//   OpenCV camera (x right, y down, z forward):      R_mount_cv = [-y | -z | x]
// render::MountRotation must equal CameraMountRotation(rpy_deg) * R_mount_cv.
struct CameraMount {
  std::string name;  // unique per vehicle
  Vec3 pos_body = Vec3(0.15, 0.0, 0.0);
  Vec3 rpy_deg = Vec3::Zero();
  double fovy_deg = 60.0;
  int width = 640;
  int height = 480;
};

// A vehicle or actor drawn as a class of the airframe catalogue (airframes.h,
// docs/airframes.md) instead of its own geoms. The airframe's geoms are
// visual only (no contacts, no mass): a vehicle still flies, collides and
// weighs as its template says. They sit in a body "<object>/airframe/base"
// fixed to the object's root body at its origin, nose along body +x, with
// materials "<object>/airframe/body|wing|rotor|engine" (the object's colour
// tints "body"; the others keep the catalogue's greys) and the class's
// infrared temperatures.
struct AirframeSkin {
  std::string class_name;  // a name of AirframeCatalogue(), e.g. "cessna_like"
  // Largest extent of the airframe's bounding box (AirframeExtent) after a
  // uniform scaling; 0 keeps the class's own size.
  double size_m = 0.0;
};

struct VehicleSpec {
  std::string name;                // prefix of every MJCF element of this vehicle
  std::string type = "quadrotor";  // only quadrotor for now
  // Spawn pose; the rotors start at hover thrust (weight / 4) so an airborne
  // start does not drop while the motors spin up.
  Vec3 start_pos = Vec3(0, 0, 30);
  double start_yaw_rad = 0.0;
  // Livery: colour of the arms and rotor discs, RGB in [0,1] (with an
  // airframe: of its "body" material).
  Vec3 livery_rgb = Vec3(1.0, 0.35, 0.0);
  QuadrotorParams params;
  std::vector<CameraMount> cameras;
  // Set: the template's visual-only geoms (between its {{visual_begin}} and
  // {{visual_end}} markers) give way to the airframe, and its colliding geoms
  // are moved to geom group 3, which MuJoCo does not draw by default, so only
  // the airframe is seen. Mass, inertia, rotors and contacts are unchanged.
  std::optional<AirframeSkin> airframe;
};

// A scripted object on a mocap body, moved along a piecewise-linear path
// (held at the last point). Actors are drawn and labelled but take no part in
// contacts.
struct ActorSpec {
  std::string name;
  std::string shape = "box";  // box | sphere | cylinder | capsule
  // MuJoCo geom size: box half-extents; sphere (radius); cylinder and capsule
  // (radius, half-length). Positions are of the geom centre.
  Vec3 size = Vec3(0.5, 0.5, 0.5);
  Vec3 rgb = Vec3(0.6, 0.6, 0.6);  // with an airframe: of its "body" material
  // Set: drawn as this airframe (centred on the path) instead of shape and size.
  std::optional<AirframeSkin> airframe;
  std::vector<double> times_s;  // strictly increasing, times_s[0] = 0
  std::vector<Vec3> positions;  // same length as times_s
  // Orientation keyframes, empty (level, body axes along the world's) or one
  // per path point: (roll, pitch, yaw) in degrees with the CameraMount
  // convention, R_world_body = Rz(yaw) * Ry(-pitch) * Rx(roll) (yaw > 0 turns
  // the nose left, pitch > 0 raises it, roll > 0 lowers the right wing).
  // Between points the orientation is the quaternion slerp of the two
  // keyframes (the shorter way round: a turn of 180 degrees or more needs
  // intermediate points); held after the last one.
  std::vector<Vec3> rpy_deg;
  // What it is, for labels and metrics: "person", "car", "building", "tree",
  // "fence", "ground" (flat patches: neither obstacle nor label) or the
  // default "obstacle".
  std::string category = "obstacle";
  // Apparent temperature in kelvin for the IR renderer (an
  // "ir:geom:<actor>/geom" entry); unset: the world's default.
  std::optional<double> temperature_k;
  // Surface texture under the colour (real roofs, crowns and gravel are not
  // flat colour, and registration and parallax need texture): "" (flat),
  // one of kActorTextures, grey random-mark textures the composer defines
  // and `rgb` tints.
  std::string texture;
};

// The names ActorSpec::texture may take.
inline constexpr std::string_view kActorTextures[] = {"tiles", "foliage", "grass", "gravel"};

// World cameras are named "<kWorldCameraOwner>/<camera>", as if carried by a
// vehicle of that name, so no vehicle or actor may take it.
inline constexpr char kWorldCameraOwner[] = "world";

struct WorldSpec {
  std::filesystem::path world_file;        // base MJCF, e.g. worlds/open_field.xml
  std::filesystem::path vehicle_template;  // e.g. worlds/quadrotor.xml
  double timestep_s = 0.002;
  std::vector<VehicleSpec> vehicles;
  std::vector<ActorSpec> actors;
  // Cameras fixed in the world, named "world/<name>" (so CameraId("world",
  // name) finds them; no object may be named "world"). pos_body is the
  // position in the world frame and rpy_deg turns the camera about the world
  // axes with the CameraMount formula: zero looks along world +x with image
  // up along world +z; rpy (0, -90, 90) looks straight down with image up
  // along world +y.
  std::vector<CameraMount> world_cameras;
  // Wind felt by every vehicle through its air-relative drag; none when empty.
  // Gusts draw from Rng(seed, "sim.wind").
  std::optional<WindOptions> wind;
  // Sun, sky and ground overrides applied to the compiled model.
  EnvironmentOptions environment;
  // Overrides the world's <quality offsamples> (the colour pass's MSAA
  // samples; 0: none) in [0, 16]. The renderer's cost is mostly this pass.
  std::optional<int> msaa_samples;
  // Seeded content appended to `actors` by World::Create (layout.h).
  std::optional<LandingAreaOptions> layout;
  std::optional<CrowdOptions> crowd;
  double duration_s = 0.0;  // how long the crowd walks
  std::uint64_t seed = 0;
};

// An object that ground-truth labels can refer to: a vehicle or an actor.
struct ObjectInfo {
  int label_id = 0;  // 1-based, stable: vehicles first (spec order), then actors
  std::string name;
  std::string kind;           // "vehicle" | "actor"
  int body_id = -1;           // root body in the mjModel
  std::vector<int> geom_ids;  // every geom of the object (subtree of body_id)
};

// R_body_mount of the formula above (mount frame: x optical axis, y left, z up).
Mat3 CameraMountRotation(const Vec3& rpy_deg);
// Orientation of the MuJoCo <camera> element in the body frame (its quat):
// R_body_mount * R_mount_mjcam.
Quat CameraQuatInBody(const Vec3& rpy_deg);

// Number of MuJoCo warnings (mju_user_warning) seen by this process since it
// started. World routes them to uavtb::Log; tests assert this stays 0.
int MujocoWarningCount();

struct MjModelDeleter {
  void operator()(mjModel_* m) const;
};
struct MjDataDeleter {
  void operator()(mjData_* d) const;
};

class World {
 public:
  // Composes the MJCF and compiles it. Errors name the file and line where
  // MuJoCo reports one (the base world is compiled on its own first, so its
  // errors point into the world file).
  static StatusOr<std::unique_ptr<World>> Create(const WorldSpec& spec);

  // The composed MJCF text (for --dump-mjcf and debugging).
  const std::string& mjcf() const { return mjcf_; }

  // Advances one physics step: advances the wind, applies per-vehicle drag (on
  // the air-relative velocity) through xfrc_applied, runs mj_step, then moves
  // the mocap actors to the new time and recomputes kinematics, so that after
  // Step every pose in data() (bodies, geoms, cameras) refers to time().
  void Step();
  Tick time() const { return time_; }
  Tick timestep() const { return timestep_; }

  int num_vehicles() const { return static_cast<int>(spec_.vehicles.size()); }
  int VehicleIndex(const std::string& name) const;  // -1 if unknown
  const VehicleSpec& vehicle_spec(int v) const { return spec_.vehicles[v]; }

  // Wind velocity (world frame) during the last step; zero without wind.
  Vec3 wind_world() const { return wind_ ? wind_->current() : Vec3::Zero(); }

  // The simulator's true state of vehicle v: for labels, metrics and the
  // navigation model (sim/navigation.h) only. Perception, controllers and
  // autopilots see the vehicle's navigation estimate instead.
  VehicleState TrueState(int v) const;

  // Rotor thrust commands in newtons, clamped to the thrust limits; the
  // actuators' first-order lag (dyntype filter) turns them into thrust.
  void SetMotorCommands(int v, const std::array<double, 4>& thrust_n);

  // Hides or shows an object in rendering (the leader-loss event).
  void SetVisible(int label_id, bool visible);
  bool visible(int label_id) const;

  const std::vector<ObjectInfo>& objects() const { return objects_; }
  // Every actor, the scenario's then the generated ones (layout, crowd),
  // in the order of objects().
  const std::vector<ActorSpec>& actors() const { return spec_.actors; }
  // MuJoCo camera id of camera `camera` on vehicle `vehicle` ("world" for a
  // world camera), -1 if unknown.
  int CameraId(const std::string& vehicle, const std::string& camera) const;
  const std::vector<CameraMount>& world_cameras() const { return spec_.world_cameras; }
  // Turns camera `camera` of vehicle v to the mount angles rpy_deg (the
  // CameraMount convention; position, field of view and size stay): a
  // pan/tilt gimbal driven between steps. The MuJoCo camera and
  // vehicle_spec(v).cameras change together, so renders, labels and the
  // frames' CameraModel agree from the next render on. Errors: no such
  // vehicle or camera.
  Status SetCameraMount(int v, const std::string& camera, const Vec3& rpy_deg);

  // Ground-truth pose of an object's root body (labels and metrics only).
  Vec3 ObjectPosition(int label_id) const;
  Quat ObjectOrientation(int label_id) const;

  const mjModel_* model() const { return model_.get(); }
  mjData_* data() const { return data_.get(); }

  // Everything Step() changes: MuJoCo's data (positions, velocities, motor
  // activations, commands, warm start), the wind model and its stream, the
  // clock and the visibility flags. Saving, stepping ahead and restoring
  // leaves the run exactly as if the look-ahead never happened (sub-frame
  // renders for exposure and rolling-shutter effects). A Snapshot belongs to
  // the world that saved it; reuse one to avoid reallocating MuJoCo's buffers.
  class Snapshot {
   public:
    Snapshot();
    ~Snapshot();
    Snapshot(Snapshot&&) noexcept;
    Snapshot& operator=(Snapshot&&) noexcept;

   private:
    friend class World;
    const mjModel_* model = nullptr;
    std::unique_ptr<mjData_, MjDataDeleter> data;
    std::optional<WindModel> wind;
    Tick time = 0;
    std::vector<bool> visible;
  };
  void Save(Snapshot& snapshot) const;
  // Puts back a state saved from this world.
  void Restore(const Snapshot& snapshot);

 private:
  World() = default;
  WorldSpec spec_;
  std::string mjcf_;
  std::unique_ptr<mjModel_, MjModelDeleter> model_;
  std::unique_ptr<mjData_, MjDataDeleter> data_;
  std::vector<ObjectInfo> objects_;
  std::vector<bool> visible_;
  std::optional<WindModel> wind_;
  Tick time_ = 0;
  Tick timestep_ = 2000;
  struct VehicleHandles {
    int body_id = -1;
    int qpos_adr = -1;  // free joint: 3 position + 4 quaternion (w x y z)
    int qvel_adr = -1;  // free joint: 3 linear (world) + 3 angular (body frame)
    std::array<int, 4> actuator_ids{};
  };
  std::vector<VehicleHandles> handles_;
  std::vector<int> actor_mocap_ids_;  // per actor, index into mocap_pos

  Status Bind();  // resolves handles_ and objects_ after compilation
  void MoveActors(double t_s);
  void ApplyDrag();
};

}  // namespace uavtb::sim
