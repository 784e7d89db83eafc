// Scenario composition: prefixes, cameras, buffer size, actors, and errors
// that name the file at fault.
#include <mujoco/mujoco.h>

#include "sim_test_util.h"
#include "uavtb/core/frames.h"
#include "uavtb/sim/mjcf_composer.h"

namespace uavtb::sim {
namespace {

using testing::SimTest;
using testing::SourcePath;

class ComposerTest : public SimTest {
 protected:
  // Leader (no camera) and follower (nose + belly cameras) over a flat world,
  // plus one walking actor.
  WorldSpec LeaderFollowerSpec() const {
    WorldSpec spec;
    spec.world_file = WriteFile("world.xml", testing::kFlatWorld);
    spec.vehicle_template = SourcePath("worlds/quadrotor.xml");
    VehicleSpec leader;
    leader.name = "leader";
    leader.start_pos = Vec3(10, 0, 30);
    VehicleSpec follower;
    follower.name = "follower";
    follower.livery_rgb = Vec3(0.1, 0.3, 0.8);
    follower.start_yaw_rad = DegToRad(90);
    follower.cameras.push_back({"nose", Vec3(0.15, 0, 0), Vec3::Zero(), 60.0, 640, 480});
    follower.cameras.push_back({"belly", Vec3(0, 0, -0.07), Vec3(0, -90, 0), 90.0, 1280, 400});
    spec.vehicles = {leader, follower};
    ActorSpec walker;
    walker.name = "walker";
    walker.shape = "capsule";
    walker.size = Vec3(0.25, 0.6, 0);
    walker.times_s = {0.0, 2.0, 4.0};
    walker.positions = {Vec3(0, 0, 0.85), Vec3(4, 0, 0.85), Vec3(4, 6, 0.85)};
    spec.actors = {walker};
    return spec;
  }
};

int CountPrefixed(const mjModel* m, mjtObj type, int n, const std::string& prefix) {
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (name != nullptr && std::string(name).rfind(prefix, 0) == 0) ++count;
  }
  return count;
}

TEST_F(ComposerTest, TwoVehiclesCoexistWithPrefixedNames) {
  auto world = MakeWorld(LeaderFollowerSpec());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  for (const std::string v : {"leader", "follower"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, (v + "/base").c_str()), 0) << v;
    EXPECT_GE(mj_name2id(m, mjOBJ_JOINT, (v + "/root").c_str()), 0) << v;
    EXPECT_EQ(CountPrefixed(m, mjOBJ_ACTUATOR, m->nu, v + "/"), 4) << v;
    EXPECT_EQ(CountPrefixed(m, mjOBJ_SITE, m->nsite, v + "/"), 4) << v;
    EXPECT_GE(mj_name2id(m, mjOBJ_MATERIAL, (v + "/livery").c_str()), 0) << v;
  }
  EXPECT_EQ(m->nu, 8);
  EXPECT_EQ(world->num_vehicles(), 2);
  EXPECT_EQ(world->VehicleIndex("follower"), 1);
  EXPECT_EQ(world->VehicleIndex("nobody"), -1);
  EXPECT_NEAR(world->TrueState(0).p_world.x(), 10.0, 1e-9);
  EXPECT_NEAR(YawOf(world->TrueState(1).q_world_body), DegToRad(90), 1e-9);
}

TEST_F(ComposerTest, ObjectsAreLabelledVehiclesFirstWithAllTheirGeoms) {
  auto world = MakeWorld(LeaderFollowerSpec());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const auto& objects = world->objects();
  ASSERT_EQ(objects.size(), 3u);
  const char* names[] = {"leader", "follower", "walker"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(objects[i].label_id, i + 1);
    EXPECT_EQ(objects[i].name, names[i]);
    EXPECT_EQ(objects[i].kind, i < 2 ? "vehicle" : "actor");
    EXPECT_EQ(static_cast<int>(objects[i].geom_ids.size()),
              CountPrefixed(m, mjOBJ_GEOM, m->ngeom, std::string(names[i]) + "/"));
    EXPECT_TRUE(world->visible(i + 1));
  }
  EXPECT_GT(objects[0].geom_ids.size(), 10u);
  world->SetVisible(1, false);
  EXPECT_FALSE(world->visible(1));
  EXPECT_TRUE(world->visible(2));
  EXPECT_FALSE(world->visible(99));
}

TEST_F(ComposerTest, CameraPerMountWithFovyAndLargestOffscreenBuffer) {
  auto world = MakeWorld(LeaderFollowerSpec());
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const int nose = world->CameraId("follower", "nose");
  const int belly = world->CameraId("follower", "belly");
  ASSERT_GE(nose, 0);
  ASSERT_GE(belly, 0);
  EXPECT_EQ(world->CameraId("leader", "nose"), -1);
  EXPECT_NEAR(m->cam_fovy[nose], 60.0, 1e-9);
  EXPECT_NEAR(m->cam_fovy[belly], 90.0, 1e-9);
  EXPECT_EQ(m->cam_bodyid[nose], mj_name2id(m, mjOBJ_BODY, "follower/base"));
  // Largest width and largest height over all cameras.
  EXPECT_EQ(m->vis.global.offwidth, 1280);
  EXPECT_EQ(m->vis.global.offheight, 480);
}

TEST_F(ComposerTest, OffscreenBufferIsAtLeast64WithoutCameras) {
  auto world = MakeWorld(SpecWith(testing::kFlatWorld));
  ASSERT_TRUE(world);
  EXPECT_EQ(world->model()->vis.global.offwidth, 64);
  EXPECT_EQ(world->model()->vis.global.offheight, 64);
}

// Camera axes in the world after composition: the nose camera of a vehicle
// yawed 90 degrees looks along world +y, the belly camera straight down.
TEST_F(ComposerTest, CompiledCamerasLookWhereTheMountsSay) {
  auto world = MakeWorld(LeaderFollowerSpec());
  ASSERT_TRUE(world);
  const mjData* d = world->data();
  auto axis = [&](int cam, int col) {  // column of cam_xmat (row-major)
    const mjtNum* R = d->cam_xmat + 9 * cam;
    return Vec3(R[col], R[3 + col], R[6 + col]);
  };
  const int nose = world->CameraId("follower", "nose");
  const int belly = world->CameraId("follower", "belly");
  EXPECT_NEAR((-axis(nose, 2) - Vec3::UnitY()).norm(), 0.0, 1e-6);  // looks along -z
  EXPECT_NEAR((axis(nose, 1) - Vec3::UnitZ()).norm(), 0.0, 1e-6);   // image up
  EXPECT_NEAR((-axis(belly, 2) + Vec3::UnitZ()).norm(), 0.0, 1e-6);
  // Belly image up is the body's forward axis, world +y for this vehicle.
  EXPECT_NEAR((axis(belly, 1) - Vec3::UnitY()).norm(), 0.0, 1e-6);
}

TEST(CameraMountTest, RotationConventions) {
  auto optical_axis = [](const Vec3& rpy) -> Vec3 { return CameraMountRotation(rpy).col(0); };
  EXPECT_NEAR((optical_axis(Vec3(0, 0, 90)) - Vec3::UnitY()).norm(), 0.0, 1e-12);  // yaw left
  EXPECT_GT(optical_axis(Vec3(0, 20, 0)).z(), 0.3);                                // pitch up
  EXPECT_NEAR((optical_axis(Vec3(0, -90, 0)) + Vec3::UnitZ()).norm(), 0.0, 1e-12);
  // Roll keeps the optical axis and banks the image up vector to the right.
  const Mat3 R = CameraMountRotation(Vec3(30, 0, 0));
  EXPECT_NEAR((R.col(0) - Vec3::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_LT(R(1, 2), -0.4);  // y component of the image up axis
  // Yaw is applied before pitch: yaw 90 then pitch up raises the left-looking axis.
  const Vec3 a = optical_axis(Vec3(0, 30, 90));
  EXPECT_NEAR(a.x(), 0.0, 1e-12);
  EXPECT_GT(a.y(), 0.8);
  EXPECT_GT(a.z(), 0.4);
  // The MuJoCo camera quaternion encodes xyaxes="0 -1 0 0 0 1" at zero rpy.
  const Quat q_body_cam = CameraQuatInBody(Vec3::Zero());
  EXPECT_NEAR((q_body_cam * Vec3::UnitX() + Vec3::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((q_body_cam * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

TEST_F(ComposerTest, MocapActorMovesAlongItsPathAndHoldsTheEnd) {
  auto world = MakeWorld(LeaderFollowerSpec());
  ASSERT_TRUE(world);
  const int walker = 3;
  EXPECT_NEAR((world->ObjectPosition(walker) - Vec3(0, 0, 0.85)).norm(), 0.0, 1e-9);
  auto step_until = [&](double t_s) {
    while (ToSeconds(world->time()) < t_s - 1e-9) world->Step();
  };
  step_until(1.0);
  EXPECT_NEAR((world->ObjectPosition(walker) - Vec3(2, 0, 0.85)).norm(), 0.0, 1e-6);
  step_until(3.0);
  EXPECT_NEAR((world->ObjectPosition(walker) - Vec3(4, 3, 0.85)).norm(), 0.0, 1e-6);
  step_until(5.0);
  EXPECT_NEAR((world->ObjectPosition(walker) - Vec3(4, 6, 0.85)).norm(), 0.0, 1e-6);
  // The geom follows too (what the renderer draws).
  const int geom = world->objects()[2].geom_ids[0];
  EXPECT_NEAR(world->data()->geom_xpos[3 * geom + 1], 6.0, 1e-6);
}

TEST_F(ComposerTest, MissingWorldFileIsNamed) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.world_file = dir_ / "no_such_world.xml";
  const auto world = World::Create(spec);
  ASSERT_FALSE(world.ok());
  EXPECT_NE(world.status().message().find("no_such_world.xml"), std::string::npos);
  EXPECT_NE(world.status().message().find("not found"), std::string::npos);
}

TEST_F(ComposerTest, MissingTemplateIsNamed) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.vehicle_template = dir_ / "no_such_vehicle.xml";
  const auto world = World::Create(spec);
  ASSERT_FALSE(world.ok());
  EXPECT_NE(world.status().message().find("no_such_vehicle.xml"), std::string::npos);
}

TEST_F(ComposerTest, BrokenWorldErrorNamesFileAndLine) {
  const WorldSpec spec = SpecWith(R"(<mujoco model="broken">
  <worldbody>
    <geom type="plane" size="10 10 1"/>
    <geom type="sphere" size="1" nonsense="2"/>
  </worldbody>
</mujoco>
)");
  const auto world = World::Create(spec);
  ASSERT_FALSE(world.ok());
  const std::string& msg = world.status().message();
  EXPECT_EQ(msg.rfind(spec.world_file.string() + ":4: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("nonsense"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
}

TEST_F(ComposerTest, BrokenTemplateErrorNamesTemplateAndQuotesTheLine) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.vehicle_template = WriteFile("bad_vehicle.xml", R"(<mujoco><worldbody>
    <body name="{{name}}/base" pos="{{pos}}"><freejoint/><geom size="0.1" material="nope"/></body>
  </worldbody></mujoco>)");
  const auto world = World::Create(spec);
  ASSERT_FALSE(world.ok());
  const std::string& msg = world.status().message();
  EXPECT_NE(msg.find("bad_vehicle.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("material=\"nope\""), std::string::npos) << msg;
}

TEST_F(ComposerTest, UnknownTemplatePlaceholderNamesTemplate) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.vehicle_template = WriteFile("bad_vehicle.xml", R"(<mujoco><worldbody>
    <body name="{{name}}/base" pos="{{pos}}"><freejoint/><geom size="{{wingspan}}"/></body>
  </worldbody></mujoco>)");
  const auto world = World::Create(spec);
  ASSERT_FALSE(world.ok());
  EXPECT_NE(world.status().message().find("bad_vehicle.xml"), std::string::npos);
  EXPECT_NE(world.status().message().find("{{wingspan}}"), std::string::npos);
}

TEST_F(ComposerTest, InvalidSpecsAreRejectedWithTheReason) {
  WorldSpec dup = LeaderFollowerSpec();
  dup.actors[0].name = "leader";
  EXPECT_NE(World::Create(dup).status().message().find("duplicate"), std::string::npos);
  WorldSpec times = LeaderFollowerSpec();
  times.actors[0].times_s = {0.0, 2.0, 2.0};
  EXPECT_NE(World::Create(times).status().message().find("increasing"), std::string::npos);
  WorldSpec name = LeaderFollowerSpec();
  name.vehicles[0].name = "a/b";
  EXPECT_FALSE(World::Create(name).ok());
  WorldSpec cams = LeaderFollowerSpec();
  cams.vehicles[1].cameras[1].name = "nose";
  EXPECT_NE(World::Create(cams).status().message().find("duplicate"), std::string::npos);
}

TEST(MjcfComposerTest, InnerContentSkipsPrologueAndRejectsOtherRoots) {
  const auto inner = internal::MujocoInnerContent(
      "<?xml version=\"1.0\"?>\n<!-- a <mujoco> in a comment -->\n<mujoco model=\"m\">"
      "<worldbody/></mujoco>\n",
      "w.xml");
  ASSERT_TRUE(inner.ok());
  EXPECT_EQ(inner.value(), "<worldbody/>");
  const auto other = internal::MujocoInnerContent("<robot/>", "w.xml");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("w.xml"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::sim
