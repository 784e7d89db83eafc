// The shipped worlds/ files: open_field compiles alone, keeps orange for the
// leader, spreads structures out; the quadrotor template compiles to the
// nominal QuadrotorParams.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "sim_test_util.h"
#include "support/mujoco.h"

namespace uavtb::sim {
namespace {

using testing::SimTest;
using testing::SourcePath;

using uavtb::testing::ModelPtr;

ModelPtr LoadOpenField() {
  char error[1024] = "";
  ModelPtr m(mj_loadXML(SourcePath("worlds/open_field.xml").c_str(), nullptr, error, sizeof error));
  EXPECT_TRUE(m) << error;
  EXPECT_STREQ(error, "") << "compiler warning";
  return m;
}

// OpenCV's 8-bit HSV: H in [0, 180), S in [0, 255].
bool IsSaturatedOrange(double r, double g, double b) {
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi <= 0.0 || hi == lo) return false;
  double h_deg = 0.0;
  if (hi == r) {
    h_deg = 60.0 * (g - b) / (hi - lo);
  } else if (hi == g) {
    h_deg = 60.0 * (2.0 + (b - r) / (hi - lo));
  } else {
    h_deg = 60.0 * (4.0 + (r - g) / (hi - lo));
  }
  if (h_deg < 0.0) h_deg += 360.0;
  const double h_cv = h_deg / 2.0, s_cv = 255.0 * (hi - lo) / hi;
  return h_cv >= 5.0 && h_cv <= 22.0 && s_cv > 150.0;
}

TEST(OrangeRuleTest, DetectsTheLeaderLivery) {
  EXPECT_TRUE(IsSaturatedOrange(1.0, 0.35, 0.0));  // VehicleSpec's default livery
  EXPECT_FALSE(IsSaturatedOrange(0.43, 0.36, 0.29));
  EXPECT_FALSE(IsSaturatedOrange(0.46, 0.12, 0.11));
}

TEST_F(SimTest, OpenFieldCompilesAloneWithSensibleDepthRange) {
  ModelPtr m = LoadOpenField();
  ASSERT_TRUE(m);
  const double extent = m->stat.extent;
  EXPECT_NEAR(m->vis.map.znear * extent, 0.1, 0.05);
  EXPECT_GE(m->vis.map.zfar * extent, 1000.0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_DOUBLE_EQ(m->opt.density, 0.0);  // drag is sim::World's own
  EXPECT_DOUBLE_EQ(m->opt.viscosity, 0.0);
  EXPECT_GE(m->nlight, 1);
  EXPECT_GE(m->ntex, 2);  // skybox + ground at least
}

TEST_F(SimTest, OpenFieldHasNoSaturatedOrange) {
  ModelPtr m = LoadOpenField();
  ASSERT_TRUE(m);
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    const float* rgba = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
    EXPECT_FALSE(IsSaturatedOrange(rgba[0], rgba[1], rgba[2]))
        << mj_id2name(m.get(), mjOBJ_GEOM, g);
  }
  // Every texel, modulated by each material that uses the texture (the
  // skybox has none: plain texels).
  for (int t = 0; t < m->ntex; ++t) {
    std::vector<const float*> tints;
    for (int mat = 0; mat < m->nmat; ++mat) {
      if (m->mat_texid[mat] == t) tints.push_back(m->mat_rgba + 4 * mat);
    }
    static const float kWhite[4] = {1, 1, 1, 1};
    if (tints.empty()) tints.push_back(kWhite);
    const unsigned char* rgb = m->tex_rgb + m->tex_adr[t];
    const int texels = m->tex_width[t] * m->tex_height[t];
    int orange = 0;
    for (const float* tint : tints) {
      for (int i = 0; i < texels; ++i) {
        orange += IsSaturatedOrange(rgb[3 * i] * tint[0], rgb[3 * i + 1] * tint[1],
                                    rgb[3 * i + 2] * tint[2]);
      }
    }
    EXPECT_EQ(orange, 0) << "texture " << t;
  }
}

TEST_F(SimTest, OpenFieldStructuresSpreadOverTheField) {
  ModelPtr m = LoadOpenField();
  ASSERT_TRUE(m);
  mjData* d = mj_makeData(m.get());
  mj_forward(m.get(), d);
  int solid_geoms = 0, quadrants[4] = {0, 0, 0, 0};
  double max_range = 0.0, max_top = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) continue;
    const mjtNum* p = d->geom_xpos + 3 * g;
    const double range = std::hypot(p[0], p[1]);
    if (range > 450.0) continue;  // roads run to the edge
    if (m->geom_size[3 * g + 2] < 0.5 && m->geom_type[g] == mjGEOM_BOX) continue;  // slabs
    ++solid_geoms;
    max_range = std::max(max_range, range);
    max_top = std::max(max_top, p[2] + m->geom_rbound[g]);
    EXPECT_GT(range, 25.0) << "the landing area around the origin stays clear";
    quadrants[(p[0] >= 0 ? 0 : 1) + (p[1] >= 0 ? 0 : 2)]++;
  }
  mj_deleteData(d);
  EXPECT_GE(solid_geoms, 25);
  EXPECT_GT(max_range, 300.0);
  EXPECT_LT(max_top, 30.0) << "flight at 30 m must clear every structure";
  for (int q : quadrants) EXPECT_GE(q, 3);
}

TEST_F(SimTest, QuadrotorTemplateCompilesToTheNominalParams) {
  auto world = MakeWorld(SpecWith(testing::kFlatWorld));
  ASSERT_TRUE(world);
  const mjModel* m = world->model();
  const QuadrotorParams p;
  const int body = world->objects()[0].body_id;
  EXPECT_NEAR(m->body_subtreemass[body], p.mass_kg, 1e-9);
  EXPECT_NEAR(m->body_inertia[3 * body + 0], p.ixx, 1e-9);
  EXPECT_NEAR(m->body_inertia[3 * body + 1], p.iyy, 1e-9);
  EXPECT_NEAR(m->body_inertia[3 * body + 2], p.izz, 1e-9);
  ASSERT_EQ(m->nu, 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(m->actuator_dyntype[i], mjDYN_FILTER);
    EXPECT_NEAR(m->actuator_dynprm[mjNDYN * i], p.motor_tau_s, 1e-12);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * i + 1], p.thrust_max_n, 1e-12);
    EXPECT_NEAR(m->actuator_gear[6 * i + 2], 1.0, 1e-12);
    EXPECT_NEAR(m->actuator_gear[6 * i + 5], kRotorYawSign[i] * p.yaw_moment_coeff_m, 1e-12);
    const int site = m->actuator_trnid[2 * i];
    const Vec3 r = RotorPositionBody(p, i);
    EXPECT_NEAR(m->site_pos[3 * site + 0], r.x(), 1e-9);
    EXPECT_NEAR(m->site_pos[3 * site + 1], r.y(), 1e-9);
  }
}

// The landing area loads alone with the same depth range, and nothing the
// layout or the crowd draws is the leader's orange.
TEST_F(SimTest, LandingAreaLoadsAloneAndItsSeededActorsAreNotOrange) {
  char error[1024] = "";
  ModelPtr m(
      mj_loadXML(SourcePath("worlds/landing_area.xml").c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(m) << error;
  EXPECT_STREQ(error, "");
  EXPECT_NEAR(m->vis.map.znear * m->stat.extent, 0.1, 0.05);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<ActorSpec> actors = LandingAreaActors(LandingAreaOptions(), 10, seed);
    const std::vector<ActorSpec> crowd = CrowdActors(CrowdOptions(), 10, actors, seed);
    actors.insert(actors.end(), crowd.begin(), crowd.end());
    for (const ActorSpec& a : actors) {
      EXPECT_FALSE(IsSaturatedOrange(a.rgb.x(), a.rgb.y(), a.rgb.z())) << a.name;
    }
  }
}

TEST_F(SimTest, OpenFieldWithVehiclesComposesAndSteps) {
  WorldSpec spec;
  spec.world_file = SourcePath("worlds/open_field.xml");
  spec.vehicle_template = SourcePath("worlds/quadrotor.xml");
  for (const char* name : {"leader", "follower"}) {
    VehicleSpec v;
    v.name = name;
    v.cameras.push_back({"nose", Vec3(0.15, 0, 0), Vec3(0, -10, 0), 60.0, 320, 240});
    spec.vehicles.push_back(v);
  }
  spec.vehicles[1].start_pos = Vec3(-8, 0, 30);
  auto world = MakeWorld(spec);
  ASSERT_TRUE(world);
  for (int i = 0; i < 50; ++i) world->Step();
  EXPECT_EQ(world->time(), 50 * world->timestep());
}

}  // namespace
}  // namespace uavtb::sim
