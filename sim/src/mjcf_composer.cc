#include "uavtb/sim/mjcf_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "uavtb/sim/airframes.h"

namespace uavtb::sim::internal {
namespace {

// Smallest offscreen buffer we ask for; MuJoCo's own default is 640 x 480, but
// a scenario without cameras should not pay for it.
constexpr int kMinOffscreenSize = 64;

// Nine significant digits round-trip the values we write (sizes, poses).
std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string Vec(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

// MuJoCo order: w x y z.
std::string QuatText(const Quat& q) {
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

std::string RgbaText(const Vec3& rgb) { return Vec(rgb) + " 1"; }

// XML comments may not contain "--"; file names could.
std::string CommentSafe(std::string text) {
  for (size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) {
    text.replace(at, 2, "- -");
  }
  return text;
}

bool IsValidName(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

// `where` names the object: "vehicle 'leader'", "actor 'target'".
Status ValidateSkin(const std::optional<AirframeSkin>& skin, const std::string& where) {
  if (!skin) return Status::Ok();
  if (FindAirframe(skin->class_name) == nullptr) {
    return Status::Error(where + ": unknown airframe class '" + skin->class_name + "'");
  }
  if (!(std::isfinite(skin->size_m) && skin->size_m >= 0.0)) {
    return Status::Error(where + ": airframe size_m must be >= 0 (0: native size)");
  }
  return Status::Ok();
}

Status ValidateActor(const ActorSpec& a) {
  static const std::set<std::string> kShapes = {"box", "sphere", "cylinder", "capsule"};
  const std::string where = "actor '" + a.name + "'";
  if (Status s = ValidateSkin(a.airframe, where); !s.ok()) return s;
  if (!kShapes.count(a.shape)) {
    return Status::Error(where + ": unknown shape '" + a.shape +
                         "' (box | sphere | cylinder | capsule)");
  }
  const int used = a.shape == "box" ? 3 : a.shape == "sphere" ? 1 : 2;  // see ActorXml
  if (!a.airframe && a.size.head(used).minCoeff() <= 0.0) {
    return Status::Error(where + ": size must be > 0");
  }
  if (a.times_s.empty() || a.times_s.size() != a.positions.size()) {
    return Status::Error(where + ": times_s and positions must be non-empty and of equal length");
  }
  if (a.times_s[0] != 0.0) return Status::Error(where + ": times_s[0] must be 0");
  for (size_t i = 1; i < a.times_s.size(); ++i) {
    if (!(a.times_s[i] > a.times_s[i - 1])) {
      return Status::Error(where + ": times_s must be strictly increasing");
    }
  }
  if (!a.rpy_deg.empty() && a.rpy_deg.size() != a.times_s.size()) {
    return Status::Error(where + ": rpy_deg must be empty or have one entry per path point");
  }
  for (const Vec3& rpy : a.rpy_deg) {
    if (!rpy.allFinite()) return Status::Error(where + ": rpy_deg must be finite");
  }
  if (!a.texture.empty() &&
      std::find(std::begin(kActorTextures), std::end(kActorTextures), a.texture) ==
          std::end(kActorTextures)) {
    std::string known;
    for (std::string_view t : kActorTextures) known += (known.empty() ? "" : " | ") + std::string(t);
    return Status::Error(where + ": unknown texture '" + a.texture + "' (" + known + ")");
  }
  if (a.temperature_k && !(std::isfinite(*a.temperature_k) && *a.temperature_k > 0.0)) {
    return Status::Error(where + ": temperature_k must be > 0");
  }
  return Status::Ok();
}

// `owner` starts the messages: "vehicle 'follower', camera", "world camera".
Status ValidateCameras(const std::vector<CameraMount>& mounts, const std::string& owner) {
  std::set<std::string> names;
  for (const CameraMount& c : mounts) {
    const std::string where = owner + " '" + c.name + "': ";
    if (!IsValidName(c.name)) return Status::Error(where + "name must be [A-Za-z0-9_.-]+");
    if (!names.insert(c.name).second) return Status::Error(where + "duplicate name");
    if (c.width <= 0 || c.height <= 0) return Status::Error(where + "width/height must be > 0");
    if (!(c.fovy_deg > 0.0 && c.fovy_deg < 180.0)) {
      return Status::Error(where + "fovy_deg must be in (0, 180)");
    }
  }
  return Status::Ok();
}

Status ValidateVehicle(const VehicleSpec& v) {
  if (v.type != "quadrotor") {
    return Status::Error("vehicle '" + v.name + "': unknown type '" + v.type + "' (quadrotor)");
  }
  if (Status s = ValidateCameras(v.cameras, "vehicle '" + v.name + "', camera"); !s.ok()) return s;
  if (Status s = ValidateSkin(v.airframe, "vehicle '" + v.name + "'"); !s.ok()) return s;
  const QuadrotorParams& p = v.params;
  if (p.mass_kg <= 0 || p.arm_m <= 0 || p.rotor_radius_m <= 0 || p.thrust_max_n <= 0 ||
      p.motor_tau_s <= 0 || p.yaw_moment_coeff_m <= 0 || p.ixx <= 0 || p.iyy <= 0 || p.izz <= 0 ||
      p.drag_linear < 0 || p.drag_quadratic < 0) {
    return Status::Error("vehicle '" + v.name + "': quadrotor parameters must be positive");
  }
  return Status::Ok();
}

// Removes every span from a "{{visual_begin}}" to the next "{{visual_end}}".
StatusOr<std::string> DropVisualSpans(std::string text, const std::string& template_file) {
  static const std::string kBegin = "{{visual_begin}}", kEnd = "{{visual_end}}";
  if (text.find(kBegin) == std::string::npos) {
    return Status::Error(template_file + ": a vehicle with an airframe needs " + kBegin + " ... " +
                         kEnd + " around the template's visual geoms");
  }
  for (size_t at = text.find(kBegin); at != std::string::npos; at = text.find(kBegin, at)) {
    const size_t end = text.find(kEnd, at);
    if (end == std::string::npos) {
      return Status::Error(template_file + ": " + kBegin + " without a following " + kEnd);
    }
    text.erase(at, end + kEnd.size() - at);
  }
  if (text.find(kEnd) != std::string::npos) {
    return Status::Error(template_file + ": " + kEnd + " without a preceding " + kBegin);
  }
  return text;
}

// The template text `vehicle` is stamped from: with an airframe, its visual
// spans dropped and an {{airframe}} placeholder required.
StatusOr<std::string> VehicleTemplate(const std::string& template_inner, const VehicleSpec& vehicle,
                                      const std::string& template_file) {
  if (!vehicle.airframe) return template_inner;
  StatusOr<std::string> dropped = DropVisualSpans(template_inner, template_file);
  if (dropped.ok() && dropped.value().find("{{airframe}}") == std::string::npos) {
    return Status::Error(template_file +
                         ": a vehicle with an airframe needs an {{airframe}} placeholder in the "
                         "root body");
  }
  return dropped;
}

// The airframe's own parameters, scaled so that its largest extent is size_m.
AirframeParams SkinParams(const AirframeSkin& skin) {
  AirframeParams params = FindAirframe(skin.class_name)->params;
  if (skin.size_m > 0.0) params.scale *= skin.size_m / AirframeExtent(params).maxCoeff();
  return params;
}

std::string SkinPrefix(const std::string& object) { return object + "/airframe"; }

// The airframe body, fixed to its parent body's origin. The explicit zero
// inertial keeps the geoms' default density out of the parent's mass.
std::string SkinBodyXml(const std::string& object, const AirframeSkin& skin) {
  return AirframeBodyMjcf(SkinParams(skin), SkinPrefix(object), "",
                          "<inertial pos=\"0 0 0\" mass=\"0\" diaginertia=\"0 0 0\"/>");
}

// The airframe's materials (`rgb` on "body") and infrared temperatures.
std::string SkinSectionsXml(const std::string& object, const AirframeSkin& skin, const Vec3& rgb) {
  AirframeLivery livery;
  livery.body_rgba << rgb, 1.0;
  return AirframeAssetsMjcf(SkinPrefix(object), livery) +
         AirframeCustomMjcf(SkinParams(skin), SkinPrefix(object));
}

// Replaces every "{{key}}" of `text` by its value.
std::string Substitute(std::string text,
                       const std::vector<std::pair<std::string, std::string>>& kv) {
  for (const auto& [key, value] : kv) {
    const std::string token = "{{" + key + "}}";
    for (size_t at = text.find(token); at != std::string::npos;
         at = text.find(token, at + value.size())) {
      text.replace(at, token.size(), value);
    }
  }
  return text;
}

}  // namespace

Status ValidateWorldSpec(const WorldSpec& spec) {
  if (!(spec.timestep_s > 0.0)) return Status::Error("timestep_s must be > 0");
  if (spec.msaa_samples && (*spec.msaa_samples < 0 || *spec.msaa_samples > 16)) {
    return Status::Error("msaa_samples must be in [0, 16]");
  }
  std::set<std::string> names;  // vehicles and actors share the label namespace
  auto check_name = [&names](const std::string& kind, const std::string& name) {
    if (!IsValidName(name)) {
      return Status::Error(kind + " name '" + name + "' must be [A-Za-z0-9_.-]+");
    }
    if (name == kWorldCameraOwner) {
      return Status::Error(kind + " name '" + name + "' is reserved (world cameras are named '" +
                           kWorldCameraOwner + "/<camera>')");
    }
    if (!names.insert(name).second) return Status::Error("duplicate object name '" + name + "'");
    return Status::Ok();
  };
  for (const VehicleSpec& v : spec.vehicles) {
    if (Status s = check_name("vehicle", v.name); !s.ok()) return s;
    if (Status s = ValidateVehicle(v); !s.ok()) return s;
  }
  for (const ActorSpec& a : spec.actors) {
    if (Status s = check_name("actor", a.name); !s.ok()) return s;
    if (Status s = ValidateActor(a); !s.ok()) return s;
  }
  return ValidateCameras(spec.world_cameras, "world camera");
}

StatusOr<std::string> ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Status::Error(path.string() + ": file not found");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Status::Error(path.string() + ": cannot read file");
  return text.str();
}

StatusOr<std::string> MujocoInnerContent(const std::string& xml, const std::string& file) {
  size_t at = 0;
  // Skip whitespace, the XML declaration and comments before the root element.
  for (;;) {
    at = xml.find_first_not_of(" \t\r\n", at);
    if (at == std::string::npos) break;
    if (xml.compare(at, 2, "<?") == 0) {
      at = xml.find("?>", at);
      if (at != std::string::npos) at += 2;
    } else if (xml.compare(at, 4, "<!--") == 0) {
      at = xml.find("-->", at);
      if (at != std::string::npos) at += 3;
    } else {
      break;
    }
    if (at == std::string::npos) break;
  }
  const bool root_follows = at != std::string::npos && xml.compare(at, 7, "<mujoco") == 0 &&
                            at + 7 < xml.size() &&
                            std::string(" \t\r\n>/").find(xml[at + 7]) != std::string::npos;
  if (!root_follows) return Status::Error(file + ": the root element must be <mujoco>");
  const size_t tag_end = xml.find('>', at);
  if (tag_end == std::string::npos) return Status::Error(file + ": unterminated <mujoco> tag");
  if (xml[tag_end - 1] == '/') return std::string();  // <mujoco/>: no content
  const size_t close = xml.rfind("</mujoco>");
  if (close == std::string::npos || close < tag_end) {
    return Status::Error(file + ": missing </mujoco>");
  }
  return xml.substr(tag_end + 1, close - tag_end - 1);
}

std::string CameraXml(const std::string& vehicle, const CameraMount& mount) {
  return "<camera name=\"" + vehicle + "/" + mount.name + "\" pos=\"" + Vec(mount.pos_body) +
         "\" quat=\"" + QuatText(CameraQuatInBody(mount.rpy_deg)) + "\" fovy=\"" +
         Num(mount.fovy_deg) + "\"/>";
}

StatusOr<std::string> StampVehicle(const std::string& template_inner, const VehicleSpec& vehicle,
                                   const std::string& template_file) {
  const QuadrotorParams& p = vehicle.params;
  std::string cameras;
  for (const CameraMount& mount : vehicle.cameras) {
    cameras += CameraXml(vehicle.name, mount) + "\n      ";
  }
  const Quat q_world_body(Eigen::AngleAxisd(vehicle.start_yaw_rad, Vec3::UnitZ()));
  const double rotor_offset_m = p.arm_m / std::sqrt(2.0);
  StatusOr<std::string> inner = VehicleTemplate(template_inner, vehicle, template_file);
  if (!inner.ok()) return inner.status();
  const std::string airframe =
      vehicle.airframe ? SkinBodyXml(vehicle.name, *vehicle.airframe) : std::string();
  // MuJoCo draws geom groups 0-2 by default; 3 hides the colliding geoms
  // inside the airframe without changing what they collide with.
  const std::string collision_group = vehicle.airframe ? "3" : "0";
  std::string text =
      Substitute(inner.value(), {{"name", vehicle.name},
                                 {"pos", Vec(vehicle.start_pos)},
                                 {"quat", QuatText(q_world_body)},
                                 {"livery", RgbaText(vehicle.livery_rgb)},
                                 {"mass", Num(p.mass_kg)},
                                 {"inertia", Num(p.ixx) + " " + Num(p.iyy) + " " + Num(p.izz)},
                                 {"rx", Num(rotor_offset_m)},
                                 {"ry", Num(rotor_offset_m)},
                                 {"rotor_radius", Num(p.rotor_radius_m)},
                                 {"thrust_max", Num(p.thrust_max_n)},
                                 {"motor_tau", Num(p.motor_tau_s)},
                                 {"k", Num(p.yaw_moment_coeff_m)},
                                 {"cameras", cameras},
                                 {"visual_begin", ""},
                                 {"visual_end", ""},
                                 {"airframe", airframe},
                                 {"collision_group", collision_group}});
  if (const size_t left = text.find("{{"); left != std::string::npos) {
    const size_t end = text.find("}}", left);
    return Status::Error(template_file + ": unknown placeholder '" +
                         text.substr(left, end == std::string::npos ? 12 : end + 2 - left) + "'");
  }
  return text;
}

Quat ActorOrientation(const ActorSpec& actor, size_t point) {
  if (actor.rpy_deg.empty()) return Quat::Identity();
  return Quat(CameraMountRotation(actor.rpy_deg[point])).normalized();
}

std::string ActorMaterial(const std::string& texture) { return "uavtb_actor_" + texture; }

std::string ActorXml(const ActorSpec& actor) {
  // Actors are scripted, not simulated: they take no part in contacts, so a
  // vehicle flying through one is a scenario error the metrics see, not a crash.
  std::string xml = "  <body name=\"" + actor.name + "\" mocap=\"true\" pos=\"" +
                    Vec(actor.positions[0]) + "\" quat=\"" + QuatText(ActorOrientation(actor, 0)) +
                    "\">\n";
  if (actor.airframe) return xml + SkinBodyXml(actor.name, *actor.airframe) + "  </body>\n";
  // size: box half-extents; sphere radius; cylinder/capsule radius and half-length.
  std::string size;
  if (actor.shape == "box") {
    size = Vec(actor.size);
  } else if (actor.shape == "sphere") {
    size = Num(actor.size.x());
  } else {
    size = Num(actor.size.x()) + " " + Num(actor.size.y());
  }
  const std::string material =
      actor.texture.empty() ? "" : " material=\"" + ActorMaterial(actor.texture) + "\"";
  return xml + "    <geom name=\"" + actor.name + "/geom\" type=\"" + actor.shape + "\" size=\"" +
         size + "\"" + material + " rgba=\"" + RgbaText(actor.rgb) +
         "\" contype=\"0\" conaffinity=\"0\"/>\n  </body>\n";
}

// The actor textures (ActorSpec::texture), grey so the geom's rgba tints
// them: cube maps of random marks, as the worlds' ground textures.
// Each name of kActorTextures has its attributes here (a test checks).
std::string ActorTexturesXml(const std::vector<ActorSpec>& actors) {
  static const std::vector<std::pair<std::string, std::string>> kTextures = {
      {"tiles",
       "builtin=\"checker\" rgb1=\"1 1 1\" rgb2=\"0.82 0.82 0.82\" mark=\"random\" "
       "random=\"0.15\" markrgb=\"0.6 0.6 0.6\" width=\"64\" height=\"64\""},
      {"foliage",
       "builtin=\"flat\" rgb1=\"1 1 1\" mark=\"random\" random=\"0.35\" "
       "markrgb=\"0.55 0.55 0.55\" width=\"64\" height=\"64\""},
      {"grass",
       "builtin=\"flat\" rgb1=\"1 1 1\" mark=\"random\" random=\"0.2\" "
       "markrgb=\"0.8 0.8 0.8\" width=\"256\" height=\"256\""},
      {"gravel",
       "builtin=\"flat\" rgb1=\"1 1 1\" mark=\"random\" random=\"0.3\" "
       "markrgb=\"0.78 0.78 0.78\" width=\"128\" height=\"128\""},
  };
  std::string xml;
  for (const auto& [name, attributes] : kTextures) {
    const bool used = std::any_of(actors.begin(), actors.end(),
                                  [&](const ActorSpec& a) { return a.texture == name; });
    if (!used) continue;
    xml += "  <texture name=\"" + ActorMaterial(name) + "\" type=\"cube\" " + attributes +
           "/>\n  <material name=\"" + ActorMaterial(name) + "\" texture=\"" +
           ActorMaterial(name) + "\" specular=\"0.05\"/>\n";
  }
  return xml.empty() ? "" : "<asset>\n" + xml + "</asset>\n";
}

StatusOr<std::string> ComposeScenario(const WorldSpec& spec, const std::string& world_xml,
                                      const std::string& template_xml) {
  const std::string world_file = spec.world_file.string();
  const std::string template_file = spec.vehicle_template.string();
  StatusOr<std::string> world_inner = MujocoInnerContent(world_xml, world_file);
  if (!world_inner.ok()) return world_inner.status();
  StatusOr<std::string> template_inner = MujocoInnerContent(template_xml, template_file);
  if (!template_inner.ok()) return template_inner.status();

  int offwidth = kMinOffscreenSize, offheight = kMinOffscreenSize;
  auto cover = [&](const std::vector<CameraMount>& cameras) {
    for (const CameraMount& c : cameras) {
      offwidth = std::max(offwidth, c.width);
      offheight = std::max(offheight, c.height);
    }
  };
  for (const VehicleSpec& v : spec.vehicles) cover(v.cameras);
  cover(spec.world_cameras);

  // MuJoCo accepts repeated top-level sections; later attributes win, so the
  // scenario's timestep and buffer size override whatever the world says.
  std::string xml =
      "<mujoco model=\"scenario\">\n<!-- base world: " + CommentSafe(world_file) + " -->\n";
  xml += world_inner.value();
  xml += "\n<!-- composed by uavtb::sim -->\n";
  xml += "<option timestep=\"" + Num(spec.timestep_s) + "\"/>\n";
  xml += "<visual>\n  <global offwidth=\"" + std::to_string(offwidth) + "\" offheight=\"" +
         std::to_string(offheight) + "\"/>\n</visual>\n";
  for (const VehicleSpec& v : spec.vehicles) {
    StatusOr<std::string> stamped = StampVehicle(template_inner.value(), v, template_file);
    if (!stamped.ok()) return stamped.status();
    xml += "<!-- vehicle " + v.name + " from " + CommentSafe(template_file) + " -->\n" +
           stamped.value() + "\n";
    if (v.airframe) xml += SkinSectionsXml(v.name, *v.airframe, v.livery_rgb);
  }
  if (!spec.actors.empty()) {
    xml += ActorTexturesXml(spec.actors);
    xml += "<worldbody>\n";
    for (const ActorSpec& a : spec.actors) xml += ActorXml(a);
    xml += "</worldbody>\n";
    std::string temperatures;
    for (const ActorSpec& a : spec.actors) {
      if (a.airframe) xml += SkinSectionsXml(a.name, *a.airframe, a.rgb);
      if (a.temperature_k && !a.airframe) {
        temperatures += "  <numeric name=\"ir:geom:" + a.name + "/geom\" data=\"" +
                        Num(*a.temperature_k) + "\"/>\n";
      }
    }
    if (!temperatures.empty()) xml += "<custom>\n" + temperatures + "</custom>\n";
  }
  if (!spec.world_cameras.empty()) {
    xml += "<worldbody>\n";
    for (const CameraMount& c : spec.world_cameras) {
      xml += "  " + CameraXml(kWorldCameraOwner, c) + "\n";
    }
    xml += "</worldbody>\n";
  }
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace uavtb::sim::internal
