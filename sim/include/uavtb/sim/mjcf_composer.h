// Composition of one scenario MJCF from a base world, a vehicle template and
// actor descriptions (private to sim/). Pure text: no MuJoCo calls, so every
// piece can be tested on strings.
#pragma once

#include <filesystem>
#include <string>

#include "uavtb/core/status.h"
#include "uavtb/sim/world.h"

namespace uavtb::sim::internal {

// Checks what the composer relies on: names made of [A-Za-z0-9_.-] (they are
// pasted into XML attributes and '/' is the prefix separator), unique vehicle,
// actor, per-vehicle and world camera names, none named "world", sane camera
// sizes, actor paths with strictly increasing times starting at 0 and
// orientations for all points or none, known airframe classes.
Status ValidateWorldSpec(const WorldSpec& spec);

StatusOr<std::string> ReadTextFile(const std::filesystem::path& path);

// The text between the root <mujoco ...> start tag and </mujoco>, skipping a
// leading XML declaration and comments. `file` only names the source in errors.
StatusOr<std::string> MujocoInnerContent(const std::string& xml, const std::string& file);

// One <camera> element for a mount, named "<vehicle>/<camera>".
std::string CameraXml(const std::string& vehicle, const CameraMount& mount);

// The template's inner content with every {{placeholder}} of the vehicle
// substituted; an unknown placeholder is an error naming `template_file`.
// With an airframe, every span from {{visual_begin}} to the next
// {{visual_end}} is dropped, {{airframe}} (required) becomes the airframe's
// body and {{collision_group}} "3" (otherwise "0"); the airframe's <asset>
// and <custom> sections are not part of the result (ComposeScenario adds them).
StatusOr<std::string> StampVehicle(const std::string& template_inner, const VehicleSpec& vehicle,
                                   const std::string& template_file);

// Orientation of an actor at path point `point` (identity without rpy_deg).
Quat ActorOrientation(const ActorSpec& actor, size_t point);

// A mocap body for a scripted actor, at its first path point and orientation:
// one geom of its shape, or a child body with its airframe's geoms (whose
// <asset> and <custom> sections ComposeScenario adds).
std::string ActorXml(const ActorSpec& actor);

// The whole scenario document: <mujoco model="scenario">, the world's inner
// content, the timestep, the offscreen buffer size (largest vehicle or world
// camera, at least 64 x 64), the stamped vehicles, the actors, the airframes'
// materials and temperatures, and the world cameras.
StatusOr<std::string> ComposeScenario(const WorldSpec& spec, const std::string& world_xml,
                                      const std::string& template_xml);

}  // namespace uavtb::sim::internal
