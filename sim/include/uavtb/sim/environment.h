// Lighting, time of day and ground appearance of a world, applied to its
// compiled model (World::Create), so one world file serves many looks: the
// randomisation a training set needs (scenarios' `environment` block,
// datagen's `randomize.environment`).
//
// Conventions: world x is east, y north, z up. Azimuths are compass bearings
// (0 north, 90 east) of the direction the sun is seen in; the sun light
// shines the opposite way.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "uavtb/core/types.h"
#include "uavtb/core/status.h"

struct mjModel_;

namespace uavtb::sim {

// The sun at an elevation, relative to the sun a world file was lit for (at
// `reference_elevation_deg`). Its colour comes from the air mass the light
// crosses (Kasten & Young 1989: AM = 1 / (sin el + 0.50572 (el +
// 6.07995)^-1.6364), el in degrees) through Rayleigh optical depths per
// channel (0.043, 0.090, 0.191 at 650, 550, 450 nm) plus a grey aerosol
// depth of 0.10: transmittance exp(-tau AM), divided by the transmittance at
// the reference elevation, so the world file's own sun is unchanged and a
// lower one turns orange and dim. The sky light follows 0.6 + 0.4 sin(el),
// divided by its value at the reference: a mild darkening, as an
// auto-exposed camera sees it (the `exposure` injector darkens more).
struct SunState {
  double elevation_deg = 0;
  double azimuth_deg = 0;  // compass
  Vec3 colour{1, 1, 1};    // R, G, B: multiplies the sun light's diffuse and specular
  double sky = 1;          // multiplies ambient, headlight and sky brightness
};
SunState SunAtElevation(double elevation_deg, double azimuth_deg,
                        double reference_elevation_deg = 90);

// The sun for a solar time of day on the equinox (declination 0) at a
// latitude, from the standard solar-geometry formula: direction to the sun
// (east, north, up) = (-sin H, -sin(lat) cos H, cos(lat) cos H), H = 15 deg
// per hour from noon (no equation of time). Errors: hour outside [0, 24],
// latitude outside [-89, 89], or the sun below 1 deg of elevation then (the
// worlds have no night lighting).
StatusOr<SunState> SunAtTimeOfDay(double hour, double latitude_deg,
                                  double reference_elevation_deg = 90);

struct EnvironmentOptions {
  // Sun direction: either a time of day (with latitude), or explicit angles;
  // unset keeps the world file's sun.
  std::optional<double> time_of_day_h;             // [0, 24], solar time
  double latitude_deg = 45;                        // [-89, 89]
  std::optional<double> sun_elevation_deg;         // [1, 90]
  std::optional<double> sun_azimuth_deg;           // compass, [-360, 360]
  // Multiply the sun's diffuse and specular (after the time-of-day colour).
  double sun_intensity = 1;                        // [0, 3]
  // Multiplies the headlight and lights' ambient, the headlight's diffuse and
  // the sky, haze and fog colours (after the time-of-day sky factor).
  double ambient = 1;                              // [0, 3]
  // The geoms that wear material `ground_material` ("ground" in the shipped
  // worlds) wear this one instead (e.g. "ploughed", "meadow", "gravel"); its
  // infrared temperature goes with it. Empty: unchanged.
  std::string ground;
  std::string ground_material = "ground";
  // Multiplies the RGB of the material the ground then wears (clamped to 1).
  Vec3 ground_tint{1, 1, 1};                       // each in [0, 3]

  // Names the key of the first bad field ("time_of_day_h", ...).
  Status Validate() const;
  bool changes_anything() const;
};

// Compiles `world_file` alone and applies the options to it: the check a
// loader makes before any run (the sun light and the ground's materials live
// in the world file). Errors as ApplyEnvironment's, or the world's own.
Status CheckEnvironmentForWorld(const EnvironmentOptions& options,
                                const std::filesystem::path& world_file);

namespace internal {
// Applies the options to a compiled model before any renderer context is
// made from it (textures are uploaded then). The sun is the directional light
// named "sun", else the first directional light. Errors name the option and
// what the world lacks (no directional light, no such material).
Status ApplyEnvironment(const EnvironmentOptions& options, mjModel_* m);
}  // namespace internal

}  // namespace uavtb::sim
