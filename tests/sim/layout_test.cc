// The seeded landing area and crowd (sim/layout.h): reproducible per seed,
// structures apart and in range, people out of structures, walking at their
// speed on a correlated heading, and the world composing them with their
// textures and temperatures.
#include "uavtb/sim/layout.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <map>
#include <numbers>

#include "sim_test_util.h"

namespace uavtb::sim {
namespace {

using testing::SimTest;
using testing::SourcePath;

double YawRad(const ActorSpec& a) {
  return a.rpy_deg.empty() ? 0.0 : a.rpy_deg.front().z() * std::numbers::pi / 180.0;
}

// Points on the boundary of a's footprint, 0.1 m apart.
std::vector<Vec2> Boundary(const ActorSpec& a) {
  std::vector<Vec2> out;
  const Vec2 c = a.positions.front().head<2>();
  if (a.shape == "box") {
    const Eigen::Rotation2Dd R(YawRad(a));
    const double hx = a.size.x(), hy = a.size.y();
    for (double u = -hx; u <= hx; u += 0.1) {
      out.push_back(c + R * Vec2(u, -hy));
      out.push_back(c + R * Vec2(u, hy));
    }
    for (double v = -hy; v <= hy; v += 0.1) {
      out.push_back(c + R * Vec2(-hx, v));
      out.push_back(c + R * Vec2(hx, v));
    }
  } else {
    const double r = a.size.x();
    for (double t = 0; t < 2 * std::numbers::pi; t += 0.1 / r) {
      out.push_back(c + r * Vec2(std::cos(t), std::sin(t)));
    }
  }
  return out;
}

double Distance(const ActorSpec& a, const Vec2& p) {
  return FootprintDistance(a, a.positions.front(), YawRad(a), p);
}

bool IsStructure(const ActorSpec& a) {
  return a.category != "ground" && a.category != "person" && a.times_s.size() == 1 &&
         a.name.find("_trunk") == std::string::npos;  // a trunk stands under its crown
}

TEST(LandingAreaTest, SameSeedSameAreaOtherSeedAnother) {
  const LandingAreaOptions o;
  const std::vector<ActorSpec> a = LandingAreaActors(o, 60, 7);
  const std::vector<ActorSpec> b = LandingAreaActors(o, 60, 7);
  const std::vector<ActorSpec> c = LandingAreaActors(o, 60, 8);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].positions, b[i].positions);
    EXPECT_EQ(a[i].size, b[i].size);
  }
  bool differs = a.size() != c.size();
  for (size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].positions != c[i].positions;
  EXPECT_TRUE(differs);
}

TEST(LandingAreaTest, PlacesEveryStructureApartAndInRange) {
  LandingAreaOptions o;
  o.keep_clear_radius_m = 10;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<ActorSpec> actors = LandingAreaActors(o, 60, seed);
    std::map<std::string, int> count;
    for (const ActorSpec& a : actors) {
      ++count[a.category];
      if (a.category == "building") {
        EXPECT_GE(2 * a.size.z(), o.building_height_m.x() - 1e-9) << a.name;
        EXPECT_LE(2 * a.size.z(), o.building_height_m.y() + 1e-9) << a.name;
        EXPECT_EQ(a.texture, "tiles");
      }
      if (a.category == "tree" && a.shape == "sphere") {
        const double height = a.positions[0].z() + a.size.x();
        EXPECT_GE(height, o.tree_height_m.x() - 1e-9) << a.name;
        EXPECT_LE(height, o.tree_height_m.y() + 1e-9) << a.name;
      }
      if (a.category == "fence") {
        EXPECT_GE(2 * a.size.z(), o.fence_height_m.x() - 1e-9);
        EXPECT_LE(2 * a.size.z(), o.fence_height_m.y() + 1e-9);
      }
      EXPECT_TRUE(a.temperature_k.has_value()) << a.name;
    }
    // 120 m x 120 m has room for every default object.
    EXPECT_EQ(count["building"], o.buildings);
    EXPECT_EQ(count["tree"], 2 * o.trees);
    EXPECT_EQ(count["fence"], o.fences);
    EXPECT_EQ(count["car"], o.parked_cars + o.driving_cars);
    EXPECT_EQ(count["ground"], o.lawns + o.paths);
    // Footprints gap_m apart (up to the 0.5 m outline sampling of the placer),
    // none on the keep-clear disc.
    for (size_t i = 0; i < actors.size(); ++i) {
      if (!IsStructure(actors[i])) continue;
      EXPECT_GE(Distance(actors[i], Vec2::Zero()), o.keep_clear_radius_m - 1e-9) << actors[i].name;
      for (size_t j = i + 1; j < actors.size(); ++j) {
        if (!IsStructure(actors[j])) continue;
        double d = 1e9;
        for (const Vec2& p : Boundary(actors[i])) d = std::min(d, Distance(actors[j], p));
        EXPECT_GT(d, o.gap_m - 0.3) << actors[i].name << " and " << actors[j].name;
      }
    }
  }
}

TEST(LandingAreaTest, ClusterFractionDrawsThatShareNearTheCentre) {
  LandingAreaOptions o;
  o.cluster_fraction = 1.0;
  o.cluster_radius_m = 25.0;
  o.buildings = 3;
  o.trees = 8;
  for (const ActorSpec& a : LandingAreaActors(o, 10, 6)) {
    if (!IsStructure(a) && a.category != "ground") continue;
    if (a.name.rfind("path", 0) == 0) continue;  // paths cross the whole area
    EXPECT_LE(a.positions.front().head<2>().norm(), o.cluster_radius_m + 1e-9) << a.name;
  }
  // A share of 0.4 puts 40 % of the trees in the cluster, and the even
  // draws add their 8.7 % (the disc's share of the square) of the rest:
  // 0.45 of 200 trees, sd 0.035; a crowded cluster drops a few.
  o = LandingAreaOptions();
  o.cluster_fraction = 0.4;
  int near = 0, trees = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const ActorSpec& a : LandingAreaActors(o, 10, seed)) {
      if (a.category != "tree" || a.shape != "sphere") continue;
      ++trees;
      near += a.positions.front().head<2>().norm() <= o.cluster_radius_m;
    }
  }
  const double share = static_cast<double>(near) / trees;
  EXPECT_GT(share, 0.45 - 3 * 0.035);
  EXPECT_LT(share, 0.45 + 3 * 0.035);
}

TEST(LandingAreaTest, DrivingCarsGoUpAndDownAPathAtTheirSpeed) {
  LandingAreaOptions o;
  o.driving_cars = 1;
  const std::vector<ActorSpec> actors = LandingAreaActors(o, 60, 4);
  const auto car = std::find_if(actors.begin(), actors.end(),
                                [](const ActorSpec& a) { return a.name == "driving_car0"; });
  ASSERT_NE(car, actors.end());
  ASSERT_GE(car->times_s.size(), 4u);
  EXPECT_GE(car->times_s.back(), 60.0);
  ASSERT_EQ(car->rpy_deg.size(), car->times_s.size());
  // The first leg: the whole crossing at a speed in range, nose along it.
  const Vec3 leg = car->positions[1] - car->positions[0];
  const double speed = leg.norm() / (car->times_s[1] - car->times_s[0]);
  EXPECT_GE(speed, o.car_speed_mps.x() - 1e-9);
  EXPECT_LE(speed, o.car_speed_mps.y() + 1e-9);
  EXPECT_NEAR(leg.norm(), 2 * o.half_extent_m, 1e-9);
  const double heading = std::atan2(leg.y(), leg.x());
  EXPECT_NEAR(std::remainder(heading - YawRad(*car), 2 * std::numbers::pi), 0.0, 1e-9);
}

TEST(LandingAreaTest, FootprintDistanceTurnsBoxesByTheirYaw) {
  ActorSpec box;
  box.shape = "box";
  box.size = Vec3(4, 1, 2);
  const Vec3 at(10, 0, 2);
  // Along its long axis, turned 90 degrees: the long axis is world y.
  EXPECT_NEAR(FootprintDistance(box, at, 0.0, Vec2(10, 3)), 2.0, 1e-12);
  EXPECT_NEAR(FootprintDistance(box, at, std::numbers::pi / 2, Vec2(10, 3)), 0.0, 1e-12);
  EXPECT_NEAR(FootprintDistance(box, at, std::numbers::pi / 2, Vec2(10, 6)), 2.0, 1e-12);
  ActorSpec ball;
  ball.shape = "sphere";
  ball.size = Vec3(1.5, 1.5, 1.5);
  EXPECT_NEAR(FootprintDistance(ball, at, 0.0, Vec2(10, 4)), 2.5, 1e-12);
  EXPECT_EQ(FootprintDistance(ball, at, 0.0, Vec2(10.5, 0)), 0.0);
}

TEST(CrowdTest, WalkersKeepTheirSpeedTurnSmoothlyAndAvoidStructure) {
  CrowdOptions o;
  o.people = 60;
  o.standing_fraction = 0.0;
  ActorSpec hut;
  hut.name = "hut";
  hut.category = "building";
  hut.shape = "box";
  hut.size = Vec3(6, 6, 3);
  hut.times_s = {0};
  hut.positions = {Vec3(0, 0, 3)};
  const std::vector<ActorSpec> people = CrowdActors(o, 60, {hut}, 3);
  ASSERT_EQ(people.size(), 60u);
  double cos_sum = 0;
  int turns = 0, full_steps = 0, steps = 0;
  for (const ActorSpec& p : people) {
    EXPECT_EQ(p.category, "person");
    EXPECT_EQ(p.shape, "capsule");
    ASSERT_GE(p.times_s.size(), 120u);
    EXPECT_GE(p.times_s.back(), 60.0);
    double speed = 0;
    for (size_t k = 0; k < p.positions.size(); ++k) {
      const Vec2 at = p.positions[k].head<2>();
      EXPECT_LE(at.cwiseAbs().maxCoeff(), o.half_extent_m + 1e-9) << p.name;
      EXPECT_GE(Distance(hut, at), p.size.x() + 0.3 - 1e-9) << p.name << " walks into the hut";
      if (k == 0) continue;
      const Vec2 step = at - p.positions[k - 1].head<2>();
      const double v = step.norm() / o.step_s;
      EXPECT_LE(v, o.speed_mps.y() + 1e-9);
      ++steps;
      if (v > 0) {
        if (speed == 0) speed = v;
        full_steps += std::abs(v - speed) < 1e-9;
      }
      if (k >= 2) {
        const Vec2 before = p.positions[k - 1].head<2>() - p.positions[k - 2].head<2>();
        if (before.norm() > 0 && step.norm() > 0) {
          cos_sum += before.dot(step) / (before.norm() * step.norm());
          ++turns;
        }
      }
    }
    EXPECT_GE(speed, o.speed_mps.x() - 1e-9);
  }
  // Each walker keeps one speed (a blocked step is a stop, not a slower
  // step), and the heading drifts: E[cos] = exp(-sigma^2 step_s / 2) = 0.94
  // for the default sigma, less the turns away from edges and the hut.
  EXPECT_GT(static_cast<double>(full_steps) / steps, 0.95);
  EXPECT_GT(cos_sum / turns, 0.85);
}

TEST(CrowdTest, StandingFractionStandsStill) {
  CrowdOptions o;
  o.people = 400;
  o.standing_fraction = 0.25;
  const std::vector<ActorSpec> people = CrowdActors(o, 20, {}, 5);
  int standing = 0;
  for (const ActorSpec& p : people) standing += p.times_s.size() == 1;
  // Binomial(400, 0.25): sd 8.7.
  EXPECT_NEAR(standing, 100, 30);
  EXPECT_EQ(CrowdActors(o, 20, {}, 5)[17].positions, people[17].positions);
}

TEST(LayoutOptionsTest, ValidateNamesTheBadKey) {
  LandingAreaOptions area;
  area.tree_height_m = Vec2(12, 5);
  EXPECT_NE(area.Validate().message().find("tree_height_m"), std::string::npos);
  area = LandingAreaOptions();
  area.paths = 0;
  EXPECT_NE(area.Validate().message().find("driving_cars"), std::string::npos);
  CrowdOptions crowd;
  crowd.standing_fraction = 1.5;
  EXPECT_NE(crowd.Validate().message().find("standing_fraction"), std::string::npos);
  crowd = CrowdOptions();
  crowd.speed_mps = Vec2(0, 1);
  EXPECT_NE(crowd.Validate().message().find("speed_mps"), std::string::npos);
}

TEST_F(SimTest, EveryActorTextureComposesAndAnUnknownOneIsAnError) {
  WorldSpec spec = SpecWith(testing::kFlatWorld);
  for (std::string_view t : kActorTextures) {
    ActorSpec a;
    a.name = "box_" + std::string(t);
    a.texture = std::string(t);
    a.times_s = {0};
    a.positions = {Vec3(5, 0, 0.5)};
    spec.actors.push_back(a);
  }
  std::unique_ptr<World> world = MakeWorld(spec);
  ASSERT_TRUE(world);
  for (std::string_view t : kActorTextures) {
    EXPECT_NE(world->mjcf().find("<texture name=\"uavtb_actor_" + std::string(t) + "\""),
              std::string::npos)
        << t;
  }
  spec.actors.front().texture = "marble";
  const StatusOr<std::unique_ptr<World>> bad = World::Create(spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(
      bad.status().message().find("unknown texture 'marble' (tiles | foliage | grass | gravel)"),
      std::string::npos)
      << bad.status().message();
}

TEST_F(SimTest, WorldAddsTheSeededActorsWithTexturesAndTemperatures) {
  WorldSpec spec;
  spec.world_file = SourcePath("worlds/landing_area.xml");
  spec.vehicle_template = SourcePath("worlds/quadrotor.xml");
  VehicleSpec uav;
  uav.name = "uav";
  spec.vehicles.push_back(uav);
  spec.layout = LandingAreaOptions();
  spec.crowd = CrowdOptions();
  spec.duration_s = 10;
  spec.seed = 2;
  std::unique_ptr<World> world = MakeWorld(spec);
  ASSERT_TRUE(world);
  const std::vector<ActorSpec> area = LandingAreaActors(*spec.layout, 10, 2);
  ASSERT_EQ(world->actors().size(), area.size() + spec.crowd->people);
  EXPECT_EQ(world->actors().front().name, area.front().name);
  EXPECT_EQ(world->actors().back().name, "person9");
  EXPECT_NE(world->mjcf().find("uavtb_actor_tiles"), std::string::npos);
  EXPECT_NE(world->mjcf().find("ir:geom:person0/geom"), std::string::npos);
  // Actors are labelled objects in the same order.
  int actors = 0;
  for (const ObjectInfo& o : world->objects()) {
    if (o.kind == "actor") EXPECT_EQ(o.name, world->actors()[actors++].name);
  }
  EXPECT_EQ(actors, static_cast<int>(world->actors().size()));
  // A person walks: after 5 s of steps it is where its path says.
  for (int i = 0; i < 2500; ++i) world->Step();
  bool checked = false;
  for (size_t k = 0; k < world->actors().size() && !checked; ++k) {
    const ActorSpec& p = world->actors()[k];
    if (p.category != "person" || p.times_s.size() <= 10) continue;
    const int id = world->objects()[world->num_vehicles() + k].label_id;
    EXPECT_LT((world->ObjectPosition(id) - p.positions[10]).norm(), 1e-6) << p.name;
    checked = true;
  }
  EXPECT_TRUE(checked);
}

}  // namespace
}  // namespace uavtb::sim
