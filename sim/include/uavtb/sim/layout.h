// Seeded scene content drawn as actors: the landing area's ground patches
// and 3-D structure (landing-spot selection, docs/landing.md) and a crowd of
// people on correlated random walks. Every draw comes from one named stream,
// so the same seed gives the same scene: the layout from Rng(seed,
// "world.layout"), the crowd from Rng(seed, "world.crowd"). World::Create
// appends the generated actors after the scenario's own (world.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"

namespace uavtb::sim {

struct ActorSpec;

// The landing area: a square of ground centred on (centre_x, centre_y) with
// lawns and gravel paths (category "ground": flat, neither obstacle nor
// label), and buildings, trees, fences, parked and driving cars placed
// without overlap (gap_m between footprints). Sizes follow the issue that
// asked for the area: buildings 3-15 m tall, trees 5-12 m, fences 1-2 m.
struct LandingAreaOptions {
  double half_extent_m = 60.0;  // 120 m x 120 m
  double centre_x_m = 0.0, centre_y_m = 0.0;
  int lawns = 6;
  int paths = 3;
  int buildings = 6;
  Vec2 building_height_m = Vec2(3.0, 15.0);
  Vec2 building_half_size_m = Vec2(2.5, 8.0);  // half of a footprint side
  int trees = 20;
  Vec2 tree_height_m = Vec2(5.0, 12.0);
  int fences = 4;
  Vec2 fence_height_m = Vec2(1.0, 2.0);
  Vec2 fence_length_m = Vec2(8.0, 25.0);
  int parked_cars = 8;
  int driving_cars = 2;                 // up and down the paths
  Vec2 car_speed_mps = Vec2(3.0, 8.0);  // of the driving cars
  double gap_m = 1.5;                   // least distance between footprints
  // A disc around (centre_x, centre_y) kept free of structure, 0: none.
  double keep_clear_radius_m = 0.0;
  // The share of the structures (and lawns) placed within
  // cluster_radius_m of the centre instead of anywhere in the square: a
  // built-up centre where the point below is often taken (0: spread
  // evenly). Decided per object, before its placement attempts.
  double cluster_fraction = 0.0;
  double cluster_radius_m = 20.0;
  Status Validate() const;
};

// People walking at a speed drawn per person, their heading a random walk
// (heading changes with standard deviation heading_sigma_rad over each
// second; the walk is correlated, not a jump per step), kept inside the
// square of half_extent_m around the centre and out of the structures'
// footprints. A fraction stands still for the whole run (the paper's open
// problem). Capsules 1.6-1.9 m tall; waypoints every step_s.
struct CrowdOptions {
  int people = 10;
  double half_extent_m = 20.0;
  double centre_x_m = 0.0, centre_y_m = 0.0;
  Vec2 speed_mps = Vec2(0.6, 1.6);
  double standing_fraction = 0.2;
  double heading_sigma_rad = 0.5;  // per sqrt(second)
  double step_s = 0.5;
  double temperature_k = 303.0;  // clothing over skin, for the IR renderer
  Status Validate() const;
};

// The structures and ground patches of the area, named "<kind><k>" (a tree
// is two actors, "tree<k>_trunk" and "tree<k>_crown"); the driving cars
// drive for duration_s. A structure that finds no free place in 100 draws
// is left out.
std::vector<ActorSpec> LandingAreaActors(const LandingAreaOptions& options, double duration_s,
                                         std::uint64_t seed);

// The crowd "person<k>", walking for duration_s around the footprints of
// `obstacles` (actors of any category but "ground" and "person").
std::vector<ActorSpec> CrowdActors(const CrowdOptions& options, double duration_s,
                                   const std::vector<ActorSpec>& obstacles, std::uint64_t seed);

// Horizontal distance from p to the footprint of actor a at position `at`,
// turned by yaw_rad about z (a box's half-extents; a sphere's, cylinder's or
// capsule's radius; an airframe's half size), 0 inside.
double FootprintDistance(const ActorSpec& a, const Vec3& at, double yaw_rad, const Vec2& p);

}  // namespace uavtb::sim
