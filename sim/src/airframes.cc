// Procedural airframes. Layout: primitives and their text (Builder), one
// builder per family group, the nominal size and the MJCF sections; the
// parameter checks are in airframe_validate.cc and the catalogue (data) in
// airframe_catalogue.cc.
#include "uavtb/sim/airframes.h"

#include "airframe_families.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <utility>

namespace uavtb::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kThicknessRatio = 0.08;  // wing and tail sections: thickness / chord

double Rad(double deg) { return deg * kPi / 180.0; }

// Six significant digits: a tenth of a millimetre on a 70 m airliner.
std::string Num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // no "6.12323e-17" from cos(90 deg)
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string Vec(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

enum class Shape { kBox, kEllipsoid, kSphere, kCapsule, kCylinder };
enum class Part { kBody, kWing, kRotor, kEngine };  // = material

const char* PartMaterial(Part part) {
  switch (part) {
    case Part::kBody:
      return "body";
    case Part::kWing:
      return "wing";
    case Part::kRotor:
      return "rotor";
    case Part::kEngine:
      return "engine";
  }
  return "body";
}

// MuJoCo sizes: box and ellipsoid half extents; sphere (radius); capsule and
// cylinder (radius, half length) along the geom's z axis.
struct Geom {
  std::string name;
  Shape shape = Shape::kBox;
  Part part = Part::kBody;
  Vec3 pos = Vec3::Zero();
  Quat quat = Quat::Identity();
  Vec3 size = Vec3::Zero();
};

// Half extents along the body axes of a geom's bounding box (exact).
Vec3 HalfExtent(const Geom& g) {
  const Mat3 R = g.quat.toRotationMatrix();
  const Vec3 axis = R.col(2);
  switch (g.shape) {
    case Shape::kBox:
      return R.cwiseAbs() * g.size;
    case Shape::kEllipsoid:
      return (R * g.size.asDiagonal()).rowwise().norm();
    case Shape::kSphere:
      return Vec3::Constant(g.size.x());
    case Shape::kCapsule:
      return axis.cwiseAbs() * g.size.y() + Vec3::Constant(g.size.x());
    case Shape::kCylinder: {
      Vec3 h;
      for (int i = 0; i < 3; ++i) {
        h[i] = std::abs(axis[i]) * g.size.y() +
               g.size.x() * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      return h;
    }
  }
  return Vec3::Zero();
}

// A wing, tail or fin panel: tapered linearly from the root to the tip chord,
// its leading edge swept back by sweep_deg, the whole panel rolled about the
// x axis by dihedral_deg (90: a fin pointing up). side +1 builds towards +y
// (left), -1 the mirror image.
struct PanelSpec {
  Vec3 root_le = Vec3::Zero();
  double length = 1.0;  // root to tip, in the panel's plane
  double root_chord = 1.0;
  double tip_chord = 1.0;
  double sweep_deg = 0.0;
  double dihedral_deg = 0.0;
  int side = 1;
};

double PanelChord(const PanelSpec& p, double s) {
  return p.root_chord + (p.tip_chord - p.root_chord) * s / p.length;
}

// The point a fraction f of the local chord behind the leading edge, at a
// distance s from the root.
Vec3 PanelPoint(const PanelSpec& p, double s, double f) {
  const Eigen::AngleAxisd roll(p.side * Rad(p.dihedral_deg), Vec3::UnitX());
  const Vec3 planform(-s * std::tan(Rad(p.sweep_deg)) - f * PanelChord(p, s), p.side * s, 0.0);
  return p.root_le + roll * planform;
}

// x of the root leading edge that puts a panel's aftmost point at x_end.
double RootLeForTrailingEdge(double x_end, double length, double root_chord, double tip_chord,
                             double sweep_deg) {
  return x_end + std::max(root_chord, length * std::tan(Rad(sweep_deg)) + tip_chord);
}

// Blade directions of a rotor: angle 0 is the rotor's e1 axis (see Rotor).
// Odd counts start with a blade at 0, even counts half a pitch off, so every
// rotor is mirror-symmetric about e1.
double BladeAngle(int blades, int k, double phase_rad) {
  const double start = blades % 2 == 0 ? kPi / blades : 0.0;
  return start + phase_rad + 2.0 * kPi * k / blades;
}

// Extremes of cos and |sin| over the blade tips (a disc: -1, 1, 1).
struct BladeRange {
  double min_cos = -1.0, max_cos = 1.0, max_sin = 1.0;
};
BladeRange BladeTips(int blades, double phase_rad) {
  if (blades == 0) return {};
  BladeRange r{1.0, -1.0, 0.0};
  for (int k = 0; k < blades; ++k) {
    const double a = BladeAngle(blades, k, phase_rad);
    r.min_cos = std::min(r.min_cos, std::cos(a));
    r.max_cos = std::max(r.max_cos, std::cos(a));
    r.max_sin = std::max(r.max_sin, std::abs(std::sin(a)));
  }
  return r;
}

class Builder {
 public:
  void Box(const std::string& base, Part part, const Vec3& pos, const Vec3& half,
           const Quat& quat = Quat::Identity()) {
    Add(base, Shape::kBox, part, pos, half, quat);
  }
  void Ellipsoid(const std::string& base, Part part, const Vec3& pos, const Vec3& semi,
                 const Quat& quat = Quat::Identity()) {
    Add(base, Shape::kEllipsoid, part, pos, semi, quat);
  }
  void Sphere(const std::string& base, Part part, const Vec3& pos, double radius) {
    Add(base, Shape::kSphere, part, pos, Vec3(radius, 0, 0), Quat::Identity());
  }
  // Axis from a to b, flat (cylinder) or round (capsule) ends beyond them.
  void Capsule(const std::string& base, Part part, const Vec3& a, const Vec3& b, double radius) {
    Segment(base, Shape::kCapsule, part, a, b, radius);
  }
  void Cylinder(const std::string& base, Part part, const Vec3& a, const Vec3& b, double radius) {
    Segment(base, Shape::kCylinder, part, a, b, radius);
  }
  // A capsule along x whose rounded ends reach x_front and x_rear.
  void CapsuleX(const std::string& base, Part part, double x_front, double x_rear, double y,
                double z, double radius) {
    Capsule(base, part, Vec3(x_front - radius, y, z), Vec3(x_rear + radius, y, z), radius);
  }

  // A grid of boxes: n spanwise segments (more where the taper is strong) by
  // m chordwise strips (more where the panel is swept and short). Each box
  // follows the line of constant chord fraction through its centre, so the
  // leading and trailing edges stay straight. A rotated box's ends are not
  // streamwise: root boxes reach past the root so that no notch opens at the
  // apex, tip boxes stop short so that no corner sticks out beyond the tip;
  // the chordwise split keeps both errors small.
  void Panel(const std::string& base, const PanelSpec& p) {
    const double mean_chord = 0.5 * (p.root_chord + p.tip_chord);
    const double taper_slope = (p.root_chord - p.tip_chord) / p.length;
    auto sweep_at = [&](double f) {  // of the line at chord fraction f
      return std::atan(std::tan(Rad(p.sweep_deg)) - f * taper_slope);
    };
    auto reach = [](double width, double lam) {  // spanwise reach of a box corner
      return 0.5 * width * std::cos(lam) * std::abs(std::sin(lam));
    };
    const int n = std::clamp(
        2 + static_cast<int>(std::ceil(std::abs(p.root_chord - p.tip_chord) / (0.25 * mean_chord))),
        2, 5);
    const double worst =
        std::max(reach(p.root_chord, sweep_at(0.0)), reach(p.root_chord, sweep_at(1.0)));
    const int m = std::clamp(static_cast<int>(std::ceil(4.0 * worst * n / p.length)), 1, 5);
    const Quat roll(Eigen::AngleAxisd(p.side * Rad(p.dihedral_deg), Vec3::UnitX()));
    for (int j = 0; j < m; ++j) {
      const double f = (j + 0.5) / m, lam = sweep_at(f);
      for (int k = 0; k < n; ++k) {
        double s_a = p.length * k / n, s_b = p.length * (k + 1) / n;
        const double corner = reach(PanelChord(p, 0.5 * (s_a + s_b)) / m, lam);
        if (k == 0) s_a -= corner;
        if (k == n - 1) s_b -= std::min(corner, 0.5 * (s_b - s_a));
        const double s_c = 0.5 * (s_a + s_b), chord = PanelChord(p, s_c);
        const Vec3 half(0.5 * chord / m * std::cos(lam), 0.5 * (s_b - s_a) / std::cos(lam),
                        0.5 * kThicknessRatio * chord);
        const Quat q = roll * Quat(Eigen::AngleAxisd(p.side * lam, Vec3::UnitZ()));
        Box(base, Part::kWing, PanelPoint(p, s_c, f), half, q);
      }
    }
  }

  // A rotor in the plane normal to `axis`: a thin disc (blades 0) or a hub and
  // blades. e1, the direction of blade angle 0, is body x projected onto the
  // rotor plane (body -z for a rotor facing forward); e2 = axis x e1.
  void Rotor(const Vec3& centre, const Vec3& axis, double radius, int blades,
             double phase_rad = 0.0) {
    const Vec3 a = axis.normalized();
    Vec3 e1 = Vec3::UnitX() - a.x() * a;
    e1 = e1.norm() < 1e-6 ? Vec3(-Vec3::UnitZ()) : Vec3(e1.normalized());
    const Vec3 e2 = a.cross(e1);
    const double half_thick = std::max(0.003, 0.012 * radius);
    if (blades == 0) {
      Cylinder("rotor", Part::kRotor, centre - half_thick * a, centre + half_thick * a, radius);
      return;
    }
    Cylinder("hub", Part::kRotor, centre - 2 * half_thick * a, centre + 2 * half_thick * a,
             0.08 * radius);
    for (int k = 0; k < blades; ++k) {
      const double angle = BladeAngle(blades, k, phase_rad);
      const Vec3 d = std::cos(angle) * e1 + std::sin(angle) * e2;
      Mat3 R;
      R.col(0) = d;
      R.col(1) = a.cross(d);
      R.col(2) = a;
      Box("blade", Part::kRotor, centre + 0.5 * radius * d,
          Vec3(0.5 * radius, 0.035 * radius, half_thick), Quat(R));
    }
  }

  // Moves the airframe so that its bounding box is centred on the origin.
  void Centre() {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Geom& g : geoms_) {
      const Vec3 h = HalfExtent(g);
      lo = lo.cwiseMin(g.pos - h);
      hi = hi.cwiseMax(g.pos + h);
    }
    const Vec3 centre = 0.5 * (lo + hi);
    for (Geom& g : geoms_) g.pos -= centre;
  }

  const std::vector<Geom>& geoms() const { return geoms_; }

 private:
  void Add(const std::string& base, Shape shape, Part part, const Vec3& pos, const Vec3& size,
           const Quat& quat) {
    geoms_.push_back(
        {base + std::to_string(count_[base]++), shape, part, pos, quat.normalized(), size});
  }
  void Segment(const std::string& base, Shape shape, Part part, const Vec3& a, const Vec3& b,
               double radius) {
    const Vec3 d = b - a;  // validated parameters never make it zero
    Add(base, shape, part, 0.5 * (a + b), Vec3(radius, 0.5 * d.norm(), 0),
        Quat::FromTwoVectors(Vec3::UnitZ(), d));
  }

  std::vector<Geom> geoms_;
  std::map<std::string, int> count_;
};

// ---------------------------------------------------------------------------
// Multirotors: hub, arms, motors, rotors, gear.

int ArmCount(const AirframeParams& p) { return p.coaxial ? p.rotor_count / 2 : p.rotor_count; }

Vec3 ArmTip(const AirframeParams& p, int i) {
  const int arms = ArmCount(p);
  const double angle = kPi / arms + 2.0 * kPi * i / arms;
  return Vec3(p.arm_stretch * p.arm_length_m * std::cos(angle), p.arm_length_m * std::sin(angle),
              0.0);
}

// Rotorcraft gear below z_bottom: skids along x at +-y_skid, or legs.
void AddSkids(Builder& b, double x_front, double x_rear, double y_skid, double z_bottom,
              double height, double radius) {
  const double z = z_bottom - height;
  for (int side : {+1, -1}) {
    b.Capsule("skid", Part::kBody, Vec3(x_front, side * y_skid, z), Vec3(x_rear, side * y_skid, z),
              radius);
    for (double f : {0.25, 0.75}) {
      const double x = x_front + f * (x_rear - x_front);
      b.Capsule("strut", Part::kBody, Vec3(x, side * 0.6 * y_skid, z_bottom + 0.2 * height),
                Vec3(x, side * y_skid, z), 0.7 * radius);
    }
  }
}

void AddLegs(Builder& b, const std::vector<Vec2>& feet_xy, double z_top, double z_foot,
             double radius) {
  for (const Vec2& f : feet_xy) {
    b.Capsule("leg", Part::kBody, Vec3(f.x(), f.y(), z_top), Vec3(f.x(), f.y(), z_foot), radius);
    b.Sphere("foot", Part::kBody, Vec3(f.x(), f.y(), z_foot), 2.0 * radius);
  }
}

void BuildMultirotor(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m, R = p.rotor_radius_m;
  b.Ellipsoid("hub", Part::kBody, Vec3::Zero(), Vec3(0.5 * L, r, 0.5 * r));
  b.Box("battery", Part::kBody, Vec3(0, 0, -0.6 * r), Vec3(0.35 * L, 0.6 * r, 0.2 * r));
  const double motor_h = 0.2 * R, half_thick = std::max(0.003, 0.012 * R);
  for (int i = 0; i < ArmCount(p); ++i) {
    const Vec3 tip = ArmTip(p, i);
    b.Capsule("arm", Part::kBody, Vec3::Zero(), tip, 0.05 * p.arm_length_m);
    for (int level : {+1, -1}) {
      if (level < 0 && !p.coaxial) break;
      b.Cylinder("motor", Part::kEngine, tip, tip + Vec3(0, 0, level * motor_h), 0.16 * R);
      b.Rotor(tip + Vec3(0, 0, level * (motor_h + half_thick)), Vec3::UnitZ(), R, p.blade_count,
              level < 0 ? kPi / std::max(p.blade_count, 1) : 0.0);
    }
  }
  const double z_bottom = -0.8 * r;
  if (p.gear == LandingGear::kSkids) {
    AddSkids(b, 0.5 * L + 0.3 * p.gear_height_m, -0.5 * L - 0.3 * p.gear_height_m,
             r + 0.35 * p.gear_height_m, z_bottom, p.gear_height_m, 0.12 * r);
  } else if (p.gear == LandingGear::kLegs) {
    const double d = 0.35 * p.arm_length_m;
    AddLegs(b,
            {Vec2(d * p.arm_stretch, d), Vec2(-d * p.arm_stretch, d), Vec2(-d * p.arm_stretch, -d),
             Vec2(d * p.arm_stretch, -d)},
            0.0, z_bottom - p.gear_height_m, 0.025 * p.arm_length_m);
  }
}

// ---------------------------------------------------------------------------
// Helicopters: cabin pod, tail boom, main rotor(s), tail rotor or fins.

struct HeliLayout {
  double cabin_semi = 0, cabin_x = 0, mast_x = 0, rotor_z = 0;
};
HeliLayout LayoutHelicopter(const AirframeParams& p) {
  HeliLayout h;
  h.cabin_semi = 0.5 * p.pod_fraction * p.fuselage_length_m;
  h.cabin_x = 0.5 * p.fuselage_length_m - h.cabin_semi;
  h.mast_x = h.cabin_x - 0.1 * h.cabin_semi;
  h.rotor_z = 1.55 * p.fuselage_radius_m;
  return h;
}

// Helicopter and coaxial rotor phases: the upper rotor of a coaxial pair sits
// half a blade pitch off the lower one.
double UpperRotorPhase(const AirframeParams& p) { return kPi / p.blade_count; }
double CoaxialGap(const AirframeParams& p) { return 0.15 * p.rotor_radius_m; }

void AddHelicopterGear(const AirframeParams& p, Builder& b, double x_c, double semi, double r) {
  if (p.gear == LandingGear::kSkids) {
    AddSkids(b, x_c + 0.8 * semi, x_c - 0.9 * semi, 0.95 * r, -1.2 * r, p.gear_height_m, 0.06 * r);
  } else if (p.gear == LandingGear::kLegs) {
    AddLegs(b,
            {Vec2(x_c + 0.6 * semi, 0), Vec2(x_c - 0.4 * semi, 0.9 * r),
             Vec2(x_c - 0.4 * semi, -0.9 * r)},
            -0.8 * r, -1.2 * r - p.gear_height_m, 0.06 * r);
  }
}

void AddTurbines(const AirframeParams& p, Builder& b, double x_front, double z) {
  for (int k = 0; k < p.engine_count; ++k) {
    const double y = (k - 0.5 * (p.engine_count - 1)) * 2.1 * p.engine_radius_m;
    b.CapsuleX("engine", Part::kEngine, x_front, x_front - p.engine_length_m, y, z,
               p.engine_radius_m);
  }
}

// Tandem rotors at +-(L/2 - R/4), the rear one on a taller pylon.
double TandemRotorX(const AirframeParams& p) {
  return 0.5 * p.fuselage_length_m - 0.25 * p.rotor_radius_m;
}

void BuildTandem(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m, R = p.rotor_radius_m;
  const double x_rotor = TandemRotorX(p);
  b.CapsuleX("fuselage", Part::kBody, 0.5 * L, -0.5 * L, 0, 0, r);
  b.Box("pylon", Part::kBody, Vec3(x_rotor, 0, 1.05 * r), Vec3(0.06 * L, 0.3 * r, 0.3 * r));
  b.Box("pylon", Part::kBody, Vec3(-x_rotor, 0, 1.4 * r), Vec3(0.1 * L, 0.3 * r, 0.65 * r));
  b.Rotor(Vec3(x_rotor, 0, 1.4 * r), Vec3::UnitZ(), R, p.blade_count);
  b.Rotor(Vec3(-x_rotor, 0, 2.1 * r), Vec3::UnitZ(), R, p.blade_count, UpperRotorPhase(p));
  for (int k = 0; k < p.engine_count; ++k) {
    const double y = (k % 2 == 0 ? 1.0 : -1.0) * (0.3 * r + 1.1 * p.engine_radius_m);
    b.CapsuleX("engine", Part::kEngine, -x_rotor + 0.5 * p.engine_length_m,
               -x_rotor - 0.5 * p.engine_length_m, y, 1.3 * r, p.engine_radius_m);
  }
  if (p.gear == LandingGear::kLegs) {
    AddLegs(b,
            {Vec2(0.3 * L, 0.7 * r), Vec2(0.3 * L, -0.7 * r), Vec2(-0.3 * L, 0.7 * r),
             Vec2(-0.3 * L, -0.7 * r)},
            -0.7 * r, -r - p.gear_height_m, 0.06 * r);
  } else if (p.gear == LandingGear::kSkids) {
    AddSkids(b, 0.4 * L, -0.4 * L, 0.9 * r, -r, p.gear_height_m, 0.06 * r);
  }
}

// ---------------------------------------------------------------------------
// Fuselage and tail surfaces (winged families, helicopters, airships).

double TailConeLength(const AirframeParams& p) { return 0.3 * p.fuselage_length_m; }
double NoseLength(const AirframeParams& p) {
  return p.nose_length_m > 0.0 ? p.nose_length_m : p.fuselage_radius_m;
}
double PodSemiLength(const AirframeParams& p) { return 0.5 * p.pod_fraction * p.fuselage_length_m; }

// Radius of the fuselage section at x (design frame: nose at +L/2).
double FuselageRadiusAt(const AirframeParams& p, double x) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m;
  if (L <= 0.0) return 0.0;
  auto ellipse = [](double radius, double u) {
    return radius * std::sqrt(std::max(0.0, 1 - u * u));
  };
  switch (p.fuselage_shape) {
    case FuselageShape::kCapsule:
      return ellipse(r, std::max({0.0, x - (0.5 * L - r), (-0.5 * L + r) - x}) / r);
    case FuselageShape::kEllipsoid:
      return ellipse(r, 2.0 * x / L);
    case FuselageShape::kTapered: {
      const double x_t = -0.5 * L + TailConeLength(p), x_n = 0.5 * L - NoseLength(p);
      if (x < x_t) return ellipse(r, (x - x_t) / TailConeLength(p));
      return x > x_n ? ellipse(r, (x - x_n) / NoseLength(p)) : r;
    }
    case FuselageShape::kPodAndBoom: {
      const double semi = PodSemiLength(p);
      return std::max(p.boom_radius_m, ellipse(r, (x - (0.5 * L - semi)) / semi));
    }
  }
  return r;
}

void AddFuselage(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m;
  if (L <= 0.0) return;
  switch (p.fuselage_shape) {
    case FuselageShape::kCapsule:
      b.CapsuleX("fuselage", Part::kBody, 0.5 * L, -0.5 * L, 0, 0, r);
      break;
    case FuselageShape::kEllipsoid:
      b.Ellipsoid("fuselage", Part::kBody, Vec3::Zero(), Vec3(0.5 * L, r, r));
      break;
    case FuselageShape::kTapered: {
      // Nose cone, straight cabin, and an ellipsoid whose rear half is the
      // tail cone (its front half hides inside the cabin); likewise the nose.
      const double x_t = -0.5 * L + TailConeLength(p), x_n = 0.5 * L - NoseLength(p);
      b.Ellipsoid("nose", Part::kBody, Vec3(x_n, 0, 0), Vec3(NoseLength(p), r, r));
      b.Cylinder("fuselage", Part::kBody, Vec3(x_n, 0, 0), Vec3(x_t, 0, 0), r);
      b.Ellipsoid("tail_cone", Part::kBody, Vec3(x_t, 0, 0), Vec3(TailConeLength(p), r, r));
      break;
    }
    case FuselageShape::kPodAndBoom: {
      const double semi = PodSemiLength(p), x_pod = 0.5 * L - semi;
      b.Ellipsoid("pod", Part::kBody, Vec3(x_pod, 0, 0), Vec3(semi, r, r));
      if (p.family != AirframeFamily::kTwinBoom) {
        b.Capsule("boom", Part::kBody, Vec3(x_pod, 0, 0), Vec3(-0.5 * L + p.boom_radius_m, 0, 0),
                  p.boom_radius_m);
      }
      break;
    }
  }
}

// Tail surfaces whose aftmost point is at x_end, roots at height z0 on the
// centre line. Tip chords are 0.6 of the root chords.
void AddTail(const AirframeParams& p, Builder& b, double x_end, double z0) {
  const double c = p.tail_chord_m, ct = 0.6 * c, lam = p.tail_sweep_deg, hf = p.fin_height_m;
  const double half = 0.5 * p.tail_span_m, t = std::tan(Rad(lam));
  const double fin_le = RootLeForTrailingEdge(x_end, hf, c, ct, lam);
  const double stab_le = RootLeForTrailingEdge(x_end, half, c, ct, lam);
  auto stabilisers = [&](double le, double z, double root) {
    for (int side : {+1, -1})
      b.Panel("stabiliser", {Vec3(le, 0, z), half, root, 0.6 * root, lam, 0.0, side});
  };
  auto fin = [&](double le) { b.Panel("fin", {Vec3(le, 0, z0), hf, c, ct, lam, 90.0, 1}); };
  switch (p.tail_type) {
    case TailType::kNone:
      break;
    case TailType::kFin:
      fin(fin_le);
      break;
    case TailType::kConventional:
      stabilisers(stab_le, z0, c);
      fin(fin_le);
      break;
    case TailType::kTTail: {
      // The stabiliser (root chord = fin tip chord) rides the fin tip.
      const double le = std::max(fin_le, x_end + hf * t + std::max(ct, half * t + 0.6 * ct));
      fin(le);
      stabilisers(le - hf * t, z0 + hf, ct);
      break;
    }
    case TailType::kVTail: {
      const double len = half / std::cos(Rad(p.tail_dihedral_deg));
      const double le = RootLeForTrailingEdge(x_end, len, c, ct, lam);
      for (int side : {+1, -1}) {
        b.Panel("ruddervator", {Vec3(le, 0, z0), len, c, ct, lam, p.tail_dihedral_deg, side});
      }
      break;
    }
    case TailType::kHTail: {
      const double le = std::max(stab_le, x_end + half * t + std::max(ct, hf * t + 0.6 * ct));
      for (int side : {+1, -1}) {
        const PanelSpec stab{Vec3(le, 0, z0), half, c, ct, lam, 0.0, side};
        b.Panel("stabiliser", stab);
        b.Panel("fin", {PanelPoint(stab, half, 0.0), hf, ct, 0.6 * ct, lam, 90.0, 1});
      }
      break;
    }
    case TailType::kTwinFin: {
      stabilisers(stab_le, z0, c);
      const double y = 0.8 * FuselageRadiusAt(p, fin_le - 0.5 * c);
      for (int side : {+1, -1}) {
        b.Panel("fin", {Vec3(fin_le, side * y, z0), hf, c, ct, lam, p.tail_dihedral_deg, side});
      }
      break;
    }
    case TailType::kCruciform:
      stabilisers(stab_le, z0, c);
      for (double dihedral : {90.0, -90.0}) {
        b.Panel("fin", {Vec3(stab_le, 0, z0), half, c, ct, lam, dihedral, 1});
      }
      break;
  }
}

// ---------------------------------------------------------------------------
// Helicopters: cabin pod, tail boom, main rotor(s), tail rotor or fins.

void BuildHelicopter(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m, R = p.rotor_radius_m;
  const HeliLayout h = LayoutHelicopter(p);
  const bool coaxial = p.family == AirframeFamily::kCoaxialHelicopter;
  b.Ellipsoid("cabin", Part::kBody, Vec3(h.cabin_x, 0, 0), Vec3(h.cabin_semi, r, 1.2 * r));
  const double boom_z = 0.45 * r, x_end = -0.5 * L;
  b.Capsule("boom", Part::kBody, Vec3(h.cabin_x - 0.3 * h.cabin_semi, 0, 0.3 * r),
            Vec3(x_end + p.boom_radius_m, 0, boom_z), p.boom_radius_m);
  const double top_z = h.rotor_z + (coaxial ? CoaxialGap(p) : 0.0);
  b.Cylinder("mast", Part::kBody, Vec3(h.mast_x, 0, 0.9 * r), Vec3(h.mast_x, 0, top_z), 0.1 * r);
  b.Rotor(Vec3(h.mast_x, 0, h.rotor_z), Vec3::UnitZ(), R, p.blade_count);
  if (coaxial) {
    b.Rotor(Vec3(h.mast_x, 0, top_z), Vec3::UnitZ(), R, p.blade_count, UpperRotorPhase(p));
  }
  AddTurbines(p, b, h.mast_x - 0.1 * h.cabin_semi, 0.95 * r);
  AddTail(p, b, x_end, boom_z);
  if (!coaxial) {
    const double rt = p.tail_rotor_radius_m;
    b.Rotor(Vec3(x_end + 1.02 * rt, 2.0 * p.boom_radius_m, boom_z + 0.6 * p.fin_height_m),
            Vec3::UnitY(), rt, 0);
  }
  AddHelicopterGear(p, b, h.cabin_x, h.cabin_semi, r);
}

// ---------------------------------------------------------------------------
// Winged families: fuselage, wing(s), canard, tail, engines, extras.

double WingRootX(const AirframeParams& p) {
  return (0.5 - p.wing_x_fraction) * p.fuselage_length_m;
}

PanelSpec MainWing(const AirframeParams& p, int side, double dx = 0.0, double dz = 0.0) {
  return {Vec3(WingRootX(p) + dx, 0, p.wing_z_m + dz),
          0.5 * p.span_m,
          p.root_chord_m,
          p.tip_chord_m,
          p.sweep_deg,
          p.dihedral_deg,
          side};
}

void AddWing(const AirframeParams& p, Builder& b, const std::string& name, double dx, double dz) {
  for (int side : {+1, -1}) {
    const PanelSpec w = MainWing(p, side, dx, dz);
    b.Panel(name + (side > 0 ? "_left" : "_right"), w);
    if (p.winglet_height_m > 0.0) {
      b.Panel("winglet", {PanelPoint(w, w.length, 0.0), p.winglet_height_m, p.tip_chord_m,
                          0.5 * p.tip_chord_m, std::max(p.sweep_deg, 30.0), 90.0, 1});
    }
  }
}

void AddBiplaneStruts(const AirframeParams& p, Builder& b, double stagger) {
  const double radius = 0.005 * p.span_m, r = p.fuselage_radius_m;
  for (int side : {+1, -1}) {
    const PanelSpec lower = MainWing(p, side), upper = MainWing(p, side, stagger, p.biplane_gap_m);
    for (double f : {0.2, 0.75}) {
      const double s = 0.7 * lower.length;
      b.Capsule("strut", Part::kBody, PanelPoint(lower, s, f), PanelPoint(upper, s, f), radius);
      const Vec3 top = PanelPoint(upper, 0.6 * r, f);
      b.Capsule("cabane", Part::kBody, Vec3(top.x(), side * 0.4 * r, 0.7 * r), top, radius);
    }
  }
}

void AddBooms(const AirframeParams& p, Builder& b) {
  const double s = 0.5 * p.boom_spacing_m;
  for (int side : {+1, -1}) {
    const PanelSpec w = MainWing(p, side);
    const Vec3 le = PanelPoint(w, s, 0.0);
    b.CapsuleX("boom", Part::kBody, le.x() + 0.3 * p.root_chord_m, -0.5 * p.fuselage_length_m,
               le.y(), le.z(), p.boom_radius_m);
  }
}

void AddLiftRotors(const AirframeParams& p, Builder& b) {
  const double R = p.rotor_radius_m, motor_h = 0.2 * R;
  for (int side : {+1, -1}) {
    const Vec3 mid = PanelPoint(MainWing(p, side), 0.5 * p.boom_spacing_m, 0.5);
    const Vec3 front = mid + Vec3(p.arm_length_m, 0, 0), rear = mid - Vec3(p.arm_length_m, 0, 0);
    b.Capsule("boom", Part::kBody, front, rear, p.boom_radius_m);
    for (const Vec3& end : {front, rear}) {
      b.Cylinder("motor", Part::kEngine, end, end + Vec3(0, 0, motor_h), 0.16 * R);
      b.Rotor(end + Vec3(0, 0, motor_h + std::max(0.003, 0.012 * R)), Vec3::UnitZ(), R,
              p.blade_count);
    }
  }
}

// Tiltrotor: nacelle axis tilted from body z towards x.
Vec3 NacelleAxis(const AirframeParams& p) {
  const double t = Rad(p.nacelle_tilt_deg);
  return Vec3(std::sin(t), 0, std::cos(t));
}
Vec3 TiltRotorCentre(const AirframeParams& p, int side) {
  const PanelSpec w = MainWing(p, side);
  return PanelPoint(w, w.length, 0.5) +
         (0.5 * p.engine_length_m + 0.05 * p.rotor_radius_m) * NacelleAxis(p);
}

void AddTiltNacelles(const AirframeParams& p, Builder& b) {
  const Vec3 axis = NacelleAxis(p);
  for (int side : {+1, -1}) {
    const PanelSpec w = MainWing(p, side);
    const Vec3 tip = PanelPoint(w, w.length, 0.5);
    b.Cylinder("engine", Part::kEngine, tip - 0.5 * p.engine_length_m * axis,
               tip + 0.5 * p.engine_length_m * axis, p.engine_radius_m);
    b.Rotor(TiltRotorCentre(p, side), axis, p.rotor_radius_m, p.blade_count);
  }
}

void AddWingEngines(const AirframeParams& p, Builder& b) {
  const double er = p.engine_radius_m, el = p.engine_length_m;
  const bool jets = p.engine_placement == EnginePlacement::kUnderWingJets;
  for (int side : {+1, -1}) {
    const PanelSpec w = MainWing(p, side);
    for (int k = 0; k < p.engine_count / 2; ++k) {
      const double s = w.length * ((jets ? 0.32 : 0.25) + 0.3 * k);
      const Vec3 le = PanelPoint(w, s, 0.0);
      if (jets) {
        const double z = le.z() - 0.5 * kThicknessRatio * PanelChord(w, s) - 1.05 * er;
        b.Cylinder("engine", Part::kEngine, Vec3(le.x() + 0.55 * el, le.y(), z),
                   Vec3(le.x() - 0.45 * el, le.y(), z), er);
      } else {
        const double x_front = le.x() + 0.45 * el, z = le.z() - 0.3 * er;
        b.CapsuleX("engine", Part::kEngine, x_front, x_front - el, le.y(), z, er);
        b.Rotor(Vec3(x_front, le.y(), z), Vec3::UnitX(), p.rotor_radius_m, p.blade_count);
      }
    }
  }
}

void AddEngines(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m;
  const double er = p.engine_radius_m, el = p.engine_length_m;
  switch (p.engine_placement) {
    case EnginePlacement::kNone:
      break;
    case EnginePlacement::kNoseProp: {
      const double x = L > 0.0 ? 0.5 * L : WingRootX(p);
      b.Sphere("spinner", Part::kEngine, Vec3(x - er, 0, 0), er);
      b.Rotor(Vec3(x - 0.5 * er, 0, 0), Vec3::UnitX(), p.rotor_radius_m, p.blade_count);
      break;
    }
    case EnginePlacement::kPusherProp: {
      // Behind the pod of a pod-and-boom (around the boom), else at the tail.
      double x = L > 0.0 ? -0.5 * L + er : WingRootX(p) - p.root_chord_m + er;
      if (L > 0.0 && p.fuselage_shape == FuselageShape::kPodAndBoom)
        x = 0.5 * L - 2 * PodSemiLength(p);
      b.Sphere("spinner", Part::kEngine, Vec3(x, 0, 0), er);
      b.Rotor(Vec3(x - 0.5 * er, 0, 0), Vec3::UnitX(), p.rotor_radius_m, p.blade_count);
      break;
    }
    case EnginePlacement::kWingProps:
    case EnginePlacement::kUnderWingJets:
      AddWingEngines(p, b);
      break;
    case EnginePlacement::kRearFuselageJets: {
      const double x = -0.5 * L + 0.22 * L, rl = FuselageRadiusAt(p, x);
      for (int side : {+1, -1}) {
        const double y = side * (rl + 1.15 * er);
        b.Cylinder("engine", Part::kEngine, Vec3(x + 0.5 * el, y, 0.3 * r),
                   Vec3(x - 0.5 * el, y, 0.3 * r), er);
      }
      if (p.engine_count == 3) {
        b.Cylinder("engine", Part::kEngine, Vec3(x + 0.5 * el, 0, rl + 1.05 * er),
                   Vec3(x - 0.5 * el, 0, rl + 1.05 * er), er);
      }
      break;
    }
    case EnginePlacement::kTopJet: {
      const double x = -0.25 * L, z = FuselageRadiusAt(p, x) + 0.9 * er;
      b.Cylinder("engine", Part::kEngine, Vec3(x + 0.5 * el, 0, z), Vec3(x - 0.5 * el, 0, z), er);
      break;
    }
    case EnginePlacement::kTailJets:
      for (int k = 0; k < p.engine_count; ++k) {
        const double y = (k - 0.5 * (p.engine_count - 1)) * 2.1 * er;
        b.Cylinder("engine", Part::kEngine, Vec3(-0.5 * L + el, y, 0), Vec3(-0.5 * L, y, 0), er);
      }
      break;
  }
}

void AddFloats(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m;
  const double float_r = 0.3 * r, y = 1.9 * r, z = -r - p.gear_height_m;
  const double x_c = WingRootX(p) - 0.5 * p.root_chord_m, len = 0.7 * L;
  for (int side : {+1, -1}) {
    b.CapsuleX("float", Part::kBody, x_c + 0.42 * len, x_c - 0.58 * len, side * y, z, float_r);
    for (double dx : {0.15 * L, -0.1 * L}) {
      b.Capsule("strut", Part::kBody, Vec3(x_c + dx, side * 0.5 * r, -0.8 * r),
                Vec3(x_c + dx, side * y, z + float_r), 0.15 * float_r);
    }
  }
}

void BuildWinged(const AirframeParams& p, Builder& b) {
  AddFuselage(p, b);
  AddWing(p, b, "wing", 0.0, 0.0);
  if (p.family == AirframeFamily::kBiplane) {
    const double stagger = 0.25 * p.root_chord_m;
    AddWing(p, b, "upper_wing", stagger, p.biplane_gap_m);
    AddBiplaneStruts(p, b, stagger);
  }
  if (p.canard_span_m > 0.0) {
    const double L = p.fuselage_length_m;
    for (int side : {+1, -1}) {
      b.Panel("canard", {Vec3(0.32 * L, 0, 0.25 * p.fuselage_radius_m), 0.5 * p.canard_span_m,
                         p.canard_chord_m, 0.6 * p.canard_chord_m, p.tail_sweep_deg, 0.0, side});
    }
  }
  const bool twin_boom = p.family == AirframeFamily::kTwinBoom;
  if (twin_boom) AddBooms(p, b);
  AddTail(p, b, -0.5 * p.fuselage_length_m, twin_boom ? p.wing_z_m : 0.0);
  AddEngines(p, b);
  if (p.gear == LandingGear::kFloats) AddFloats(p, b);
  if (p.family == AirframeFamily::kQuadplane) AddLiftRotors(p, b);
  if (p.family == AirframeFamily::kTiltrotor) AddTiltNacelles(p, b);
}

// ---------------------------------------------------------------------------
// Airship: envelope, gondola, engine pods below it, cruciform fins.

void BuildAirship(const AirframeParams& p, Builder& b) {
  const double L = p.fuselage_length_m, r = p.fuselage_radius_m, R = p.rotor_radius_m;
  b.Ellipsoid("envelope", Part::kBody, Vec3::Zero(), Vec3(0.5 * L, r, r));
  b.Box("gondola", Part::kBody, Vec3(0.1 * L, 0, -0.96 * r - 0.07 * r),
        Vec3(0.09 * L, 0.1 * r, 0.07 * r));
  for (int k = 0; k < p.engine_count; ++k) {
    const double y = (k % 2 == 0 ? 1.0 : -1.0) * 0.55 * r, z = -0.835 * r - 1.1 * R;
    const double x_front = -0.05 * L + 0.5 * p.engine_length_m - (k / 2) * 0.2 * L;
    b.CapsuleX("engine", Part::kEngine, x_front, x_front - p.engine_length_m, y, z,
               p.engine_radius_m);
    b.Capsule("pylon", Part::kBody, Vec3(x_front - 0.5 * p.engine_length_m, y, z),
              Vec3(x_front - 0.5 * p.engine_length_m, y, -0.8 * r), 0.3 * p.engine_radius_m);
    b.Rotor(Vec3(x_front, y, z), Vec3::UnitX(), R, p.blade_count);
  }
  AddTail(p, b, -0.5 * L, 0.0);
}

std::vector<Geom> BuildGeoms(const AirframeParams& p) {
  Builder b;
  if (IsMultirotor(p.family)) {
    BuildMultirotor(p, b);
  } else if (IsHelicopter(p.family)) {
    BuildHelicopter(p, b);
  } else if (p.family == AirframeFamily::kTandemHelicopter) {
    BuildTandem(p, b);
  } else if (p.family == AirframeFamily::kAirship) {
    BuildAirship(p, b);
  } else {
    BuildWinged(p, b);
  }
  b.Centre();
  std::vector<Geom> geoms = b.geoms();
  for (Geom& g : geoms) {  // about the box centre, so the box stays centred
    g.pos *= p.scale;
    g.size *= p.scale;
  }
  return geoms;
}

std::string GeomXml(const Geom& g, const std::string& prefix) {
  static constexpr std::array<const char*, 5> kType = {"box", "ellipsoid", "sphere", "capsule",
                                                       "cylinder"};
  std::string size;
  switch (g.shape) {
    case Shape::kSphere:
      size = Num(g.size.x());
      break;
    case Shape::kCapsule:
    case Shape::kCylinder:
      size = Num(g.size.x()) + " " + Num(g.size.y());
      break;
    default:
      size = Vec(g.size);
      break;
  }
  std::string xml = "  <geom name=\"" + prefix + "/" + g.name + "\" type=\"" +
                    kType[static_cast<int>(g.shape)] + "\" size=\"" + size + "\" pos=\"" +
                    Vec(g.pos) + "\"";
  Quat q = g.quat;
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one text for one orientation
  if (q.vec().norm() > 1e-12) {
    xml += " quat=\"" + Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z()) + "\"";
  }
  return xml + " material=\"" + prefix + "/" + PartMaterial(g.part) +
         "\" contype=\"0\" conaffinity=\"0\"/>\n";
}

}  // namespace

std::string AirframeBodyMjcf(const AirframeParams& params, const std::string& prefix,
                             const std::string& body_attributes, const std::string& body_children) {
  std::string xml = "<body name=\"" + prefix + "/base\"" +
                    (body_attributes.empty() ? "" : " " + body_attributes) + ">\n";
  if (!body_children.empty()) xml += "  " + body_children + "\n";
  for (const Geom& g : BuildGeoms(params)) xml += GeomXml(g, prefix);
  return xml + "</body>\n";
}

std::string AirframeAssetsMjcf(const std::string& prefix, const AirframeLivery& livery) {
  auto material = [&](const char* name, const Vec4& rgba, double specular, double shininess) {
    return "  <material name=\"" + prefix + "/" + name + "\" rgba=\"" + Num(rgba[0]) + " " +
           Num(rgba[1]) + " " + Num(rgba[2]) + " " + Num(rgba[3]) + "\" specular=\"" +
           Num(specular) + "\" shininess=\"" + Num(shininess) + "\"/>\n";
  };
  return "<asset>\n" + material("body", livery.body_rgba, 0.4, 0.5) +
         material("wing", livery.wing_rgba, 0.4, 0.5) +
         material("rotor", livery.rotor_rgba, 0.2, 0.3) +
         material("engine", livery.engine_rgba, 0.6, 0.6) + "</asset>\n";
}

std::string AirframeCustomMjcf(const AirframeParams& params, const std::string& prefix) {
  auto numeric = [&](const char* material, double kelvin) {
    return "  <numeric name=\"ir:" + prefix + "/" + material + "\" data=\"" + Num(kelvin) +
           "\"/>\n";
  };
  const AirframeThermal& t = params.thermal;
  return "<custom>\n" + numeric("body", t.body_k) + numeric("wing", t.wing_k) +
         numeric("rotor", t.rotor_k) + numeric("engine", t.engine_k) + "</custom>\n";
}

// ---------------------------------------------------------------------------
// Names and validation.

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void Add(double a, double b) {
    Add(a);
    Add(b);
  }
  double size() const { return hi - lo; }
};

// x range of a rotor in the body's x-z plane, hub at x_c, axis tilted t from z.
void AddRotorX(Range& x, double x_c, double radius, int blades, double phase, double tilt_rad) {
  const BladeRange tips = BladeTips(blades, phase);
  x.Add(x_c + radius * std::cos(tilt_rad) * tips.min_cos,
        x_c + radius * std::cos(tilt_rad) * tips.max_cos);
}

AirframeSize WingedSize(const AirframeParams& p) {
  Range x, y;
  const double L = p.fuselage_length_m;
  if (L > 0.0) {
    x.Add(-0.5 * L, 0.5 * L);
    y.Add(-p.fuselage_radius_m, p.fuselage_radius_m);
  }
  const PanelSpec w = MainWing(p, 1);
  const Vec3 tip_le = PanelPoint(w, w.length, 0.0), tip_te = PanelPoint(w, w.length, 1.0);
  x.Add(w.root_le.x(), w.root_le.x() - w.root_chord);
  x.Add(tip_le.x(), tip_te.x());
  y.Add(-tip_le.y(), tip_le.y());
  for (double half : {0.5 * p.tail_span_m * (p.tail_type == TailType::kNone ? 0.0 : 1.0),
                      0.5 * p.canard_span_m}) {
    y.Add(-half, half);
  }
  if (p.family == AirframeFamily::kQuadplane) {
    const Vec3 mid = PanelPoint(w, 0.5 * p.boom_spacing_m, 0.5);
    x.Add(mid.x() - p.arm_length_m - p.rotor_radius_m, mid.x() + p.arm_length_m + p.rotor_radius_m);
    y.Add(mid.y() + p.rotor_radius_m);
  }
  if (p.family == AirframeFamily::kTiltrotor) {
    const Vec3 c = TiltRotorCentre(p, 1);
    AddRotorX(x, c.x(), p.rotor_radius_m, p.blade_count, 0.0, Rad(p.nacelle_tilt_deg));
    const double half = c.y() + p.rotor_radius_m * BladeTips(p.blade_count, 0.0).max_sin;
    y.Add(-half, half);
  }
  return {x.size(), y.size()};
}

AirframeSize RotorcraftSize(const AirframeParams& p) {
  Range x, y;
  const double L = p.fuselage_length_m, R = p.rotor_radius_m;
  x.Add(-0.5 * L, 0.5 * L);
  const int n = p.blade_count;
  if (p.family == AirframeFamily::kTandemHelicopter) {
    AddRotorX(x, TandemRotorX(p), R, n, 0.0, 0.0);
    AddRotorX(x, -TandemRotorX(p), R, n, UpperRotorPhase(p), 0.0);
  } else {
    const HeliLayout h = LayoutHelicopter(p);
    AddRotorX(x, h.mast_x, R, n, 0.0, 0.0);
    if (p.family == AirframeFamily::kCoaxialHelicopter) {
      AddRotorX(x, h.mast_x, R, n, UpperRotorPhase(p), 0.0);
    }
    if (p.tail_type != TailType::kNone) y.Add(-0.5 * p.tail_span_m, 0.5 * p.tail_span_m);
  }
  const bool two_rotors = p.family != AirframeFamily::kHelicopter;  // the second one turned
  const double half =
      R * std::max(BladeTips(n, 0.0).max_sin, two_rotors ? BladeTips(n, kPi / n).max_sin : 0.0);
  y.Add(-half, half);
  return {x.size(), y.size()};
}

AirframeSize MultirotorSize(const AirframeParams& p) {
  Range x, y;
  x.Add(-0.5 * p.fuselage_length_m, 0.5 * p.fuselage_length_m);
  y.Add(-p.fuselage_radius_m, p.fuselage_radius_m);
  for (int i = 0; i < ArmCount(p); ++i) {
    const Vec3 tip = ArmTip(p, i);
    const double motor = 0.16 * p.rotor_radius_m;
    x.Add(tip.x() - motor, tip.x() + motor);
    y.Add(tip.y() - motor, tip.y() + motor);
    for (double phase : {0.0, p.coaxial ? kPi / std::max(p.blade_count, 1) : 0.0}) {
      AddRotorX(x, tip.x(), p.rotor_radius_m, p.blade_count, phase, 0.0);
      const double reach = p.rotor_radius_m * BladeTips(p.blade_count, phase).max_sin;
      y.Add(tip.y() - reach, tip.y() + reach);
    }
  }
  return {x.size(), y.size()};
}

AirframeSize UnscaledSize(const AirframeParams& params) {
  if (IsMultirotor(params.family)) return MultirotorSize(params);
  if (params.family == AirframeFamily::kAirship) {
    return {params.fuselage_length_m,
            std::max(2.0 * params.fuselage_radius_m,
                     params.tail_type == TailType::kNone ? 0.0 : params.tail_span_m)};
  }
  if (IsWinged(params.family)) return WingedSize(params);
  return RotorcraftSize(params);
}

}  // namespace

AirframeSize AirframeNominalSize(const AirframeParams& params) {
  const AirframeSize size = UnscaledSize(params);
  return {params.scale * size.length_m, params.scale * size.span_m};
}

Vec3 AirframeExtent(const AirframeParams& params) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Geom& g : BuildGeoms(params)) {
    const Vec3 h = HalfExtent(g);
    lo = lo.cwiseMin(g.pos - h);
    hi = hi.cwiseMax(g.pos + h);
  }
  return hi - lo;
}

// ---------------------------------------------------------------------------
// The catalogue. Dimensions follow the real aircraft each class is modelled
// on (rounded); small UAV classes follow common airframes of their kind.

}  // namespace uavtb::sim
