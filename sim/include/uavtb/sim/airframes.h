// Procedural airframes: aircraft shapes built from MuJoCo primitives (box,
// capsule, cylinder, ellipsoid, sphere) for leaders and for the identification
// database of Mandava, Regentova and Selvaraj, "Real-time on-board object
// tracking for cooperative flight control" (Database-3: 35 aircraft objects x 5
// views; pose look-up tables rendered at many pitch, yaw, roll).
//
// An AirframeParams describes one shape: a family (which builder lays it out)
// and the dimensions of its parts. AirframeBodyMjcf turns it into the text of
// one MJCF <body> subtree with visual-only geoms (contype = conaffinity = 0)
// and no joint: the caller makes it a mocap body, a free body or a child of
// another body. AirframeAssetsMjcf and AirframeCustomMjcf give the matching
// <asset> (materials) and <custom> (infrared temperatures, docs/infrared.md)
// sections, to be pasted into the same <mujoco> document.
//
// Frames and units: metres and degrees. Body frame x forward, y left, z up
// (as the quadrotor template); the origin is the centre of the airframe's
// axis-aligned bounding box. The builders first lay a fixed-wing airframe out
// with the nose at x = +fuselage_length_m / 2 and the tail at -fuselage_length_m / 2,
// then shift it so that the box is centred.
//
// Names: the body is "<prefix>/base", every geom "<prefix>/<part><index>"
// (fuselage0, wing_left3, rotor0_blade1 ...), the materials "<prefix>/body",
// "<prefix>/wing", "<prefix>/rotor" and "<prefix>/engine".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"

namespace uavtb::sim {

// Which builder lays the airframe out, and which parameters it reads:
//   multirotors   quadrotor, hexarotor, octorotor (rotor_count 4 / 6 / 8)
//   rotorcraft    helicopter (main + tail rotor), coaxial_helicopter,
//                 tandem_helicopter (two rotors fore and aft)
//   winged        fixed_wing, glider, biplane, canard, twin_boom, flying_wing,
//                 delta, airliner, business_jet, tiltrotor (rotors on wingtip
//                 nacelles), quadplane (four lift rotors on two booms)
//   lighter       airship (envelope, cruciform fins, gondola)
// airliner, business_jet and glider are fixed_wing layouts with a family label
// of their own.
enum class AirframeFamily {
  kQuadrotor,
  kHexarotor,
  kOctorotor,
  kHelicopter,
  kCoaxialHelicopter,
  kTandemHelicopter,
  kFixedWing,
  kGlider,
  kBiplane,
  kCanard,
  kTwinBoom,
  kFlyingWing,
  kDelta,
  kAirliner,
  kBusinessJet,
  kTiltrotor,
  kQuadplane,
  kAirship,
};

// Winged families. capsule: round ends; ellipsoid: cigar (flying-wing centre
// bodies); tapered: a nose cone of nose_length_m, a straight cabin and an
// ellipsoid tail cone over the last 30 % (airliners, fighters, light
// aircraft); pod_and_boom: an ellipsoid pod over the first pod_fraction of
// the length and a thin tail boom behind it (gliders, small UAVs). Multirotor
// hubs and airship envelopes are ellipsoids, helicopter cabins pods with a
// boom, tandem fuselages capsules, whatever the shape says.
enum class FuselageShape { kCapsule, kEllipsoid, kTapered, kPodAndBoom };

// none; fin (one vertical fin, no horizontal tail: deltas, canards);
// conventional (stabiliser on the fuselage axis + fin); t_tail (stabiliser on
// top of the fin); v_tail (two panels at tail_dihedral_deg, negative =
// inverted V); h_tail (stabiliser with a fin at each tip, or on each boom of a
// twin-boom); twin_fin (stabiliser + two fins beside the fuselage, canted to
// tail_dihedral_deg from horizontal); cruciform (four fins, airships).
enum class TailType { kNone, kFin, kConventional, kTTail, kVTail, kHTail, kTwinFin, kCruciform };

// nose_prop (tractor propeller), pusher_prop (at the fuselage or pod end),
// wing_props (nacelles with propellers on the wing, engine_count even),
// under_wing_jets (pods below the wing, even), rear_fuselage_jets (2 beside
// the rear fuselage, 3 adds one on top), top_jet (one pod on top of the rear
// fuselage), tail_jets (1-4 nozzles at the tail end: fighters). Rotorcraft
// turbines (on the cabin roof or beside the rear pylon), tiltrotor nacelles
// and airship engine pods (on pylons below the envelope) are placed by their
// builders from engine_count, engine_radius_m and engine_length_m, with
// engine_placement none.
enum class EnginePlacement {
  kNone,
  kNoseProp,
  kPusherProp,
  kWingProps,
  kUnderWingJets,
  kRearFuselageJets,
  kTopJet,
  kTailJets,
};

// skids and legs: rotorcraft; floats: winged families (a seaplane).
enum class LandingGear { kNone, kSkids, kLegs, kFloats };

// Apparent temperatures (K) of the four materials for the infrared mode
// (docs/infrared.md): motors and engines run hot, the rest near ambient.
struct AirframeThermal {
  double body_k = 300.0;
  double wing_k = 298.0;
  double rotor_k = 296.0;   // spinning discs and blades: cooled by their own wash
  double engine_k = 340.0;  // electric motors ~330, piston ~340, turbines 360-380
};

// The dimensions each family reads (others are ignored); Validate() says which
// are required. Defaults make a valid Cessna-like light aircraft.
struct AirframeParams {
  std::string name = "airframe";  // names the airframe in error messages
  AirframeFamily family = AirframeFamily::kFixedWing;

  // Fuselage, nose to tail. Multirotors: the central hub (ellipsoid); winged
  // families: may be 0 only for a flying wing (no centre body); helicopters:
  // nose to the tail end, the cabin is the pod.
  FuselageShape fuselage_shape = FuselageShape::kTapered;
  double fuselage_length_m = 8.3;
  double fuselage_radius_m = 0.6;  // largest half-width of the (round) section
  double nose_length_m = 0.0;      // tapered: ellipsoidal nose cone; 0: a hemisphere
  double pod_fraction = 0.45;      // pod_and_boom and helicopters: pod length / fuselage length
  double boom_radius_m = 0.15;     // tail boom; twin_boom and quadplane side booms

  // Main wing (winged families): two panels from the centre line, tapered
  // linearly from root to tip chord; sweep of the leading edge (negative:
  // forward swept); dihedral lifts the tips (negative: anhedral). The root
  // leading edge sits wing_x_fraction of the fuselage length behind the nose,
  // wing_z_m above the fuselage axis (high wing > 0, low wing < 0).
  double span_m = 11.0;  // tip to tip
  double root_chord_m = 1.63;
  double tip_chord_m = 1.12;
  double sweep_deg = 0.0;
  double dihedral_deg = 1.7;
  double wing_x_fraction = 0.3;
  double wing_z_m = 0.55;
  double winglet_height_m = 0.0;  // 0: none
  double biplane_gap_m = 0.0;     // biplane: upper wing above the lower one
  double canard_span_m = 0.0;     // foreplane, root 0.18 L behind the nose; 0: none (canard: > 0)
  double canard_chord_m = 0.0;

  // Tail surfaces at the tail end (twin_boom: at the boom ends); root chord
  // tail_chord_m, tip chord 0.6 of it; tail_sweep_deg is the leading-edge sweep
  // of the tail surfaces and of the canard.
  TailType tail_type = TailType::kConventional;
  // Stabiliser tip to tip (v_tail: the tips in plan view; cruciform: the fins).
  double tail_span_m = 3.4;
  double fin_height_m = 1.5;  // fin root to tip
  double tail_chord_m = 1.1;
  double tail_sweep_deg = 30.0;
  double tail_dihedral_deg = 35.0;  // v_tail panels, twin_fin cant (90 = vertical)
  double boom_spacing_m = 0.0;      // twin_boom, quadplane: between the boom axes

  // Rotors. Multirotors: rotor_count rotors on arms of arm_length_m (centre to
  // rotor axis), arms at 180/n + k 360/n deg from forward (the "X" layout), x
  // coordinates scaled by arm_stretch (> 1: long, < 1: wide); coaxial puts two
  // rotors on each of rotor_count / 2 arms. Helicopters: main rotor(s) of
  // rotor_radius_m and a tail rotor of tail_rotor_radius_m. Tiltrotor: a rotor
  // at each wingtip nacelle, tilted nacelle_tilt_deg from vertical (0 hover,
  // 90 airplane mode). Quadplane: 4 lift rotors at the boom ends, arm_length_m
  // ahead of and behind the wing's mid-chord. blade_count 0 draws a disc (a
  // spinning propeller), otherwise that many blades. Propellers of the
  // *_prop engines have radius rotor_radius_m and blade_count blades.
  int rotor_count = 0;
  double rotor_radius_m = 1.0;
  int blade_count = 0;
  double arm_length_m = 0.0;
  double arm_stretch = 1.0;
  bool coaxial = false;
  double tail_rotor_radius_m = 0.0;
  double nacelle_tilt_deg = 0.0;

  // Engines: nacelle or pod radius and length (nose/pusher props: spinner
  // radius; tail_jets: nozzle radius and length).
  EnginePlacement engine_placement = EnginePlacement::kNoseProp;
  int engine_count = 1;
  double engine_radius_m = 0.18;
  double engine_length_m = 0.4;

  LandingGear gear = LandingGear::kNone;
  double gear_height_m = 0.0;  // below the bottom of the hub, cabin or fuselage

  AirframeThermal thermal = {};

  // Uniform scale of the finished shape: AirframeBodyMjcf multiplies every
  // geom position and size by it, AirframeNominalSize and AirframeExtent their
  // results. The lengths above are the design's and are checked unscaled, so
  // a scaled class keeps its proportions exactly (also the minimum rotor
  // thickness, which a scaled set of lengths would not); > 0.
  double scale = 1.0;

  // Rejects non-finite numbers, a bad name, sizes a family needs that are not
  // > 0, counts that do not fit the family or placement: "airframe <name>:
  // <key> must be ..., got <v>".
  Status Validate() const;
};

// "quadrotor", "fixed_wing", ... (the enum names without k, snake case).
std::string_view AirframeFamilyName(AirframeFamily family);

// What the shape should measure, from the parameters alone: length along body
// x and span along body y of the bounding box. Winged families: the union of
// the fuselage, the wing planform and any lift rotors (tail surfaces, canards
// and engines are laid out inside it); multirotors: the rotor discs;
// helicopters: fuselage and main rotor blades. The geometry of
// AirframeBodyMjcf matches these within a few per cent.
struct AirframeSize {
  double length_m = 0.0;
  double span_m = 0.0;
};
AirframeSize AirframeNominalSize(const AirframeParams& params);

// Size of the axis-aligned bounding box of AirframeBodyMjcf's geoms along body
// x, y and z (exact, scale included); the box is centred on the body origin.
// params must validate.
Vec3 AirframeExtent(const AirframeParams& params);

// Colours of the four materials (rgba in [0, 1]). The defaults are light
// greys, so the whole airframe stands out against the dark studio background.
struct AirframeLivery {
  Vec4 body_rgba = Vec4(0.86, 0.87, 0.89, 1.0);
  Vec4 wing_rgba = Vec4(0.78, 0.80, 0.83, 1.0);
  Vec4 rotor_rgba = Vec4(0.55, 0.56, 0.58, 1.0);
  Vec4 engine_rgba = Vec4(0.62, 0.63, 0.66, 1.0);
};

// One <body name="<prefix>/base" ...> element and its geoms. body_attributes
// are pasted into the start tag (e.g. mocap="true" pos="0 0 30"),
// body_children first inside it (e.g. <freejoint/> and an <inertial>: the
// geoms keep MuJoCo's default density, so a free body wants an explicit
// <inertial>). params must validate; prefix must be a valid MJCF name.
std::string AirframeBodyMjcf(const AirframeParams& params, const std::string& prefix,
                             const std::string& body_attributes = "",
                             const std::string& body_children = "");

// <asset> with the four materials "<prefix>/body|wing|rotor|engine".
std::string AirframeAssetsMjcf(const std::string& prefix, const AirframeLivery& livery = {});

// <custom> with "ir:<prefix>/<material>" numerics from params.thermal.
std::string AirframeCustomMjcf(const AirframeParams& params, const std::string& prefix);

// A named entry of the catalogue; params.name == name.
struct AirframeClass {
  std::string name;
  std::string description;  // one line
  AirframeParams params;
};

// At least 35 classes, pairwise distinct in silhouette (families, aspect
// ratios, tails, rotor counts), in a fixed order; names are stable.
const std::vector<AirframeClass>& AirframeCatalogue();
// nullptr if no class has that name.
const AirframeClass* FindAirframe(std::string_view name);

}  // namespace uavtb::sim
