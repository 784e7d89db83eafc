#include "uavtb/sim/environment.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "uavtb/core/frames.h"

namespace uavtb::sim {
namespace {

constexpr double kRayleighDepth[3] = {0.043, 0.090, 0.191};  // 650, 550, 450 nm
constexpr double kAerosolDepth = 0.10;

// Kasten & Young (1989), elevation in degrees.
double AirMass(double elevation_deg) {
  return 1.0 / (std::sin(DegToRad(elevation_deg)) +
                0.50572 * std::pow(elevation_deg + 6.07995, -1.6364));
}

Status RangeError(const char* key, const char* range) {
  return Status::Error(std::string(key) + " must be in " + range);
}

bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

float Scaled(float v, double f) { return static_cast<float>(std::min(1.0, v * f)); }

}  // namespace

SunState SunAtElevation(double elevation_deg, double azimuth_deg,
                        double reference_elevation_deg) {
  SunState s;
  s.elevation_deg = elevation_deg;
  s.azimuth_deg = azimuth_deg;
  const double am = AirMass(elevation_deg);
  const double am_reference = AirMass(reference_elevation_deg);
  for (int c = 0; c < 3; ++c) {
    const double tau = kRayleighDepth[c] + kAerosolDepth;
    s.colour[c] = std::exp(-tau * (am - am_reference));
  }
  const auto sky = [](double el) { return 0.6 + 0.4 * std::sin(DegToRad(el)); };
  s.sky = sky(elevation_deg) / sky(reference_elevation_deg);
  return s;
}

StatusOr<SunState> SunAtTimeOfDay(double hour, double latitude_deg,
                                  double reference_elevation_deg) {
  if (!InRange(hour, 0, 24)) return RangeError("time_of_day_h", "[0, 24]");
  if (!InRange(latitude_deg, -89, 89)) return RangeError("latitude_deg", "[-89, 89]");
  const double h = DegToRad(15.0 * (hour - 12.0));
  const double lat = DegToRad(latitude_deg);
  const double east = -std::sin(h);
  const double north = -std::sin(lat) * std::cos(h);
  const double up = std::cos(lat) * std::cos(h);
  const double elevation = RadToDeg(std::asin(std::clamp(up, -1.0, 1.0)));
  if (elevation < 1.0) {
    return Status::Error("time_of_day_h: the sun is " + std::to_string(elevation) +
                         " deg high at " + std::to_string(hour) + " h, latitude " +
                         std::to_string(latitude_deg) + " deg (at least 1 deg needed)");
  }
  double azimuth = RadToDeg(std::atan2(east, north));
  if (azimuth < 0) azimuth += 360;
  return SunAtElevation(elevation, azimuth, reference_elevation_deg);
}

Status EnvironmentOptions::Validate() const {
  if (time_of_day_h && (sun_elevation_deg || sun_azimuth_deg)) {
    return Status::Error("time_of_day_h: give either a time of day or sun angles, not both");
  }
  if (sun_azimuth_deg && !sun_elevation_deg) {
    return Status::Error("sun_azimuth_deg: needs sun_elevation_deg");
  }
  if (time_of_day_h) {
    if (StatusOr<SunState> s = SunAtTimeOfDay(*time_of_day_h, latitude_deg); !s.ok()) {
      return s.status();
    }
  }
  if (!InRange(latitude_deg, -89, 89)) return RangeError("latitude_deg", "[-89, 89]");
  if (sun_elevation_deg && !InRange(*sun_elevation_deg, 1, 90)) {
    return RangeError("sun_elevation_deg", "[1, 90]");
  }
  if (sun_azimuth_deg && !InRange(*sun_azimuth_deg, -360, 360)) {
    return RangeError("sun_azimuth_deg", "[-360, 360]");
  }
  if (!InRange(sun_intensity, 0, 3)) return RangeError("sun_intensity", "[0, 3]");
  if (!InRange(ambient, 0, 3)) return RangeError("ambient", "[0, 3]");
  for (int c = 0; c < 3; ++c) {
    if (!InRange(ground_tint[c], 0, 3)) return RangeError("ground_tint", "[0, 3] per channel");
  }
  if (!ground.empty() && ground_material.empty()) {
    return Status::Error("ground_material: must name the material the ground wears");
  }
  return Status::Ok();
}

bool EnvironmentOptions::changes_anything() const {
  return time_of_day_h || sun_elevation_deg || sun_intensity != 1 || ambient != 1 ||
         !ground.empty() || ground_tint != Vec3(1, 1, 1);
}

Status CheckEnvironmentForWorld(const EnvironmentOptions& options,
                                const std::filesystem::path& world_file) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (!options.changes_anything()) return Status::Ok();
  char error[1024] = "";
  mjModel* m = mj_loadXML(world_file.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) return Status::Error(world_file.string() + ": " + error);
  Status s = internal::ApplyEnvironment(options, m);
  mj_deleteModel(m);
  return s;
}

namespace internal {

Status ApplyEnvironment(const EnvironmentOptions& o, mjModel* m) {
  if (Status s = o.Validate(); !s.ok()) return s;
  if (!o.changes_anything()) return Status::Ok();

  int sun_id = mj_name2id(m, mjOBJ_LIGHT, "sun");
  if (sun_id < 0 || !m->light_directional[sun_id]) {
    sun_id = -1;
    for (int i = 0; i < m->nlight && sun_id < 0; ++i) {
      if (m->light_directional[i]) sun_id = i;
    }
  }
  const bool moves_sun = o.time_of_day_h || o.sun_elevation_deg;
  if (sun_id < 0 && (moves_sun || o.sun_intensity != 1)) {
    return Status::Error(std::string(moves_sun ? (o.time_of_day_h ? "time_of_day_h"
                                                                  : "sun_elevation_deg")
                                               : "sun_intensity") +
                         ": the world has no directional light (its sun)");
  }
  std::optional<SunState> sun;
  if (moves_sun) {
    const mjtNum* dir = m->light_dir + 3 * sun_id;
    const double norm = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    const double reference =
        norm > 0 ? std::clamp(RadToDeg(std::asin(-dir[2] / norm)), 1.0, 90.0) : 90.0;
    if (o.time_of_day_h) {
      sun = SunAtTimeOfDay(*o.time_of_day_h, o.latitude_deg, reference).value();
    } else {
      sun = SunAtElevation(*o.sun_elevation_deg, o.sun_azimuth_deg.value_or(180), reference);
    }
  }
  double sky = o.ambient;
  if (sun) {
    const double el = DegToRad(sun->elevation_deg);
    const double az = DegToRad(sun->azimuth_deg);
    // Towards the sun: (east, north, up); the light shines the other way.
    const double to_sun[3] = {std::cos(el) * std::sin(az), std::cos(el) * std::cos(az),
                              std::sin(el)};
    for (int k = 0; k < 3; ++k) {
      m->light_dir[3 * sun_id + k] = -to_sun[k];
      m->light_dir0[3 * sun_id + k] = -to_sun[k];
    }
    for (int c = 0; c < 3; ++c) {
      m->light_diffuse[3 * sun_id + c] = Scaled(m->light_diffuse[3 * sun_id + c], sun->colour[c]);
      m->light_specular[3 * sun_id + c] =
          Scaled(m->light_specular[3 * sun_id + c], sun->colour[c]);
    }
    sky *= sun->sky;
  }
  if (sun_id >= 0) {
    for (int c = 0; c < 3; ++c) {
      m->light_diffuse[3 * sun_id + c] = Scaled(m->light_diffuse[3 * sun_id + c], o.sun_intensity);
      m->light_specular[3 * sun_id + c] =
          Scaled(m->light_specular[3 * sun_id + c], o.sun_intensity);
    }
  }

  // Sky light: ambient terms, the headlight, the sky box, haze and fog.
  if (sky != 1) {
    for (int i = 0; i < 3 * m->nlight; ++i) m->light_ambient[i] = Scaled(m->light_ambient[i], sky);
    for (int c = 0; c < 3; ++c) {
      m->vis.headlight.ambient[c] = Scaled(m->vis.headlight.ambient[c], sky);
      m->vis.headlight.diffuse[c] = Scaled(m->vis.headlight.diffuse[c], sky);
      m->vis.rgba.fog[c] = Scaled(m->vis.rgba.fog[c], sky);
      m->vis.rgba.haze[c] = Scaled(m->vis.rgba.haze[c], sky);
    }
    for (int t = 0; t < m->ntex; ++t) {
      if (m->tex_type[t] != mjTEXTURE_SKYBOX) continue;
      mjtByte* rgb = m->tex_rgb + m->tex_adr[t];
      const long n = 3L * m->tex_width[t] * m->tex_height[t];
      for (long i = 0; i < n; ++i) {
        rgb[i] = static_cast<mjtByte>(std::lround(std::min(255.0, rgb[i] * sky)));
      }
    }
  }

  // The ground.
  if (!o.ground.empty() || o.ground_tint != Vec3(1, 1, 1)) {
    const int from = mj_name2id(m, mjOBJ_MATERIAL, o.ground_material.c_str());
    if (from < 0) {
      return Status::Error((o.ground.empty() ? "ground_tint" : "ground") +
                           std::string(": the world has no material '") + o.ground_material +
                           "' (the ground's)");
    }
    int to = from;
    if (!o.ground.empty()) {
      to = mj_name2id(m, mjOBJ_MATERIAL, o.ground.c_str());
      if (to < 0) return Status::Error("ground: the world has no material '" + o.ground + "'");
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_matid[g] == from) m->geom_matid[g] = to;
      }
    }
    for (int c = 0; c < 3; ++c) m->mat_rgba[4 * to + c] = Scaled(m->mat_rgba[4 * to + c], o.ground_tint[c]);
  }
  return Status::Ok();
}

}  // namespace internal
}  // namespace uavtb::sim
