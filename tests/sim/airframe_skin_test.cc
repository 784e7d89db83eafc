// Airframe skins on vehicles and actors, actor orientation keyframes and
// world cameras, on composed and compiled scenarios.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim_test_util.h"
#include "uavtb/core/frames.h"
#include "uavtb/sim/airframes.h"
#include "uavtb/sim/mjcf_composer.h"

namespace uavtb::sim {
namespace {

using testing::SimTest;
using testing::SourcePath;

bool StartsWith(const char* name, const std::string& prefix) {
  return name != nullptr && std::string(name).rfind(prefix, 0) == 0;
}

std::vector<int> GeomsPrefixed(const mjModel* m, const std::string& prefix) {
  std::vector<int> ids;
  for (int g = 0; g < m->ngeom; ++g) {
    if (StartsWith(mj_id2name(m, mjOBJ_GEOM, g), prefix)) ids.push_back(g);
  }
  return ids;
}

// Half extents along its body's axes of a compiled geom's bounding box,
// from its type, size and local pose (independent of airframes.cc).
Vec3 CompiledHalfExtent(const mjModel* m, int g) {
  const mjtNum* q = m->geom_quat + 4 * g;
  const Mat3 R = Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Vec3 size(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
  const Vec3 axis = R.col(2);
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return R.cwiseAbs() * size;
    case mjGEOM_ELLIPSOID:
      return (R * size.asDiagonal()).rowwise().norm();
    case mjGEOM_SPHERE:
      return Vec3::Constant(size.x());
    case mjGEOM_CAPSULE:
      return axis.cwiseAbs() * size.y() + Vec3::Constant(size.x());
    case mjGEOM_CYLINDER: {
      Vec3 h;
      for (int i = 0; i < 3; ++i) {
        h[i] = std::abs(axis[i]) * size.y() +
               size.x() * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      return h;
    }
    default:
      return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
}

// Bounding box size of geoms in their (common) body frame.
Vec3 CompiledExtent(const mjModel* m, const std::vector<int>& geoms) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int g : geoms) {
    const Vec3 pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
    lo = lo.cwiseMin(pos - CompiledHalfExtent(m, g));
    hi = hi.cwiseMax(pos + CompiledHalfExtent(m, g));
  }
  return hi - lo;
}

int CountGeomTags(const std::string& xml) {
  int n = 0;
  for (size_t at = xml.find("<geom "); at != std::string::npos; at = xml.find("<geom ", at + 1)) {
    ++n;
  }
  return n;
}

class AirframeSkinTest : public SimTest {
 protected:
  // "plain" (the template's looks) and "skinned" (a 1.5 m Cessna) side by side.
  WorldSpec TwoVehicles() const {
    WorldSpec spec = SpecWith(testing::kFlatWorld);
    spec.vehicles[0].name = "plain";
    VehicleSpec skinned;
    skinned.name = "skinned";
    skinned.start_pos = Vec3(10, 0, 30);
    skinned.livery_rgb = Vec3(0.2, 0.4, 0.9);
    skinned.airframe = AirframeSkin{"cessna_like", 1.5};
    spec.vehicles.push_back(skinned);
    return spec;
  }
};

TEST_F(AirframeSkinTest, SkinnedVehicleKeepsMassInertiaRotorsAndContacts) {
  auto world = MakeWorld(TwoVehicles());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const int plain = mj_name2id(m, mjOBJ_BODY, "plain/base");
  const int skinned = mj_name2id(m, mjOBJ_BODY, "skinned/base");
  const int airframe = mj_name2id(m, mjOBJ_BODY, "skinned/airframe/base");
  ASSERT_GE(plain, 0);
  ASSERT_GE(skinned, 0);
  ASSERT_GE(airframe, 0);
  EXPECT_EQ(m->body_parentid[airframe], skinned);
  EXPECT_EQ(m->body_mass[airframe], 0.0);
  EXPECT_EQ(m->body_subtreemass[skinned], m->body_subtreemass[plain]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m->body_inertia[3 * skinned + i], m->body_inertia[3 * plain + i]) << i;
    EXPECT_EQ(m->body_ipos[3 * skinned + i], m->body_ipos[3 * plain + i]) << i;
  }
  EXPECT_EQ(m->nu, 8);
  for (const std::string site : {"thrust0", "thrust1", "thrust2", "thrust3"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, ("skinned/" + site).c_str()), 0) << site;
  }
  // The colliding geoms stay (hidden in group 3); the visual ones are gone.
  for (const std::string name : {"hull", "skid_left", "skid_right"}) {
    const int plain_geom = mj_name2id(m, mjOBJ_GEOM, ("plain/" + name).c_str());
    const int g = mj_name2id(m, mjOBJ_GEOM, ("skinned/" + name).c_str());
    ASSERT_GE(g, 0) << name;
    EXPECT_EQ(m->geom_group[g], 3) << name;
    EXPECT_EQ(m->geom_group[plain_geom], 0) << name;
    EXPECT_EQ(m->geom_contype[g], m->geom_contype[plain_geom]) << name;
    EXPECT_EQ(m->geom_conaffinity[g], m->geom_conaffinity[plain_geom]) << name;
  }
  for (const std::string name : {"canopy", "battery", "arm0", "motor2", "rotor3", "strut1"}) {
    EXPECT_EQ(mj_name2id(m, mjOBJ_GEOM, ("skinned/" + name).c_str()), -1) << name;
    EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, ("plain/" + name).c_str()), 0) << name;
  }
}

TEST_F(AirframeSkinTest, SkinnedVehicleFliesExactlyLikeThePlainOne) {
  WorldSpec plain_spec = SpecWith(testing::kFlatWorld);
  WorldSpec skinned_spec = plain_spec;
  skinned_spec.vehicles[0].airframe = AirframeSkin{"heli_scout_3blade", 2.0};
  auto plain = MakeWorld(plain_spec);
  auto skinned = MakeWorld(skinned_spec);
  ASSERT_TRUE(plain && skinned);
  for (int step = 0; step < 500; ++step) {
    const std::array<double, 4> thrust = {3.4, 3.1, 3.3, 3.0};  // climbs, pitches and yaws
    plain->SetMotorCommands(0, thrust);
    skinned->SetMotorCommands(0, thrust);
    plain->Step();
    skinned->Step();
  }
  const VehicleState a = plain->TrueState(0), b = skinned->TrueState(0);
  EXPECT_GT((a.p_world - Vec3(0, 0, 30)).norm(), 0.1);
  EXPECT_NEAR((a.p_world - b.p_world).norm(), 0.0, 1e-9);
  EXPECT_NEAR(a.q_world_body.angularDistance(b.q_world_body), 0.0, 1e-9);
  EXPECT_NEAR((a.w_body - b.w_body).norm(), 0.0, 1e-9);
}

TEST_F(AirframeSkinTest, AirframeGeomsAreVisualOnlyLabelledAndScaledToSize) {
  auto world = MakeWorld(TwoVehicles());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const std::vector<int> geoms = GeomsPrefixed(m, "skinned/airframe/");
  const AirframeParams& cessna = FindAirframe("cessna_like")->params;
  EXPECT_EQ(static_cast<int>(geoms.size()), CountGeomTags(AirframeBodyMjcf(cessna, "x")));
  const int airframe = mj_name2id(m, mjOBJ_BODY, "skinned/airframe/base");
  for (int g : geoms) {
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    EXPECT_EQ(m->geom_group[g], 0);
    EXPECT_EQ(m->geom_bodyid[g], airframe);
  }
  // Largest extent 1.5 m, the class's proportions, nose along body +x.
  const Vec3 extent = CompiledExtent(m, geoms);
  EXPECT_NEAR(extent.maxCoeff(), 1.5, 1e-4);
  const Vec3 native = AirframeExtent(cessna);
  EXPECT_NEAR(extent.x() / extent.y(), native.x() / native.y(), 1e-4);
  const int fuselage = mj_name2id(m, mjOBJ_GEOM, "skinned/airframe/fuselage0");
  ASSERT_GE(fuselage, 0);
  const int wing = mj_name2id(m, mjOBJ_GEOM, "skinned/airframe/wing_left0");
  ASSERT_GE(wing, 0);
  EXPECT_GT(m->geom_pos[3 * wing + 1], 0.0);  // left wing on body +y
  // Labels: every geom of the vehicle, nested bodies included.
  const ObjectInfo& object = world->objects()[1];
  ASSERT_EQ(object.name, "skinned");
  std::vector<int> all = GeomsPrefixed(m, "skinned/");
  std::vector<int> labelled = object.geom_ids;
  std::sort(labelled.begin(), labelled.end());
  EXPECT_EQ(labelled, all);
  EXPECT_NE(std::find(labelled.begin(), labelled.end(), fuselage), labelled.end());
}

TEST_F(AirframeSkinTest, LiveryTintsTheBodyMaterialAndTemperaturesAreMerged) {
  auto world = MakeWorld(TwoVehicles());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const int body = mj_name2id(m, mjOBJ_MATERIAL, "skinned/airframe/body");
  ASSERT_GE(body, 0);
  EXPECT_NEAR(m->mat_rgba[4 * body + 0], 0.2, 1e-6);
  EXPECT_NEAR(m->mat_rgba[4 * body + 1], 0.4, 1e-6);
  EXPECT_NEAR(m->mat_rgba[4 * body + 2], 0.9, 1e-6);
  const AirframeThermal& thermal = FindAirframe("cessna_like")->params.thermal;
  const int engine = mj_name2id(m, mjOBJ_NUMERIC, "ir:skinned/airframe/engine");
  ASSERT_GE(engine, 0);
  EXPECT_EQ(m->numeric_data[m->numeric_adr[engine]], thermal.engine_k);
  // The template's per-geom temperatures went with their geoms.
  EXPECT_EQ(mj_name2id(m, mjOBJ_NUMERIC, "ir:geom:skinned/battery"), -1);
  EXPECT_GE(mj_name2id(m, mjOBJ_NUMERIC, "ir:geom:plain/battery"), 0);
}

TEST_F(AirframeSkinTest, NativeSizeIsTheClassExtent) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.vehicles[0].airframe = AirframeSkin{"quad_x_250", 0.0};
  auto world = MakeWorld(spec);
  ASSERT_TRUE(world);
  const Vec3 extent =
      CompiledExtent(world->model(), GeomsPrefixed(world->model(), "uav/airframe/"));
  EXPECT_NEAR((extent - AirframeExtent(FindAirframe("quad_x_250")->params)).norm(), 0.0, 1e-4);
}

TEST_F(AirframeSkinTest, BadSkinsAreRejected) {
  WorldSpec unknown = TwoVehicles();
  unknown.vehicles[1].airframe->class_name = "cesna_like";
  const std::string message = World::Create(unknown).status().message();
  EXPECT_NE(message.find("vehicle 'skinned'"), std::string::npos) << message;
  EXPECT_NE(message.find("cesna_like"), std::string::npos) << message;
  WorldSpec negative = TwoVehicles();
  negative.vehicles[1].airframe->size_m = -1.0;
  EXPECT_NE(World::Create(negative).status().message().find("size_m"), std::string::npos);
  // A template without the markers cannot wear an airframe.
  WorldSpec bare = TwoVehicles();
  bare.vehicle_template = WriteFile("bare_vehicle.xml", R"(<mujoco><worldbody>
    <body name="{{name}}/base" pos="{{pos}}"><freejoint name="{{name}}/root"/>
      <geom size="0.1"/>{{airframe}}</body>
  </worldbody></mujoco>)");
  const std::string bare_message = World::Create(bare).status().message();
  EXPECT_NE(bare_message.find("bare_vehicle.xml"), std::string::npos) << bare_message;
  EXPECT_NE(bare_message.find("{{visual_begin}}"), std::string::npos) << bare_message;
}

TEST(AirframeScaleTest, ScaleMultipliesTheShapeAndItsSizes) {
  for (const char* name : {"quad_x_250", "heli_tandem", "airliner_quad", "airship"}) {
    AirframeParams p = FindAirframe(name)->params;
    const Vec3 native = AirframeExtent(p);
    const AirframeSize nominal = AirframeNominalSize(p);
    p.scale = 0.25;
    ASSERT_TRUE(p.Validate().ok()) << name;
    EXPECT_NEAR((AirframeExtent(p) - 0.25 * native).norm(), 0.0, 1e-12 * native.norm()) << name;
    EXPECT_NEAR(AirframeNominalSize(p).length_m, 0.25 * nominal.length_m, 1e-12) << name;
    EXPECT_NEAR(AirframeNominalSize(p).span_m, 0.25 * nominal.span_m, 1e-12) << name;
  }
  AirframeParams p = FindAirframe("cessna_like")->params;
  p.scale = 0.0;
  EXPECT_EQ(p.Validate().message(), "airframe cessna_like: scale must be > 0, got 0");
  p.scale = std::nan("");
  EXPECT_NE(p.Validate().message().find("scale must be finite"), std::string::npos);
}

class ActorPoseTest : public SimTest {
 protected:
  // A target turning left through 90 degrees, then pitching and banking.
  WorldSpec TurningTarget() const {
    WorldSpec spec = SpecWith(testing::kFlatWorld);
    ActorSpec target;
    target.name = "target";
    target.airframe = AirframeSkin{"airliner_twin", 30.0};
    target.rgb = Vec3(0.9, 0.1, 0.1);
    target.times_s = {0.0, 2.0, 4.0};
    target.positions = {Vec3(0, 100, 50), Vec3(50, 100, 50), Vec3(50, 150, 60)};
    target.rpy_deg = {Vec3(0, 0, 0), Vec3(0, 0, 90), Vec3(30, 10, 90)};
    spec.actors = {target};
    return spec;
  }
  static Quat Rpy(double roll, double pitch, double yaw) {
    return Quat(CameraMountRotation(Vec3(roll, pitch, yaw)));
  }
  static Quat MocapQuat(const World& world) {
    const mjtNum* q = world.data()->mocap_quat;
    return Quat(q[0], q[1], q[2], q[3]);
  }
  static void StepUntil(World& world, double t_s) {
    while (ToSeconds(world.time()) < t_s - 1e-9) world.Step();
  }
};

TEST_F(ActorPoseTest, OrientationKeyframesAreSlerpedAndHeld) {
  auto world = MakeWorld(TurningTarget());
  ASSERT_TRUE(world);
  const int label = 2;
  EXPECT_NEAR(MocapQuat(*world).angularDistance(Quat::Identity()), 0.0, 1e-12);
  StepUntil(*world, 1.0);  // halfway to yaw 90: yaw 45 about world z
  EXPECT_NEAR(MocapQuat(*world).angularDistance(Rpy(0, 0, 45)), 0.0, 1e-9);
  EXPECT_NEAR(world->ObjectOrientation(label).angularDistance(Rpy(0, 0, 45)), 0.0, 1e-9);
  EXPECT_NEAR((world->ObjectPosition(label) - Vec3(25, 100, 50)).norm(), 0.0, 1e-9);
  StepUntil(*world, 2.0);
  EXPECT_NEAR(MocapQuat(*world).angularDistance(Rpy(0, 0, 90)), 0.0, 1e-9);
  StepUntil(*world, 3.0);
  const Quat q_mid = Rpy(0, 0, 90).slerp(0.5, Rpy(30, 10, 90));
  EXPECT_NEAR(MocapQuat(*world).angularDistance(q_mid), 0.0, 1e-9);
  // Halfway in angle between the keyframes.
  EXPECT_NEAR(q_mid.angularDistance(Rpy(0, 0, 90)), q_mid.angularDistance(Rpy(30, 10, 90)), 1e-9);
  StepUntil(*world, 5.0);
  const Quat q_end = Rpy(30, 10, 90);
  EXPECT_NEAR(MocapQuat(*world).angularDistance(q_end), 0.0, 1e-9);
  // The airframe turns with the body: nose along the body's +x.
  const mjModel* m = world->model();
  const int airframe = mj_name2id(m, mjOBJ_BODY, "target/airframe/base");
  ASSERT_GE(airframe, 0);
  const mjtNum* q = world->data()->xquat + 4 * airframe;
  EXPECT_NEAR(Quat(q[0], q[1], q[2], q[3]).angularDistance(q_end), 0.0, 1e-9);
  EXPECT_GT((q_end * Vec3::UnitX()).y(), 0.9);  // yaw 90: nose towards world +y
}

TEST_F(ActorPoseTest, SkinnedActorIsLabelledAndSized) {
  auto world = MakeWorld(TurningTarget());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const std::vector<int> geoms = GeomsPrefixed(m, "target/airframe/");
  ASSERT_FALSE(geoms.empty());
  EXPECT_NEAR(CompiledExtent(m, geoms).maxCoeff(), 30.0, 1e-3);
  std::vector<int> labelled = world->objects()[1].geom_ids;
  std::sort(labelled.begin(), labelled.end());
  EXPECT_EQ(labelled, geoms);  // no primitive geom
  EXPECT_EQ(mj_name2id(m, mjOBJ_GEOM, "target/geom"), -1);
  const int body = mj_name2id(m, mjOBJ_MATERIAL, "target/airframe/body");
  ASSERT_GE(body, 0);
  EXPECT_NEAR(m->mat_rgba[4 * body], 0.9, 1e-6);
  EXPECT_GE(mj_name2id(m, mjOBJ_NUMERIC, "ir:target/airframe/wing"), 0);
}

TEST_F(ActorPoseTest, ActorsWithoutKeyframesStayLevel) {
  WorldSpec spec = TurningTarget();
  spec.actors[0].rpy_deg.clear();
  spec.actors[0].airframe.reset();
  auto world = MakeWorld(spec);
  ASSERT_TRUE(world);
  StepUntil(*world, 3.0);
  EXPECT_EQ(MocapQuat(*world).coeffs(), Quat::Identity().coeffs());
}

TEST_F(ActorPoseTest, KeyframeCountMustMatchThePath) {
  WorldSpec spec = TurningTarget();
  spec.actors[0].rpy_deg.pop_back();
  const std::string message = World::Create(spec).status().message();
  EXPECT_NE(message.find("actor 'target': rpy_deg"), std::string::npos) << message;
}

class WorldCameraTest : public SimTest {
 protected:
  WorldSpec WithTower() const {
    WorldSpec spec = SpecWith(testing::kFlatWorld);
    spec.vehicles[0].cameras.push_back({"nose", Vec3(0.15, 0, 0), Vec3::Zero(), 60.0, 640, 480});
    spec.world_cameras.push_back({"tower", Vec3(5, -3, 40), Vec3(0, -90, 90), 50.0, 1920, 360});
    return spec;
  }
};

TEST_F(WorldCameraTest, CompilesInTheWorldBodyAndResolvesAsWorldSlashName) {
  auto world = MakeWorld(WithTower());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const int tower = world->CameraId("world", "tower");
  ASSERT_GE(tower, 0);
  EXPECT_EQ(m->cam_bodyid[tower], 0);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_CAMERA, tower), "world/tower");
  EXPECT_NEAR(m->cam_fovy[tower], 50.0, 1e-9);
  EXPECT_EQ(world->CameraId("world", "nose"), -1);
  ASSERT_EQ(world->world_cameras().size(), 1u);
  // The buffer covers the widest camera of either kind.
  EXPECT_EQ(m->vis.global.offwidth, 1920);
  EXPECT_EQ(m->vis.global.offheight, 480);
  // rpy (0, -90, 90): looks straight down, image up along world +y.
  const mjData* d = world->data();
  const mjtNum* R = d->cam_xmat + 9 * tower;  // row-major R_world_mjcam
  EXPECT_NEAR(
      (Vec3(d->cam_xpos[3 * tower], d->cam_xpos[3 * tower + 1], d->cam_xpos[3 * tower + 2]) -
       Vec3(5, -3, 40))
          .norm(),
      0.0, 1e-12);
  EXPECT_NEAR((Vec3(-R[2], -R[5], -R[8]) + Vec3::UnitZ()).norm(), 0.0, 1e-9);  // looks along -z
  EXPECT_NEAR((Vec3(R[1], R[4], R[7]) - Vec3::UnitY()).norm(), 0.0, 1e-9);     // image up
}

TEST_F(WorldCameraTest, NamesAreCheckedAndWorldIsReserved) {
  WorldSpec duplicate = WithTower();
  duplicate.world_cameras.push_back(duplicate.world_cameras[0]);
  EXPECT_NE(World::Create(duplicate).status().message().find("world camera 'tower': duplicate"),
            std::string::npos);
  WorldSpec reserved = WithTower();
  reserved.vehicles[0].name = "world";
  EXPECT_NE(World::Create(reserved).status().message().find("'world' is reserved"),
            std::string::npos);
  WorldSpec bad_size = WithTower();
  bad_size.world_cameras[0].width = 0;
  EXPECT_FALSE(World::Create(bad_size).ok());
}

}  // namespace
}  // namespace uavtb::sim
