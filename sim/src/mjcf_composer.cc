#include "mjcf_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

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

Status ValidateActor(const ActorSpec& a) {
  static const std::set<std::string> kShapes = {"box", "sphere", "cylinder", "capsule"};
  if (!kShapes.count(a.shape)) {
    return Status::Error("actor '" + a.name + "': unknown shape '" + a.shape +
                         "' (box | sphere | cylinder | capsule)");
  }
  const int used = a.shape == "box" ? 3 : a.shape == "sphere" ? 1 : 2;  // see ActorXml
  if (a.size.head(used).minCoeff() <= 0.0) {
    return Status::Error("actor '" + a.name + "': size must be > 0");
  }
  if (a.times_s.empty() || a.times_s.size() != a.positions.size()) {
    return Status::Error("actor '" + a.name +
                         "': times_s and positions must be non-empty and of equal length");
  }
  if (a.times_s[0] != 0.0) return Status::Error("actor '" + a.name + "': times_s[0] must be 0");
  for (size_t i = 1; i < a.times_s.size(); ++i) {
    if (!(a.times_s[i] > a.times_s[i - 1])) {
      return Status::Error("actor '" + a.name + "': times_s must be strictly increasing");
    }
  }
  return Status::Ok();
}

Status ValidateVehicle(const VehicleSpec& v) {
  if (v.type != "quadrotor") {
    return Status::Error("vehicle '" + v.name + "': unknown type '" + v.type + "' (quadrotor)");
  }
  std::set<std::string> cameras;
  for (const CameraMount& c : v.cameras) {
    const std::string where = "vehicle '" + v.name + "', camera '" + c.name + "': ";
    if (!IsValidName(c.name)) return Status::Error(where + "name must be [A-Za-z0-9_.-]+");
    if (!cameras.insert(c.name).second) return Status::Error(where + "duplicate name");
    if (c.width <= 0 || c.height <= 0) return Status::Error(where + "width/height must be > 0");
    if (!(c.fovy_deg > 0.0 && c.fovy_deg < 180.0)) {
      return Status::Error(where + "fovy_deg must be in (0, 180)");
    }
  }
  const QuadrotorParams& p = v.params;
  if (p.mass_kg <= 0 || p.arm_m <= 0 || p.rotor_radius_m <= 0 || p.thrust_max_n <= 0 ||
      p.motor_tau_s <= 0 || p.yaw_moment_coeff_m <= 0 || p.ixx <= 0 || p.iyy <= 0 || p.izz <= 0 ||
      p.drag_linear < 0 || p.drag_quadratic < 0) {
    return Status::Error("vehicle '" + v.name + "': quadrotor parameters must be positive");
  }
  return Status::Ok();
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
  std::set<std::string> names;  // vehicles and actors share the label namespace
  for (const VehicleSpec& v : spec.vehicles) {
    if (!IsValidName(v.name)) {
      return Status::Error("vehicle name '" + v.name + "' must be [A-Za-z0-9_.-]+");
    }
    if (!names.insert(v.name).second)
      return Status::Error("duplicate object name '" + v.name + "'");
    if (Status s = ValidateVehicle(v); !s.ok()) return s;
  }
  for (const ActorSpec& a : spec.actors) {
    if (!IsValidName(a.name)) {
      return Status::Error("actor name '" + a.name + "' must be [A-Za-z0-9_.-]+");
    }
    if (!names.insert(a.name).second)
      return Status::Error("duplicate object name '" + a.name + "'");
    if (Status s = ValidateActor(a); !s.ok()) return s;
  }
  return Status::Ok();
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
  std::string text =
      Substitute(template_inner, {{"name", vehicle.name},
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
                                  {"cameras", cameras}});
  if (const size_t left = text.find("{{"); left != std::string::npos) {
    const size_t end = text.find("}}", left);
    return Status::Error(template_file + ": unknown placeholder '" +
                         text.substr(left, end == std::string::npos ? 12 : end + 2 - left) + "'");
  }
  return text;
}

std::string ActorXml(const ActorSpec& actor) {
  // size: box half-extents; sphere radius; cylinder/capsule radius and half-length.
  std::string size;
  if (actor.shape == "box") {
    size = Vec(actor.size);
  } else if (actor.shape == "sphere") {
    size = Num(actor.size.x());
  } else {
    size = Num(actor.size.x()) + " " + Num(actor.size.y());
  }
  // Actors are scripted, not simulated: they take no part in contacts, so a
  // vehicle flying through one is a scenario error the metrics see, not a crash.
  return "  <body name=\"" + actor.name + "\" mocap=\"true\" pos=\"" + Vec(actor.positions[0]) +
         "\">\n    <geom name=\"" + actor.name + "/geom\" type=\"" + actor.shape + "\" size=\"" +
         size + "\" rgba=\"" + RgbaText(actor.rgb) +
         "\" contype=\"0\" conaffinity=\"0\"/>\n  </body>\n";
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
  for (const VehicleSpec& v : spec.vehicles) {
    for (const CameraMount& c : v.cameras) {
      offwidth = std::max(offwidth, c.width);
      offheight = std::max(offheight, c.height);
    }
  }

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
  }
  if (!spec.actors.empty()) {
    xml += "<worldbody>\n";
    for (const ActorSpec& a : spec.actors) xml += ActorXml(a);
    xml += "</worldbody>\n";
  }
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace uavtb::sim::internal
