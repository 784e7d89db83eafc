// Procedural airframes: every catalogue class validates, compiles with MuJoCo
// without a warning, measures what its parameters say, keeps its names under
// its prefix, and differs from every other class in silhouette; bad
// parameters are rejected naming the key; the studio world loads alone.
#include "uavtb/sim/airframes.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim_test_util.h"
#include "support/mujoco.h"

namespace uavtb::sim {
namespace {

using testing::SourcePath;

using uavtb::testing::DataPtr;
using uavtb::testing::LoadModelFromString;
using uavtb::testing::ModelPtr;
// Fails a test on any warning MuJoCo sends to mju_user_warning.
using AirframeTest = uavtb::testing::MujocoTest;

// The minimal model of one airframe: its materials, the body on mocap, its IR
// temperatures.
std::string AirframeModelXml(const AirframeParams& p, const std::string& prefix) {
  return "<mujoco model=\"airframe\">\n" + AirframeAssetsMjcf(prefix) + "<worldbody>\n" +
         AirframeBodyMjcf(p, prefix, "mocap=\"true\"") + "</worldbody>\n" +
         AirframeCustomMjcf(p, prefix) + "</mujoco>\n";
}

struct Compiled {
  ModelPtr model;
  DataPtr data;
};

Compiled Compile(const std::string& xml) {
  std::string error;
  Compiled c;
  c.model = LoadModelFromString(xml, &error);
  EXPECT_TRUE(c.model) << error;
  EXPECT_EQ(error, "") << "compiler warning";
  if (!c.model) return c;
  c.data.reset(mj_makeData(c.model.get()));
  mj_forward(c.model.get(), c.data.get());
  return c;
}

// Bounding box of every geom, from the compiled model's own sizes and poses.
struct Box3 {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 size() const { return hi - lo; }
  Vec3 centre() const { return 0.5 * (lo + hi); }
};

Box3 GeomBounds(const mjModel* m, const mjData* d) {
  Box3 box;
  for (int g = 0; g < m->ngeom; ++g) {
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    const Vec3 pos(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const mjtNum* s = m->geom_size + 3 * g;
    Vec3 half;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        half = R.cwiseAbs() * Vec3(s[0], s[1], s[2]);
        break;
      case mjGEOM_ELLIPSOID:
        half = (R * Vec3(s[0], s[1], s[2]).asDiagonal()).rowwise().norm();
        break;
      case mjGEOM_SPHERE:
        half = Vec3::Constant(s[0]);
        break;
      case mjGEOM_CAPSULE:
        half = R.col(2).cwiseAbs() * s[1] + Vec3::Constant(s[0]);
        break;
      case mjGEOM_CYLINDER:
        for (int i = 0; i < 3; ++i) {
          const double a = R(i, 2);
          half[i] = std::abs(a) * s[1] + s[0] * std::sqrt(std::max(0.0, 1.0 - a * a));
        }
        break;
      default:
        ADD_FAILURE() << "unexpected geom type " << m->geom_type[g];
        half.setZero();
    }
    box.lo = box.lo.cwiseMin(pos - half);
    box.hi = box.hi.cwiseMax(pos + half);
  }
  return box;
}

// Coarse binary silhouettes seen along -z (top: x-y), +y (side: x-z) and -x
// (front: y-z), each cast with mj_ray on an n x n grid over a square that
// holds the view's two extents at the same scale, so the silhouette keeps the
// aspect ratio but not the size (as moment invariants see it).
constexpr int kGrid = 48;
using Silhouette = std::vector<bool>;

std::array<Silhouette, 3> Silhouettes(const mjModel* m, const mjData* d, const Box3& box) {
  static const std::array<std::array<int, 3>, 3> kAxes = {{{0, 1, 2}, {0, 2, 1}, {1, 2, 0}}};
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 1, 1, 1};
  std::array<Silhouette, 3> views;
  for (int v = 0; v < 3; ++v) {
    const auto [u_axis, w_axis, depth_axis] = kAxes[v];
    const Vec3 size = box.size(), c = box.centre();
    const double side = 1.02 * std::max(size[u_axis], size[w_axis]);
    views[v].assign(kGrid * kGrid, false);
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        mjtNum pnt[3], dir[3] = {0, 0, 0};
        pnt[u_axis] = c[u_axis] + side * ((i + 0.5) / kGrid - 0.5);
        pnt[w_axis] = c[w_axis] + side * ((j + 0.5) / kGrid - 0.5);
        pnt[depth_axis] = box.hi[depth_axis] + 1.0;
        dir[depth_axis] = -1.0;
        int geom = -1;
        views[v][i * kGrid + j] = mj_ray(m, d, pnt, dir, groups, 1, -1, &geom) >= 0.0;
      }
    }
  }
  return views;
}

// 1 - intersection over union of two silhouettes, averaged over the views.
double SilhouetteDistance(const std::array<Silhouette, 3>& a, const std::array<Silhouette, 3>& b) {
  double sum = 0.0;
  for (int v = 0; v < 3; ++v) {
    int both = 0, either = 0;
    for (size_t k = 0; k < a[v].size(); ++k) {
      both += a[v][k] && b[v][k];
      either += a[v][k] || b[v][k];
    }
    sum += either == 0 ? 0.0 : 1.0 - static_cast<double>(both) / either;
  }
  return sum / 3.0;
}

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

TEST(AirframeCatalogueTest, HasAtLeast35UniquelyNamedValidClasses) {
  const auto& catalogue = AirframeCatalogue();
  EXPECT_GE(catalogue.size(), 35u);
  std::set<std::string> names;
  std::set<AirframeFamily> families;
  for (const AirframeClass& c : catalogue) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    EXPECT_EQ(c.params.name, c.name);
    EXPECT_FALSE(c.description.empty()) << c.name;
    const Status s = c.params.Validate();
    EXPECT_TRUE(s.ok()) << s.message();
    EXPECT_EQ(FindAirframe(c.name), &c);
    families.insert(c.params.family);
  }
  EXPECT_GE(families.size(), 15u) << "families";
  EXPECT_EQ(FindAirframe("no_such_airframe"), nullptr);
  for (const char* name : {"quad_x_450", "hexa_550", "cessna_like", "delta_small", "airliner_twin",
                           "heli_light_2blade"}) {
    EXPECT_NE(FindAirframe(name), nullptr) << name;
  }
}

TEST_F(AirframeTest, EveryClassCompilesWithPrefixedNamesAndItsNominalSize) {
  for (const AirframeClass& c : AirframeCatalogue()) {
    SCOPED_TRACE(c.name);
    const std::string prefix = "obj_" + c.name;
    Compiled model = Compile(AirframeModelXml(c.params, prefix));
    const mjModel* m = model.model.get();
    if (!m) continue;
    EXPECT_GE(m->ngeom, 3);
    EXPECT_EQ(m->nbody, 2);  // world + the airframe
    EXPECT_EQ(m->njnt, 0);
    EXPECT_EQ(m->nmat, 4);
    for (int g = 0; g < m->ngeom; ++g) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      ASSERT_NE(name, nullptr) << "geom " << g << " has no name";
      EXPECT_TRUE(StartsWith(name, prefix + "/")) << name;
      EXPECT_EQ(m->geom_contype[g], 0) << name;
      EXPECT_EQ(m->geom_conaffinity[g], 0) << name;
      EXPECT_GE(m->geom_matid[g], 0) << name;
    }
    for (mjtObj type : {mjOBJ_MATERIAL, mjOBJ_NUMERIC}) {
      const int n = type == mjOBJ_MATERIAL ? m->nmat : m->nnumeric;
      for (int i = 0; i < n; ++i) {
        const std::string name = mj_id2name(m, type, i);
        EXPECT_TRUE(StartsWith(name, (type == mjOBJ_NUMERIC ? "ir:" : "") + prefix + "/")) << name;
      }
    }
    EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, 1), (prefix + "/base").c_str());

    const Box3 box = GeomBounds(m, model.data.get());
    const AirframeSize nominal = AirframeNominalSize(c.params);
    EXPECT_NEAR(box.size().x(), nominal.length_m, 0.1 * nominal.length_m) << "length";
    EXPECT_NEAR(box.size().y(), nominal.span_m, 0.1 * nominal.span_m) << "span";
    EXPECT_GT(box.size().z(), 0.0);
    EXPECT_LT(box.centre().norm(), 1e-3 * box.size().maxCoeff()) << "origin off centre";
    EXPECT_LT(std::abs(box.lo.y() + box.hi.y()), 1e-6 * box.size().y()) << "not mirror-symmetric";
  }
}

TEST_F(AirframeTest, InfraredNumericsNameTheMaterialsAndEnginesRunHottest) {
  for (const AirframeClass& c : AirframeCatalogue()) {
    SCOPED_TRACE(c.name);
    Compiled model = Compile(AirframeModelXml(c.params, "a"));
    const mjModel* m = model.model.get();
    if (!m) continue;
    ASSERT_EQ(m->nnumeric, 4);
    for (int i = 0; i < m->nnumeric; ++i) {
      const std::string name = mj_id2name(m, mjOBJ_NUMERIC, i);
      ASSERT_TRUE(StartsWith(name, "ir:"));
      EXPECT_GE(mj_name2id(m, mjOBJ_MATERIAL, name.substr(3).c_str()), 0) << name;
      ASSERT_EQ(m->numeric_size[i], 1);
      EXPECT_GT(m->numeric_data[m->numeric_adr[i]], 200.0) << name;
    }
    const AirframeThermal& t = c.params.thermal;
    if (c.params.engine_count > 0 || c.params.rotor_count > 0) {
      EXPECT_GE(t.engine_k, 330.0);
      EXPECT_GT(t.engine_k, std::max({t.body_k, t.wing_k, t.rotor_k}));
    }
  }
}

TEST_F(AirframeTest, TwoPrefixesCoexistAndAFreeBodyTakesChildren) {
  const AirframeParams& cessna = FindAirframe("cessna_like")->params;
  const AirframeParams& quad = FindAirframe("quad_x_450")->params;
  const std::string xml =
      "<mujoco>\n" + AirframeAssetsMjcf("leader") + AirframeAssetsMjcf("target") + "<worldbody>\n" +
      AirframeBodyMjcf(cessna, "leader", "mocap=\"true\" pos=\"0 0 30\"") +
      AirframeBodyMjcf(
          quad, "target", "pos=\"10 0 30\"",
          "<freejoint name=\"target/root\"/>"
          "<inertial pos=\"0 0 0\" mass=\"1.3\" diaginertia=\"0.0125 0.0125 0.022\"/>") +
      "</worldbody>\n" + AirframeCustomMjcf(cessna, "leader") + AirframeCustomMjcf(quad, "target") +
      "</mujoco>\n";
  Compiled model = Compile(xml);
  const mjModel* m = model.model.get();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nmocap, 1);
  EXPECT_EQ(m->nq, 7);
  EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, "target/base")], 1.3, 1e-9);
  EXPECT_NEAR(model.data->xpos[3 * mj_name2id(m, mjOBJ_BODY, "leader/base") + 2], 30.0, 1e-9);
}

TEST_F(AirframeTest, ClassesArePairwiseDistinctInSilhouette) {
  const auto& catalogue = AirframeCatalogue();
  std::vector<std::array<Silhouette, 3>> silhouettes;
  for (const AirframeClass& c : catalogue) {
    Compiled model = Compile(AirframeModelXml(c.params, "a"));
    ASSERT_TRUE(model.model) << c.name;
    const Box3 box = GeomBounds(model.model.get(), model.data.get());
    silhouettes.push_back(Silhouettes(model.model.get(), model.data.get(), box));
  }
  double closest = 1.0;
  std::string closest_pair;
  for (size_t i = 0; i < catalogue.size(); ++i) {
    for (size_t j = i + 1; j < catalogue.size(); ++j) {
      const double d = SilhouetteDistance(silhouettes[i], silhouettes[j]);
      if (d < closest) {
        closest = d;
        closest_pair = catalogue[i].name + " / " + catalogue[j].name;
      }
    }
  }
  // The closest pairs are same-type aircraft (two canard-less and canard
  // deltas, two T-tail rear-engine jets): about 0.27 and 0.29.
  EXPECT_GT(closest, 0.25) << closest_pair;
}

// A valid base with one field changed must fail with a message that names
// the airframe and the key.
struct BadCase {
  const char* base;
  std::function<void(AirframeParams&)> change;
  const char* message;  // expected substring after "airframe bad: "
};

TEST(AirframeParamsTest, RejectsBadParametersNamingTheKey) {
  const std::vector<BadCase> cases = {
      {"cessna_like", [](AirframeParams& p) { p.span_m = 0; }, "span_m must be > 0, got 0"},
      {"cessna_like", [](AirframeParams& p) { p.sweep_deg = std::nan(""); },
       "sweep_deg must be finite, got nan"},
      {"cessna_like", [](AirframeParams& p) { p.fuselage_radius_m = 5; },
       "fuselage_radius_m must be < fuselage_length_m / 2 (4.15), got 5"},
      {"cessna_like", [](AirframeParams& p) { p.sweep_deg = 80; },
       "sweep_deg must be in [-45, 70], got 80"},
      {"cessna_like", [](AirframeParams& p) { p.gear = LandingGear::kSkids; },
       "gear must be none or floats, got skids"},
      {"cessna_like", [](AirframeParams& p) { p.blade_count = 1; },
       "blade_count must be 0 (a disc) or in [2, 8], got 1"},
      {"cessna_like", [](AirframeParams& p) { p.nose_length_m = 4; },
       "nose_length_m must be in [0, 3.32], got 4"},
      {"cessna_like", [](AirframeParams& p) { p.thermal.engine_k = -1; },
       "thermal.engine_k must be a finite temperature > 0 K, got -1"},
      {"quad_x_450", [](AirframeParams& p) { p.rotor_count = 6; },
       "rotor_count must be 4 for a quadrotor, got 6"},
      {"quad_x_450", [](AirframeParams& p) { p.arm_length_m = -0.2; },
       "arm_length_m must be > 0, got -0.2"},
      {"quad_x_450", [](AirframeParams& p) { p.coaxial = true; },
       "coaxial must be false with 4 rotors (2 arms), got true"},
      {"heli_light_2blade", [](AirframeParams& p) { p.blade_count = 0; },
       "blade_count must be in [2, 8], got 0"},
      {"heli_light_2blade", [](AirframeParams& p) { p.tail_rotor_radius_m = 0; },
       "tail_rotor_radius_m must be > 0, got 0"},
      {"heli_light_2blade",
       [](AirframeParams& p) { p.engine_placement = EnginePlacement::kNoseProp; },
       "engine_placement must be none for rotorcraft (the builder places the turbines), got "
       "nose_prop"},
      {"male_uav", [](AirframeParams& p) { p.tail_dihedral_deg = 5; },
       "tail_dihedral_deg must be in [10, 80] or [-80, -10] for a v_tail, got 5"},
      {"airliner_twin", [](AirframeParams& p) { p.engine_count = 3; },
       "engine_count must be 2, 4 or 6, got 3"},
      {"twin_boom_uav", [](AirframeParams& p) { p.boom_spacing_m = 6; },
       "boom_spacing_m must be < span_m (5.2), got 6"},
      {"flying_wing_large",
       [](AirframeParams& p) {
         p.fuselage_length_m = 0;
         p.tail_type = TailType::kConventional;
       },
       "tail_type must be none without a fuselage, got conventional"},
      {"tiltrotor_hover", [](AirframeParams& p) { p.nacelle_tilt_deg = 100; },
       "nacelle_tilt_deg must be in [0, 90], got 100"},
      {"biplane", [](AirframeParams& p) { p.biplane_gap_m = 0; },
       "biplane_gap_m must be > 0, got 0"},
      {"airship", [](AirframeParams& p) { p.tail_type = TailType::kVTail; },
       "tail_type must be none or cruciform for an airship, got v_tail"},
      {"airship", [](AirframeParams& p) { p.name = "two words"; },
       "name must be made of [A-Za-z0-9_.-], got 'two words'"},
  };
  for (const BadCase& c : cases) {
    AirframeParams p = FindAirframe(c.base)->params;
    p.name = "bad";
    c.change(p);
    const Status s = p.Validate();
    ASSERT_FALSE(s.ok()) << c.message;
    const std::string where = p.name == "bad" ? "airframe bad: " : "airframe " + p.name + ": ";
    EXPECT_EQ(s.message(), where + c.message);
  }
}

TEST(AirframeParamsTest, DefaultsValidate) {
  const Status s = AirframeParams{}.Validate();
  EXPECT_TRUE(s.ok()) << s.message();
}

TEST_F(AirframeTest, StudioIsDarkEmptyAndBigEnoughForTheDatabaseImages) {
  std::string error(1000, '\0');
  ModelPtr m(mj_loadXML(SourcePath("worlds/studio.xml").c_str(), nullptr, error.data(),
                        static_cast<int>(error.size())));
  ASSERT_TRUE(m) << error.c_str();
  EXPECT_STREQ(error.c_str(), "") << "compiler warning";
  EXPECT_EQ(m->ngeom, 0);  // no ground plane
  EXPECT_EQ(m->ntex, 0);   // no skybox: the background is the clear colour
  EXPECT_GE(m->nlight, 1);
  EXPECT_EQ(m->vis.headlight.active, 1);
  EXPECT_GE(m->vis.global.offwidth, 800);
  EXPECT_GE(m->vis.global.offheight, 800);
  EXPECT_EQ(m->vis.map.haze, 0.0f);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_NUMERIC, "ir:sky"), 0);
  for (int i = 0; i < m->nlight; ++i) EXPECT_EQ(m->light_castshadow[i], 0);
}

TEST_F(AirframeTest, StudioTakesAnAirframe) {
  std::string studio;
  {
    std::ifstream in(SourcePath("worlds/studio.xml"));
    std::stringstream text;
    text << in.rdbuf();
    studio = text.str();
  }
  const AirframeParams& p = FindAirframe("airliner_twin")->params;
  const size_t end = studio.rfind("</mujoco>");
  ASSERT_NE(end, std::string::npos);
  studio.insert(end, AirframeAssetsMjcf("object") + "<worldbody>\n" +
                         AirframeBodyMjcf(p, "object", "mocap=\"true\"") + "</worldbody>\n" +
                         AirframeCustomMjcf(p, "object"));
  Compiled model = Compile(studio);
  ASSERT_TRUE(model.model);
  EXPECT_EQ(model.model->nnumeric, 5);  // ir:sky + four materials
  EXPECT_GE(model.model->ngeom, 3);
}

}  // namespace
}  // namespace uavtb::sim
