// AirframeParams::Validate and its per-family checks (sim/airframes.h).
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

const char* TailTypeName(TailType t) {
  static const char* const kNames[] = {"none",   "fin",    "conventional", "t_tail",
                                       "v_tail", "h_tail", "twin_fin",     "cruciform"};
  return kNames[static_cast<int>(t)];
}
const char* EnginePlacementName(EnginePlacement e) {
  static const char* const kNames[] = {"none",       "nose_prop",       "pusher_prop",
                                       "wing_props", "under_wing_jets", "rear_fuselage_jets",
                                       "top_jet",    "tail_jets"};
  return kNames[static_cast<int>(e)];
}
const char* LandingGearName(LandingGear g) {
  static const char* const kNames[] = {"none", "skids", "legs", "floats"};
  return kNames[static_cast<int>(g)];
}

bool IsValidName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

// Collects the first failure as "airframe <name>: <key> must be <what>, got <v>".
class Checks {
 public:
  explicit Checks(const std::string& name) : where_("airframe " + name + ": ") {}
  bool Require(bool ok, const std::string& key, const std::string& what, const std::string& got) {
    if (!ok && status_.ok())
      status_ = Status::Error(where_ + key + " must be " + what + ", got " + got);
    return ok;
  }
  void Positive(const char* key, double v) { Require(v > 0.0, key, "> 0", FormatNumber(v)); }
  void NonNegative(const char* key, double v) { Require(v >= 0.0, key, ">= 0", FormatNumber(v)); }
  void InRange(const char* key, double v, double lo, double hi) {
    Require(v >= lo && v <= hi, key, "in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]",
            FormatNumber(v));
  }
  void Below(const char* key, double v, const std::string& bound_text, double bound) {
    Require(v < bound, key, "< " + bound_text + " (" + FormatNumber(bound) + ")", FormatNumber(v));
  }
  void Count(const char* key, int v, int lo, int hi) {
    Require(v >= lo && v <= hi, key, "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
            std::to_string(v));
  }
  void Blades(const AirframeParams& p, int min_blades) {
    const bool allowed =
        (min_blades == 0 && p.blade_count == 0) || (p.blade_count >= 2 && p.blade_count <= 8);
    Require(allowed, "blade_count", min_blades == 0 ? "0 (a disc) or in [2, 8]" : "in [2, 8]",
            std::to_string(p.blade_count));
  }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

 private:
  std::string where_;
  Status status_;
};

void CheckFuselage(const AirframeParams& p, Checks& c, bool optional) {
  if (optional && p.fuselage_length_m == 0.0) return;
  c.Positive("fuselage_length_m", p.fuselage_length_m);
  c.Positive("fuselage_radius_m", p.fuselage_radius_m);
  c.Below("fuselage_radius_m", p.fuselage_radius_m, "fuselage_length_m / 2",
          0.5 * p.fuselage_length_m);
}

void CheckPodAndBoom(const AirframeParams& p, Checks& c) {
  c.InRange("pod_fraction", p.pod_fraction, 0.1, 0.9);
  c.Positive("boom_radius_m", p.boom_radius_m);
  c.Below("boom_radius_m", p.boom_radius_m, "fuselage_radius_m", p.fuselage_radius_m);
}

void CheckGear(const AirframeParams& p, Checks& c, bool rotorcraft) {
  const bool ok = p.gear == LandingGear::kNone ||
                  (rotorcraft ? p.gear != LandingGear::kFloats : p.gear == LandingGear::kFloats);
  c.Require(ok, "gear", rotorcraft ? "none, skids or legs" : "none or floats",
            LandingGearName(p.gear));
  if (p.gear != LandingGear::kNone) c.Positive("gear_height_m", p.gear_height_m);
}

// Capsule nacelles need room for their round ends.
void CheckNacelles(const AirframeParams& p, Checks& c) {
  c.Positive("engine_radius_m", p.engine_radius_m);
  c.Below("engine_radius_m", p.engine_radius_m, "engine_length_m / 2", 0.5 * p.engine_length_m);
}

void CheckTail(const AirframeParams& p, Checks& c) {
  const TailType t = p.tail_type;
  if (t == TailType::kNone) return;
  c.Positive("tail_chord_m", p.tail_chord_m);
  c.InRange("tail_sweep_deg", p.tail_sweep_deg, -10.0, 60.0);
  if (t != TailType::kFin) c.Positive("tail_span_m", p.tail_span_m);
  if (t != TailType::kVTail && t != TailType::kCruciform)
    c.Positive("fin_height_m", p.fin_height_m);
  const double dihedral = std::abs(p.tail_dihedral_deg);
  if (t == TailType::kVTail) {
    c.Require(dihedral >= 10.0 && dihedral <= 80.0, "tail_dihedral_deg",
              "in [10, 80] or [-80, -10] for a v_tail", FormatNumber(p.tail_dihedral_deg));
  }
  if (t == TailType::kTwinFin) c.InRange("tail_dihedral_deg", p.tail_dihedral_deg, 45.0, 90.0);
}

void CheckMultirotor(const AirframeParams& p, Checks& c) {
  const int rotors = p.family == AirframeFamily::kQuadrotor   ? 4
                     : p.family == AirframeFamily::kHexarotor ? 6
                                                              : 8;
  c.Require(p.rotor_count == rotors, "rotor_count",
            std::to_string(rotors) + " for a " + std::string(AirframeFamilyName(p.family)),
            std::to_string(p.rotor_count));
  c.Require(!p.coaxial || p.rotor_count >= 6, "coaxial", "false with 4 rotors (2 arms)", "true");
  CheckFuselage(p, c, false);
  c.Positive("arm_length_m", p.arm_length_m);
  c.Positive("rotor_radius_m", p.rotor_radius_m);
  c.InRange("arm_stretch", p.arm_stretch, 0.3, 3.0);
  c.Blades(p, 0);
  CheckGear(p, c, true);
}

void CheckHelicopter(const AirframeParams& p, Checks& c) {
  CheckFuselage(p, c, false);
  c.Positive("rotor_radius_m", p.rotor_radius_m);
  c.Blades(p, 2);
  c.Require(p.engine_placement == EnginePlacement::kNone, "engine_placement",
            "none for rotorcraft (the builder places the turbines)",
            EnginePlacementName(p.engine_placement));
  c.Count("engine_count", p.engine_count, 0, p.family == AirframeFamily::kTandemHelicopter ? 2 : 3);
  if (p.engine_count > 0) CheckNacelles(p, c);
  CheckGear(p, c, true);
  if (p.family == AirframeFamily::kTandemHelicopter) return;
  CheckPodAndBoom(p, c);
  if (p.family == AirframeFamily::kHelicopter) {
    c.Positive("tail_rotor_radius_m", p.tail_rotor_radius_m);
    c.Positive("fin_height_m", p.fin_height_m);
  }
  CheckTail(p, c);
}

void CheckEngines(const AirframeParams& p, Checks& c) {
  const EnginePlacement e = p.engine_placement;
  const int n = p.engine_count;
  switch (e) {
    case EnginePlacement::kNone:
      c.Require(n == 0, "engine_count", "0 with engine_placement none", std::to_string(n));
      return;
    case EnginePlacement::kNoseProp:
    case EnginePlacement::kPusherProp:
    case EnginePlacement::kTopJet:
      c.Count("engine_count", n, 1, 1);
      break;
    case EnginePlacement::kWingProps:
    case EnginePlacement::kUnderWingJets:
      c.Require(n == 2 || n == 4 || n == 6, "engine_count", "2, 4 or 6", std::to_string(n));
      break;
    case EnginePlacement::kRearFuselageJets:
      c.Count("engine_count", n, 2, 3);
      break;
    case EnginePlacement::kTailJets:
      c.Count("engine_count", n, 1, 4);
      break;
  }
  const bool props = e == EnginePlacement::kNoseProp || e == EnginePlacement::kPusherProp ||
                     e == EnginePlacement::kWingProps;
  if (props) {
    c.Positive("rotor_radius_m", p.rotor_radius_m);
    c.Blades(p, 0);
  }
  c.Positive("engine_radius_m", p.engine_radius_m);
  if (e != EnginePlacement::kNoseProp && e != EnginePlacement::kPusherProp) {
    c.Positive("engine_length_m", p.engine_length_m);
  }
  if (e == EnginePlacement::kWingProps) CheckNacelles(p, c);
  const bool on_fuselage = e == EnginePlacement::kRearFuselageJets ||
                           e == EnginePlacement::kTopJet || e == EnginePlacement::kTailJets;
  if (on_fuselage) c.Positive("fuselage_length_m", p.fuselage_length_m);
}

void CheckWinged(const AirframeParams& p, Checks& c) {
  const AirframeFamily f = p.family;
  CheckFuselage(p, c, f == AirframeFamily::kFlyingWing);
  if (p.fuselage_length_m > 0.0 && p.fuselage_shape == FuselageShape::kPodAndBoom) {
    CheckPodAndBoom(p, c);
  }
  if (p.fuselage_length_m > 0.0 && p.fuselage_shape == FuselageShape::kTapered) {
    c.InRange("nose_length_m", p.nose_length_m, 0.0, 0.4 * p.fuselage_length_m);
  }
  c.Positive("span_m", p.span_m);
  c.Positive("root_chord_m", p.root_chord_m);
  c.Positive("tip_chord_m", p.tip_chord_m);
  c.InRange("sweep_deg", p.sweep_deg, -45.0, 70.0);
  c.InRange("dihedral_deg", p.dihedral_deg, -15.0, 15.0);
  c.InRange("wing_x_fraction", p.wing_x_fraction, 0.0, 1.0);
  c.NonNegative("winglet_height_m", p.winglet_height_m);
  if (f == AirframeFamily::kBiplane) c.Positive("biplane_gap_m", p.biplane_gap_m);
  if (f == AirframeFamily::kCanard) c.Positive("canard_span_m", p.canard_span_m);
  c.NonNegative("canard_span_m", p.canard_span_m);
  if (p.canard_span_m > 0.0) c.Positive("canard_chord_m", p.canard_chord_m);
  if (p.fuselage_length_m == 0.0) {
    c.Require(p.tail_type == TailType::kNone, "tail_type", "none without a fuselage",
              TailTypeName(p.tail_type));
  }
  CheckTail(p, c);
  if (f == AirframeFamily::kTwinBoom || f == AirframeFamily::kQuadplane) {
    c.Positive("boom_spacing_m", p.boom_spacing_m);
    c.Below("boom_spacing_m", p.boom_spacing_m, "span_m", p.span_m);
    c.Positive("boom_radius_m", p.boom_radius_m);
  }
  if (f == AirframeFamily::kQuadplane) {
    c.Count("rotor_count", p.rotor_count, 4, 4);
    c.Positive("rotor_radius_m", p.rotor_radius_m);
    c.Positive("arm_length_m", p.arm_length_m);
    c.Blades(p, 0);
  }
  if (f == AirframeFamily::kTiltrotor) {
    c.Positive("rotor_radius_m", p.rotor_radius_m);
    c.Blades(p, 2);
    c.InRange("nacelle_tilt_deg", p.nacelle_tilt_deg, 0.0, 90.0);
    c.Positive("engine_radius_m", p.engine_radius_m);
    c.Positive("engine_length_m", p.engine_length_m);
    c.Require(p.engine_placement == EnginePlacement::kNone, "engine_placement",
              "none for a tiltrotor (the rotors sit on wingtip nacelles)",
              EnginePlacementName(p.engine_placement));
  } else {
    CheckEngines(p, c);
  }
  CheckGear(p, c, false);
}

void CheckAirship(const AirframeParams& p, Checks& c) {
  CheckFuselage(p, c, false);
  c.Require(p.tail_type == TailType::kNone || p.tail_type == TailType::kCruciform, "tail_type",
            "none or cruciform for an airship", TailTypeName(p.tail_type));
  CheckTail(p, c);
  c.Require(p.engine_count == 0 || p.engine_count == 2 || p.engine_count == 4, "engine_count",
            "0, 2 or 4 for an airship", std::to_string(p.engine_count));
  if (p.engine_count > 0) {
    c.Positive("rotor_radius_m", p.rotor_radius_m);
    c.Blades(p, 0);
    CheckNacelles(p, c);
  }
  c.Require(p.gear == LandingGear::kNone, "gear", "none for an airship", LandingGearName(p.gear));
}

}  // namespace

std::string_view AirframeFamilyName(AirframeFamily family) {
  static constexpr std::array<std::string_view, 18> kNames = {
      "quadrotor",         "hexarotor",   "octorotor", "helicopter", "coaxial_helicopter",
      "tandem_helicopter", "fixed_wing",  "glider",    "biplane",    "canard",
      "twin_boom",         "flying_wing", "delta",     "airliner",   "business_jet",
      "tiltrotor",         "quadplane",   "airship"};
  return kNames[static_cast<int>(family)];
}

Status AirframeParams::Validate() const {
  Checks c(name);
  c.Require(IsValidName(name), "name", "made of [A-Za-z0-9_.-]", "'" + name + "'");
  const std::pair<const char*, double> numbers[] = {
      {"fuselage_length_m", fuselage_length_m},
      {"fuselage_radius_m", fuselage_radius_m},
      {"nose_length_m", nose_length_m},
      {"pod_fraction", pod_fraction},
      {"boom_radius_m", boom_radius_m},
      {"span_m", span_m},
      {"root_chord_m", root_chord_m},
      {"tip_chord_m", tip_chord_m},
      {"sweep_deg", sweep_deg},
      {"dihedral_deg", dihedral_deg},
      {"wing_x_fraction", wing_x_fraction},
      {"wing_z_m", wing_z_m},
      {"winglet_height_m", winglet_height_m},
      {"biplane_gap_m", biplane_gap_m},
      {"canard_span_m", canard_span_m},
      {"canard_chord_m", canard_chord_m},
      {"tail_span_m", tail_span_m},
      {"fin_height_m", fin_height_m},
      {"tail_chord_m", tail_chord_m},
      {"tail_sweep_deg", tail_sweep_deg},
      {"tail_dihedral_deg", tail_dihedral_deg},
      {"boom_spacing_m", boom_spacing_m},
      {"rotor_radius_m", rotor_radius_m},
      {"arm_length_m", arm_length_m},
      {"arm_stretch", arm_stretch},
      {"tail_rotor_radius_m", tail_rotor_radius_m},
      {"nacelle_tilt_deg", nacelle_tilt_deg},
      {"engine_radius_m", engine_radius_m},
      {"engine_length_m", engine_length_m},
      {"gear_height_m", gear_height_m},
      {"scale", scale},
  };
  for (const auto& [key, v] : numbers) c.Require(std::isfinite(v), key, "finite", FormatNumber(v));
  const std::pair<const char*, double> temperatures[] = {{"thermal.body_k", thermal.body_k},
                                                         {"thermal.wing_k", thermal.wing_k},
                                                         {"thermal.rotor_k", thermal.rotor_k},
                                                         {"thermal.engine_k", thermal.engine_k}};
  for (const auto& [key, v] : temperatures) {
    c.Require(std::isfinite(v) && v > 0.0, key, "a finite temperature > 0 K", FormatNumber(v));
  }
  c.Positive("scale", scale);
  if (!c.ok()) return c.status();
  if (IsMultirotor(family)) {
    CheckMultirotor(*this, c);
  } else if (IsHelicopter(family) || family == AirframeFamily::kTandemHelicopter) {
    CheckHelicopter(*this, c);
  } else if (family == AirframeFamily::kAirship) {
    CheckAirship(*this, c);
  } else {
    CheckWinged(*this, c);
  }
  return c.status();
}

// ---------------------------------------------------------------------------
// Nominal size: the same layout rules as the builders, from the parameters.

}  // namespace uavtb::sim
