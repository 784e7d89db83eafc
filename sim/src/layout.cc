#include "uavtb/sim/layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "uavtb/core/frames.h"
#include "uavtb/core/rng.h"
#include "uavtb/sim/world.h"

namespace uavtb::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Palettes. The leader's livery is saturated orange, which the colour-blob
// detector looks for, so nothing here is (open_field.xml's colour rule).
constexpr std::array<std::array<double, 3>, 4> kLawn = {
    {{0.33, 0.45, 0.24}, {0.38, 0.49, 0.27}, {0.29, 0.40, 0.21}, {0.41, 0.46, 0.29}}};
constexpr std::array<std::array<double, 3>, 5> kRoof = {{{0.24, 0.24, 0.26},
                                                         {0.46, 0.14, 0.12},
                                                         {0.55, 0.55, 0.57},
                                                         {0.32, 0.27, 0.24},
                                                         {0.70, 0.70, 0.68}}};
constexpr std::array<std::array<double, 3>, 3> kLeaf = {
    {{0.15, 0.30, 0.13}, {0.25, 0.42, 0.18}, {0.33, 0.38, 0.20}}};
constexpr std::array<std::array<double, 3>, 6> kCar = {{{0.85, 0.85, 0.86},
                                                        {0.10, 0.10, 0.12},
                                                        {0.50, 0.52, 0.55},
                                                        {0.60, 0.08, 0.08},
                                                        {0.12, 0.22, 0.50},
                                                        {0.20, 0.35, 0.25}}};
constexpr std::array<std::array<double, 3>, 7> kClothing = {{{0.15, 0.15, 0.55},
                                                             {0.80, 0.80, 0.25},
                                                             {0.90, 0.90, 0.90},
                                                             {0.10, 0.10, 0.10},
                                                             {0.55, 0.10, 0.15},
                                                             {0.20, 0.45, 0.60},
                                                             {0.45, 0.25, 0.45}}};

template <size_t N>
Vec3 Pick(const std::array<std::array<double, 3>, N>& palette, Rng& rng) {
  const auto& c = palette[static_cast<size_t>(rng.UniformInt(0, N - 1))];
  return Vec3(c[0], c[1], c[2]);
}

double Draw(Rng& rng, const Vec2& range) { return rng.Uniform(range.x(), range.y()); }

double ActorYawRad(const ActorSpec& a) {
  return a.rpy_deg.empty() ? 0.0 : DegToRad(a.rpy_deg.front().z());
}

Vec2 Centre(const ActorSpec& a) { return a.positions.front().head<2>(); }

// Points along the outline of a's footprint, about 0.5 m apart, for the
// distance between two footprints.
std::vector<Vec2> Outline(const ActorSpec& a) {
  std::vector<Vec2> out;
  const Vec2 c = Centre(a);
  const double yaw = ActorYawRad(a);
  if (a.shape == "box") {
    const Vec2 h = a.size.head<2>();
    const Eigen::Rotation2Dd R(yaw);
    for (int side = 0; side < 4; ++side) {
      const Vec2 from(side == 0 || side == 3 ? -h.x() : h.x(), side < 2 ? -h.y() : h.y());
      const Vec2 to(side < 2 ? h.x() : -h.x(), side == 0 || side == 3 ? -h.y() : h.y());
      const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / 0.5)));
      for (int i = 0; i < n; ++i) out.push_back(c + R * (from + (to - from) * (double(i) / n)));
    }
  } else {
    const double r = a.size.x();
    const int n = std::max(8, static_cast<int>(std::ceil(2 * kPi * r / 0.5)));
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * i / n;
      out.push_back(c + r * Vec2(std::cos(t), std::sin(t)));
    }
  }
  return out;
}

double Separation(const ActorSpec& a, const ActorSpec& b) {
  const auto distance_to = [](const ActorSpec& x, const Vec2& p) {
    return FootprintDistance(x, x.positions.front(), ActorYawRad(x), p);
  };
  if (distance_to(a, Centre(b)) == 0.0 || distance_to(b, Centre(a)) == 0.0) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& p : Outline(a)) d = std::min(d, distance_to(b, p));
  for (const Vec2& p : Outline(b)) d = std::min(d, distance_to(a, p));
  return d;
}

ActorSpec Static(std::string name, std::string category, std::string shape, const Vec3& size,
                 const Vec3& position, double yaw_deg, const Vec3& rgb, double temperature_k,
                 std::string texture = "") {
  ActorSpec a;
  a.texture = std::move(texture);
  a.name = std::move(name);
  a.category = std::move(category);
  a.shape = std::move(shape);
  a.size = size;
  a.rgb = rgb;
  a.times_s = {0.0};
  a.positions = {position};
  if (yaw_deg != 0.0) a.rpy_deg = {Vec3(0, 0, yaw_deg)};
  a.temperature_k = temperature_k;
  return a;
}

// Places structures without overlap: each draw is kept when it lies in the
// area, outside the keep-clear disc and gap_m from everything placed.
class Placer {
 public:
  Placer(const LandingAreaOptions& o, Rng& rng) : o_(o), rng_(rng) {}

  // Draws whether the next object belongs to the cluster (probability
  // cluster_fraction), which holds for all of its placement attempts.
  void NextObject() {
    in_cluster_ = o_.cluster_fraction > 0 && rng_.Bernoulli(o_.cluster_fraction);
  }

  // A centre for the current object: uniformly in the cluster's disc, or
  // anywhere in the area.
  Vec2 Anywhere() {
    const Vec2 origin(o_.centre_x_m, o_.centre_y_m);
    if (in_cluster_) {
      const double r = o_.cluster_radius_m * std::sqrt(rng_.Uniform());
      const double t = rng_.Uniform(0, 2 * kPi);
      return origin + r * Vec2(std::cos(t), std::sin(t));
    }
    return origin + Vec2(rng_.Uniform(-o_.half_extent_m, o_.half_extent_m),
                         rng_.Uniform(-o_.half_extent_m, o_.half_extent_m));
  }

  // Tries `make` (a draw of the object, positions included) up to 100 times.
  template <typename Make>
  std::optional<ActorSpec> Place(Make make) {
    NextObject();
    for (int attempt = 0; attempt < 100; ++attempt) {
      ActorSpec a = make();
      if (Fits(a)) {
        placed_.push_back(a);
        return a;
      }
    }
    return std::nullopt;
  }

  void Block(const ActorSpec& a) { placed_.push_back(a); }

 private:
  bool Fits(const ActorSpec& a) const {
    const Vec2 c = Centre(a);
    const Vec2 origin(o_.centre_x_m, o_.centre_y_m);
    if ((c - origin).cwiseAbs().maxCoeff() > o_.half_extent_m) return false;
    if (o_.keep_clear_radius_m > 0 && FootprintDistance(a, a.positions.front(), ActorYawRad(a),
                                                        origin) < o_.keep_clear_radius_m) {
      return false;
    }
    return std::all_of(placed_.begin(), placed_.end(),
                       [&](const ActorSpec& b) { return Separation(a, b) >= o_.gap_m; });
  }

  const LandingAreaOptions& o_;
  Rng& rng_;
  bool in_cluster_ = false;
  std::vector<ActorSpec> placed_;
};

// A car driving up and down path `path` (a box whose x axis is the path)
// at `speed` for duration_s, turning round in 1 s at each end.
ActorSpec DrivingCar(std::string name, const ActorSpec& path, double speed, double half_length,
                     double duration_s, const Vec3& rgb) {
  ActorSpec car = Static(std::move(name), "car", "box", Vec3(2.2, 0.9, 0.7), Vec3::Zero(), 0, rgb,
                         330.0);  // running engine
  const double yaw = ActorYawRad(path);
  const Vec2 dir(std::cos(yaw), std::sin(yaw));
  const Vec2 c = Centre(path);
  const double yaw_deg = RadToDeg(yaw);
  car.times_s.clear();
  car.positions.clear();
  double t = 0.0;
  int sign = 1;
  Vec2 at = c - half_length * dir;
  const auto add = [&](double time, const Vec2& p, double heading_deg) {
    car.times_s.push_back(time);
    car.positions.push_back(Vec3(p.x(), p.y(), 0.75));
    car.rpy_deg.push_back(Vec3(0, 0, heading_deg));
  };
  double heading = yaw_deg;
  add(t, at, heading);
  while (t < duration_s) {
    at += sign * 2 * half_length * dir;
    t += 2 * half_length / speed;
    add(t, at, heading);
    add(t + 0.5, at, heading + 90);
    heading += 180;
    add(t + 1.0, at, heading);
    t += 1.0;
    sign = -sign;
  }
  return car;
}

}  // namespace

Status LandingAreaOptions::Validate() const {
  const auto range = [](const Vec2& r, const char* key) -> Status {
    if (!(r.allFinite() && r.x() > 0 && r.x() <= r.y())) {
      return Status::Error(std::string(key) + " must be [lo, hi] with 0 < lo <= hi");
    }
    return Status::Ok();
  };
  if (!(half_extent_m > 0)) return Status::Error("half_extent_m must be > 0");
  if (!std::isfinite(centre_x_m) || !std::isfinite(centre_y_m)) {
    return Status::Error("the centre must be finite");
  }
  for (int n : {lawns, paths, buildings, trees, fences, parked_cars, driving_cars}) {
    if (n < 0 || n > 500) return Status::Error("object counts must be in [0, 500]");
  }
  if (driving_cars > 0 && paths == 0) return Status::Error("driving_cars need at least one path");
  for (const auto& [r, key] :
       {std::pair{building_height_m, "building_height_m"},
        std::pair{building_half_size_m, "building_half_size_m"},
        std::pair{tree_height_m, "tree_height_m"}, std::pair{fence_height_m, "fence_height_m"},
        std::pair{fence_length_m, "fence_length_m"}, std::pair{car_speed_mps, "car_speed_mps"}}) {
    if (Status s = range(r, key); !s.ok()) return s;
  }
  if (!(gap_m >= 0)) return Status::Error("gap_m must be >= 0");
  if (!(keep_clear_radius_m >= 0)) return Status::Error("keep_clear_radius_m must be >= 0");
  if (!(cluster_fraction >= 0 && cluster_fraction <= 1)) {
    return Status::Error("cluster_fraction must be in [0, 1]");
  }
  if (!(cluster_radius_m > 0)) return Status::Error("cluster_radius_m must be > 0");
  return Status::Ok();
}

Status CrowdOptions::Validate() const {
  if (people < 0 || people > 1000) return Status::Error("people must be in [0, 1000]");
  if (!(half_extent_m > 0)) return Status::Error("half_extent_m must be > 0");
  if (!std::isfinite(centre_x_m) || !std::isfinite(centre_y_m)) {
    return Status::Error("the centre must be finite");
  }
  if (!(speed_mps.allFinite() && speed_mps.x() > 0 && speed_mps.x() <= speed_mps.y())) {
    return Status::Error("speed_mps must be [lo, hi] with 0 < lo <= hi");
  }
  if (!(standing_fraction >= 0 && standing_fraction <= 1)) {
    return Status::Error("standing_fraction must be in [0, 1]");
  }
  if (!(heading_sigma_rad >= 0 && std::isfinite(heading_sigma_rad))) {
    return Status::Error("heading_sigma_rad must be >= 0");
  }
  if (!(step_s > 0 && step_s <= 10)) return Status::Error("step_s must be in (0, 10]");
  if (!(temperature_k > 0 && std::isfinite(temperature_k))) {
    return Status::Error("temperature_k must be > 0");
  }
  return Status::Ok();
}

double FootprintDistance(const ActorSpec& a, const Vec3& at, double yaw_rad, const Vec2& p) {
  const Vec2 d = p - at.head<2>();
  double out;
  if (a.airframe) {
    out = d.norm() - 0.5 * a.airframe->size_m;
  } else if (a.shape == "box") {
    const Vec2 local = Eigen::Rotation2Dd(-yaw_rad) * d;
    const double dx = std::max(0.0, std::abs(local.x()) - a.size.x());
    const double dy = std::max(0.0, std::abs(local.y()) - a.size.y());
    out = std::hypot(dx, dy);
  } else {
    out = d.norm() - a.size.x();
  }
  return std::max(0.0, out);
}

std::vector<ActorSpec> LandingAreaActors(const LandingAreaOptions& o, double duration_s,
                                         std::uint64_t seed) {
  Rng rng(seed, "world.layout");
  Placer placer(o, rng);
  std::vector<ActorSpec> out;
  const double span = 2.0 * std::sqrt(2.0) * o.half_extent_m;  // a path crosses the whole area
  std::vector<ActorSpec> paths;
  for (int k = 0; k < o.paths; ++k) {
    const Vec2 c(o.centre_x_m + 0.6 * rng.Uniform(-o.half_extent_m, o.half_extent_m),
                 o.centre_y_m + 0.6 * rng.Uniform(-o.half_extent_m, o.half_extent_m));
    const double yaw_deg = rng.Uniform(0, 180);
    const double half_width = rng.Uniform(1.0, 1.5);
    const double shade = rng.Uniform(-0.04, 0.04);
    ActorSpec p = Static("path" + std::to_string(k), "ground", "box",
                         Vec3(0.5 * span, half_width, 0.02), Vec3(c.x(), c.y(), 0.03), yaw_deg,
                         Vec3(0.55 + shade, 0.53 + shade, 0.49 + shade), 305.0, "gravel");
    placer.Block(p);
    paths.push_back(p);
  }
  for (int k = 0; k < o.lawns; ++k) {
    placer.NextObject();
    const Vec2 c = placer.Anywhere();
    out.push_back(Static("lawn" + std::to_string(k), "ground", "box",
                         Vec3(rng.Uniform(5, 15), rng.Uniform(5, 15), 0.01),
                         Vec3(c.x(), c.y(), 0.01), rng.Uniform(0, 90), Pick(kLawn, rng),
                         rng.Uniform(291, 296), "grass"));
  }
  out.insert(out.end(), paths.begin(), paths.end());
  for (int k = 0; k < o.buildings; ++k) {
    const auto a = placer.Place([&] {
      const double height = Draw(rng, o.building_height_m);
      const Vec2 c = placer.Anywhere();
      return Static(
          "building" + std::to_string(k), "building", "box",
          Vec3(Draw(rng, o.building_half_size_m), Draw(rng, o.building_half_size_m), 0.5 * height),
          Vec3(c.x(), c.y(), 0.5 * height), rng.Uniform(0, 90), Pick(kRoof, rng),
          rng.Uniform(300, 318), "tiles");  // roofs in sun
    });
    if (a) out.push_back(*a);
  }
  for (int k = 0; k < o.trees; ++k) {
    const auto crown = placer.Place([&] {
      const double height = Draw(rng, o.tree_height_m);
      const double radius = height * rng.Uniform(0.22, 0.32);
      const Vec2 c = placer.Anywhere();
      return Static("tree" + std::to_string(k) + "_crown", "tree", "sphere",
                    Vec3(radius, radius, radius), Vec3(c.x(), c.y(), height - radius), 0,
                    Pick(kLeaf, rng), rng.Uniform(287, 291), "foliage");  // leaves transpire
    });
    if (!crown) continue;
    out.push_back(*crown);
    const double trunk_half = 0.5 * crown->positions[0].z();
    const double trunk_radius = 0.1 + 0.02 * (crown->positions[0].z() + crown->size.x());
    out.push_back(Static("tree" + std::to_string(k) + "_trunk", "tree", "cylinder",
                         Vec3(trunk_radius, trunk_half, trunk_radius),
                         Vec3(crown->positions[0].x(), crown->positions[0].y(), trunk_half), 0,
                         Vec3(0.33, 0.28, 0.22), 292.0));
  }
  for (int k = 0; k < o.fences; ++k) {
    const auto a = placer.Place([&] {
      const double height = Draw(rng, o.fence_height_m);
      const Vec2 c = placer.Anywhere();
      return Static("fence" + std::to_string(k), "fence", "box",
                    Vec3(0.5 * Draw(rng, o.fence_length_m), 0.05, 0.5 * height),
                    Vec3(c.x(), c.y(), 0.5 * height), rng.Uniform(0, 180),
                    rng.Bernoulli(0.5) ? Vec3(0.43, 0.36, 0.29) : Vec3(0.62, 0.62, 0.60), 296.0);
    });
    if (a) out.push_back(*a);
  }
  for (int k = 0; k < o.parked_cars; ++k) {
    const auto a = placer.Place([&] {
      const Vec2 c = placer.Anywhere();
      return Static("car" + std::to_string(k), "car", "box", Vec3(2.2, 0.9, 0.7),
                    Vec3(c.x(), c.y(), 0.75), rng.Uniform(0, 180), Pick(kCar, rng),
                    rng.Uniform(300, 310));  // engine off, body in sun
    });
    if (a) out.push_back(*a);
  }
  for (int k = 0; k < o.driving_cars; ++k) {
    const ActorSpec& path = paths[static_cast<size_t>(rng.UniformInt(0, o.paths - 1))];
    out.push_back(DrivingCar("driving_car" + std::to_string(k), path, Draw(rng, o.car_speed_mps),
                             o.half_extent_m, duration_s, Pick(kCar, rng)));
  }
  return out;
}

std::vector<ActorSpec> CrowdActors(const CrowdOptions& o, double duration_s,
                                   const std::vector<ActorSpec>& obstacles, std::uint64_t seed) {
  Rng rng(seed, "world.crowd");
  // Only what stands still is walked around; cars on the move are not.
  std::vector<const ActorSpec*> fixed;
  for (const ActorSpec& a : obstacles) {
    if (a.category != "ground" && a.category != "person" && a.times_s.size() == 1) {
      fixed.push_back(&a);
    }
  }
  const Vec2 origin(o.centre_x_m, o.centre_y_m);
  const auto free = [&](const Vec2& p, double margin) {
    if ((p - origin).cwiseAbs().maxCoeff() > o.half_extent_m) return false;
    return std::all_of(fixed.begin(), fixed.end(), [&](const ActorSpec* a) {
      return FootprintDistance(*a, a->positions.front(), ActorYawRad(*a), p) >= margin;
    });
  };
  std::vector<ActorSpec> out;
  for (int k = 0; k < o.people; ++k) {
    const double radius = rng.Uniform(0.22, 0.28);
    const double height = rng.Uniform(1.6, 1.9);
    const double margin = radius + 0.3;
    Vec2 p = origin;
    for (int attempt = 0; attempt < 200; ++attempt) {
      p = origin + Vec2(rng.Uniform(-o.half_extent_m, o.half_extent_m),
                        rng.Uniform(-o.half_extent_m, o.half_extent_m));
      if (free(p, margin)) break;
    }
    ActorSpec a =
        Static("person" + std::to_string(k), "person", "capsule",
               Vec3(radius, 0.5 * height - radius, radius), Vec3(p.x(), p.y(), 0.5 * height), 0,
               Pick(kClothing, rng), o.temperature_k);
    const bool standing = rng.Bernoulli(o.standing_fraction);
    const double speed = Draw(rng, o.speed_mps);
    double heading = rng.Uniform(0, 2 * kPi);
    for (double t = o.step_s; !standing && t < duration_s + o.step_s; t += o.step_s) {
      heading += rng.Normal(0.0, o.heading_sigma_rad * std::sqrt(o.step_s));
      Vec2 next = p;
      for (int turn = 0; turn < 8; ++turn) {
        const Vec2 step = speed * o.step_s * Vec2(std::cos(heading), std::sin(heading));
        if (free(p + step, margin)) {
          next = p + step;
          break;
        }
        // Blocked by the edge or a structure: turn away, by a quarter to a
        // half turn either way.
        heading += (rng.Bernoulli(0.5) ? 1 : -1) * rng.Uniform(0.5 * kPi, kPi);
      }
      p = next;
      a.times_s.push_back(t);
      a.positions.push_back(Vec3(p.x(), p.y(), 0.5 * height));
    }
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace uavtb::sim
