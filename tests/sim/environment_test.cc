// Sun position by time of day, its colour by air mass, and the environment
// overrides on a compiled world (open_field.xml).
#include "uavtb/sim/environment.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <string>

#include "sim_test_util.h"
#include "uavtb/core/frames.h"

namespace uavtb::sim {
namespace {

using testing::SourcePath;

TEST(SunTest, NoonAtTheEquinoxStandsAtNinetyMinusTheLatitudeDueSouthOrNorth) {
  StatusOr<SunState> north = SunAtTimeOfDay(12, 45);
  ASSERT_TRUE(north.ok()) << north.status().message();
  EXPECT_NEAR(north->elevation_deg, 45, 1e-9);
  EXPECT_NEAR(north->azimuth_deg, 180, 1e-9);
  StatusOr<SunState> south = SunAtTimeOfDay(12, -30);
  ASSERT_TRUE(south.ok());
  EXPECT_NEAR(south->elevation_deg, 60, 1e-9);
  EXPECT_NEAR(std::fmod(south->azimuth_deg, 360), 0, 1e-9);
}

TEST(SunTest, MorningAndAfternoonAreMirrorImages) {
  // sin(el) = cos(45) cos(45) = 1/2 three hours from noon.
  StatusOr<SunState> am = SunAtTimeOfDay(9, 45), pm = SunAtTimeOfDay(15, 45);
  ASSERT_TRUE(am.ok() && pm.ok());
  EXPECT_NEAR(am->elevation_deg, 30, 1e-9);
  EXPECT_NEAR(pm->elevation_deg, 30, 1e-9);
  EXPECT_GT(am->azimuth_deg, 90);  // south-east
  EXPECT_LT(am->azimuth_deg, 180);
  EXPECT_NEAR(am->azimuth_deg + pm->azimuth_deg, 360, 1e-9);
}

TEST(SunTest, BelowTheHorizonAndOutOfRangeAreErrors) {
  EXPECT_FALSE(SunAtTimeOfDay(5, 45).ok());   // before sunrise
  EXPECT_FALSE(SunAtTimeOfDay(6, 45).ok());   // on the horizon at the equinox
  EXPECT_FALSE(SunAtTimeOfDay(25, 45).ok());
  EXPECT_FALSE(SunAtTimeOfDay(12, 90).ok());
  EXPECT_NE(SunAtTimeOfDay(5, 45).status().message().find("time_of_day_h"), std::string::npos);
}

TEST(SunTest, TheReferenceSunKeepsItsColourALowSunIsRedderAndDimmer) {
  const SunState same = SunAtElevation(60, 180, 60);
  EXPECT_NEAR((same.colour - Vec3::Ones()).norm(), 0, 1e-12);
  EXPECT_NEAR(same.sky, 1, 1e-12);
  const SunState low = SunAtElevation(8, 100, 60);
  EXPECT_LT(low.colour.x(), 1);
  EXPECT_GT(low.colour.x(), low.colour.y());  // red passes best
  EXPECT_GT(low.colour.y(), low.colour.z());
  EXPECT_LT(low.sky, 1);
  // Air mass at 8 deg is ~7 (Kasten & Young): blue exp(-0.291 (7.0 - 1.15)).
  EXPECT_NEAR(low.colour.z(), std::exp(-0.291 * (7.0 - 1.154)), 0.03);
}

TEST(EnvironmentOptionsTest, ValidateNamesTheKey) {
  EnvironmentOptions o;
  EXPECT_TRUE(o.Validate().ok());
  EXPECT_FALSE(o.changes_anything());
  o.time_of_day_h = 10;
  o.sun_elevation_deg = 30;
  EXPECT_EQ(o.Validate().message().rfind("time_of_day_h", 0), 0u);
  o = {};
  o.sun_azimuth_deg = 90;
  EXPECT_EQ(o.Validate().message().rfind("sun_azimuth_deg", 0), 0u);
  o = {};
  o.ambient = -1;
  EXPECT_EQ(o.Validate().message().rfind("ambient", 0), 0u);
  o = {};
  o.ground_tint = Vec3(1, 4, 1);
  EXPECT_EQ(o.Validate().message().rfind("ground_tint", 0), 0u);
}

class EnvironmentTest : public testing::SimTest {
 protected:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  using Model = std::unique_ptr<mjModel, ModelDeleter>;
  static Model Load(const std::filesystem::path& file) {
    char error[1000] = "";
    Model m(mj_loadXML(file.c_str(), nullptr, error, sizeof error));
    EXPECT_TRUE(m) << error;
    return m;
  }
  static int Id(const mjModel* m, mjtObj type, const char* name) {
    return mj_name2id(m, type, name);
  }
};

TEST_F(EnvironmentTest, TheSunShinesFromWhereItWasAsked) {
  Model m = Load(SourcePath("worlds/open_field.xml"));
  ASSERT_TRUE(m);
  const int sun = Id(m.get(), mjOBJ_LIGHT, "sun");
  ASSERT_GE(sun, 0);
  const float diffuse_before = m->light_diffuse[3 * sun];
  EnvironmentOptions o;
  o.sun_elevation_deg = 30;
  o.sun_azimuth_deg = 90;  // in the east: the light travels west and down
  o.sun_intensity = 0.5;
  ASSERT_TRUE(internal::ApplyEnvironment(o, m.get()).ok());
  const Vec3 dir(m->light_dir[3 * sun], m->light_dir[3 * sun + 1], m->light_dir[3 * sun + 2]);
  EXPECT_NEAR((dir - Vec3(-std::cos(DegToRad(30)), 0, -0.5)).norm(), 0, 1e-12);
  // Lower than the file's sun (about 64 deg): dimmer than half.
  EXPECT_LT(m->light_diffuse[3 * sun], 0.5f * diffuse_before);
}

TEST_F(EnvironmentTest, TheGroundWearsTheChosenMaterialAndTint) {
  Model m = Load(SourcePath("worlds/open_field.xml"));
  ASSERT_TRUE(m);
  const int ground = Id(m.get(), mjOBJ_GEOM, "ground");
  const int ploughed = Id(m.get(), mjOBJ_MATERIAL, "ploughed");
  ASSERT_GE(ground, 0);
  ASSERT_GE(ploughed, 0);
  const float green_before = m->mat_rgba[4 * ploughed + 1];
  EnvironmentOptions o;
  o.ground = "ploughed";
  o.ground_tint = Vec3(1, 0.5, 1);
  ASSERT_TRUE(internal::ApplyEnvironment(o, m.get()).ok());
  EXPECT_EQ(m->geom_matid[ground], ploughed);
  EXPECT_FLOAT_EQ(m->mat_rgba[4 * ploughed + 1], 0.5f * green_before);
}

TEST_F(EnvironmentTest, DefaultsChangeNothing) {
  Model a = Load(SourcePath("worlds/open_field.xml"));
  Model b = Load(SourcePath("worlds/open_field.xml"));
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(internal::ApplyEnvironment(EnvironmentOptions{}, b.get()).ok());
  for (int i = 0; i < 3 * a->nlight; ++i) {
    EXPECT_EQ(a->light_dir[i], b->light_dir[i]);
    EXPECT_EQ(a->light_diffuse[i], b->light_diffuse[i]);
  }
  for (int g = 0; g < a->ngeom; ++g) EXPECT_EQ(a->geom_matid[g], b->geom_matid[g]);
}

TEST_F(EnvironmentTest, WhatTheWorldLacksIsNamed) {
  EnvironmentOptions o;
  o.ground = "lava";
  Status s = CheckEnvironmentForWorld(o, SourcePath("worlds/open_field.xml"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("ground: the world has no material 'lava'"), std::string::npos)
      << s.message();
  const std::filesystem::path flat = WriteFile("flat.xml", testing::kFlatWorld);
  o = {};
  o.time_of_day_h = 10;
  s = CheckEnvironmentForWorld(o, flat);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("time_of_day_h: the world has no directional light"),
            std::string::npos)
      << s.message();
  o = {};
  o.ground_tint = Vec3(0.5, 0.5, 0.5);  // the flat world's ground has no material
  EXPECT_FALSE(CheckEnvironmentForWorld(o, flat).ok());
}

TEST_F(EnvironmentTest, WorldCreateAppliesTheEnvironmentAndTheMsaaOverride) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  spec.world_file = SourcePath("worlds/open_field.xml");
  std::unique_ptr<World> plain = MakeWorld(spec);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->model()->vis.quality.offsamples, 4);  // MuJoCo's default, the file's
  spec.msaa_samples = 0;
  spec.environment.ground = "meadow";
  std::unique_ptr<World> changed = MakeWorld(spec);
  ASSERT_TRUE(changed);
  EXPECT_EQ(changed->model()->vis.quality.offsamples, 0);
  const int ground = mj_name2id(changed->model(), mjOBJ_GEOM, "ground");
  EXPECT_EQ(changed->model()->geom_matid[ground],
            mj_name2id(changed->model(), mjOBJ_MATERIAL, "meadow"));
  spec.msaa_samples = 17;
  EXPECT_FALSE(World::Create(spec).ok());
  spec.msaa_samples.reset();
  spec.environment.ground = "lava";
  StatusOr<std::unique_ptr<World>> bad = World::Create(spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message().rfind("environment: ground: ", 0), 0u) << bad.status().message();
}

}  // namespace
}  // namespace uavtb::sim
