#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace uavtb::scenarios {
namespace {

TEST_F(LoaderTest, InjectorChainIsReadInOrderWithItsOptions) {
  const StatusOr<Scenario> r = Load(Valid(
      "    rate_hz: 15\n",
      "    rate_hz: 15\n    injectors:\n      - {type: motion_blur, length: 7, angle_deg: 11}\n"
      "      - {type: gaussian_noise, variance: 0.02}\n      - {type: poisson_noise}\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto& chain = r->cameras[0].injectors;
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain[0].type, "motion_blur");
  EXPECT_EQ(std::get<render::MotionBlurOptions>(chain[0].options).length, 7);
  EXPECT_EQ(std::get<render::MotionBlurOptions>(chain[0].options).angle_deg, 11);
  EXPECT_EQ(std::get<render::GaussianNoiseOptions>(chain[1].options).variance, 0.02);
  EXPECT_EQ(std::get<render::GaussianNoiseOptions>(chain[1].options).mean, 0.0);
  EXPECT_EQ(chain[2].type, "poisson_noise");
  EXPECT_TRUE(Load(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    injectors: []\n")).ok());
}

TEST_F(LoaderTest, BadInjectorsNameTheirKey) {
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: gausian_noise}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].type': unknown injector 'gausian_noise' (did "
            "you mean 'gaussian_noise'?)");
  EXPECT_EQ(
      Error(Valid("    rate_hz: 15\n",
                  "    rate_hz: 15\n    injectors: [{type: gaussian_noise, variance: -1}]\n")),
      "s.yaml:19: key 'cameras[0].injectors[0].variance': variance must be >= 0, got -1");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: poisson_noise, variance: 1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].variance': unknown key 'variance' (known: "
            "type)");
}

// Every registered injector type loads with its defaults.
TEST_F(LoaderTest, EveryInjectorTypeLoadsWithDefaults) {
  const char* types[] = {"gaussian_noise",
                         "speckle_noise",
                         "poisson_noise",
                         "motion_blur",
                         "occlusion",
                         "dead_pixels",
                         "fixed_pattern_noise",
                         "frame_drop",
                         "frame_freeze",
                         "latency_jitter",
                         "defocus",
                         "lens_distortion",
                         "vignetting",
                         "gamma_exposure",
                         "illumination_change",
                         "jpeg"};
  for (const char* type : types) {
    SCOPED_TRACE(type);
    const StatusOr<Scenario> r =
        Load(Valid("    rate_hz: 15\n",
                   "    rate_hz: 15\n    injectors: [{type: " + std::string(type) + "}]\n"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->cameras[0].injectors.at(0).type, type);
  }
  for (const char* first : {"exposure_blur", "rolling_shutter"}) {
    SCOPED_TRACE(first);
    EXPECT_TRUE(Load(Valid("    rate_hz: 15\n", "    rate_hz: 15\n    injectors: [{type: " +
                                                    std::string(first) + "}, {type: jpeg}]\n"))
                    .ok());
  }
}

TEST_F(LoaderTest, SubframeInjectorsMustComeFirst) {
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors:\n      - {type: gaussian_noise}\n"
                        "      - {type: exposure_blur, exposure_ms: 20}\n")),
            "s.yaml:21: key 'cameras[0].injectors[1]': exposure_blur must be the first injector "
            "of a chain: it re-renders the scene, which would discard the effects of "
            "'gaussian_noise' before it");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: rolling_shutter}, "
                        "{type: exposure_blur}]\n"))
                .find("exposure_blur must be the first injector"),
            std::string::npos);
}

TEST_F(LoaderTest, InjectorOptionsAreRangeChecked) {
  EXPECT_EQ(
      Error(Valid("    rate_hz: 15\n",
                  "    rate_hz: 15\n    injectors: [{type: occlusion, fraction_max: 1.5}]\n")),
      "s.yaml:19: key 'cameras[0].injectors[0].fraction_max': fraction_max must be <= 1, "
      "got 1.5");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, "
                        "fraction_min: 0.6, fraction_max: 0.4}]\n"))
                .find("s.yaml:19: key 'cameras[0].injectors[0]': occlusion: fraction_max must be "
                      ">= fraction_min"),
            std::string::npos);
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: "
                        "exposure_blur, subframes: 1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].subframes': subframes must be >= 2, got 1");
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: "
                        "frame_drop, probabilty: 0.1}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].probabilty': unknown key 'probabilty' (did "
            "you mean 'probability'?)");
}

TEST_F(LoaderTest, LensDistortionMustNotFoldInsideTheImage) {
  EXPECT_TRUE(Load(Valid("    rate_hz: 15\n",
                         "    rate_hz: 15\n    injectors: [{type: lens_distortion, k1: -0.1}]\n"))
                  .ok());
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: lens_distortion, k1: -2}]\n"))
                .find("s.yaml:19: key 'cameras[0].injectors[0]': lens_distortion:"),
            std::string::npos);
}

TEST_F(LoaderTest, OcclusionTargetIsAnObjectTheCameraSees) {
  const StatusOr<Scenario> r = Load(
      Valid("    rate_hz: 15\n",
            "    rate_hz: 15\n    injectors: [{type: occlusion, target: leader, value: 90}]\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(std::get<render::OcclusionOptions>(r->cameras[0].injectors[0].options).target,
            "leader");
  EXPECT_EQ(std::get<render::OcclusionOptions>(r->cameras[0].injectors[0].options).value, 90);
  EXPECT_EQ(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, target: leder}]\n")),
            "s.yaml:19: key 'cameras[0].injectors[0].target': occlusion target 'leder' is not a "
            "vehicle or actor this camera sees (did you mean 'leader'?)");
  EXPECT_NE(Error(Valid("    rate_hz: 15\n",
                        "    rate_hz: 15\n    injectors: [{type: occlusion, target: follower}]\n"))
                .find("occlusion target 'follower' is not"),
            std::string::npos);
}

TEST_F(LoaderTest, InfraredCamerasGetQuarkDefaultsAndTheirOptions) {
  // A second, infrared camera beside the nose camera.
  const std::string thermal =
      "cameras:\n  - name: thermal\n    vehicle: follower\n    mode: ir\n"
      "    ir: {agc: fixed, range_min_k: 250, range_max_k: 350}\n";
  const StatusOr<Scenario> r = Load(Valid("cameras:\n", thermal));
  ASSERT_TRUE(r.ok()) << r.status().message();
  const CameraConfig& c = r->cameras[0];
  ASSERT_TRUE(c.ir.has_value());
  EXPECT_EQ(c.mount.width, 640);
  EXPECT_EQ(c.mount.height, 512);
  // 32 degrees horizontal on 640 x 512.
  const double hfov = 2 * std::atan(std::tan(c.mount.fovy_deg * M_PI / 360) * 640 / 512);
  EXPECT_NEAR(hfov * 180 / M_PI, 32.0, 1e-3);
  EXPECT_EQ(c.ir->agc, render::IrOptions::Agc::kFixed);
  EXPECT_EQ(c.ir->range_min_k, 250);
  EXPECT_EQ(c.ir->range_max_k, 350);
  EXPECT_FALSE(r->cameras[1].ir.has_value());

  EXPECT_EQ(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    mode: ir\n    ir: {agc: log}\n")),
            "s.yaml:18: key 'cameras[0].ir.agc': unknown agc 'log' (known: linear, fixed)");
  EXPECT_EQ(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    ir: {gain: 2}\n")),
            "s.yaml:17: key 'cameras[0].ir': ir options need mode: ir");
  EXPECT_NE(Error(Valid("cameras:\n",
                        "cameras:\n  - name: thermal\n    vehicle: follower\n"
                        "    mode: ir\n    ir: {range_min_k: 300, range_max_k: 280}\n"))
                .find("s.yaml:18: key 'cameras[0].ir': ir: range_max_k must be > range_min_k"),
            std::string::npos);
  EXPECT_EQ(Error(Valid("    fovy_deg: 60\n", "    fovy_deg: 60\n    mode: ir\n")),
            "s.yaml:20: key 'cameras[0].perception': perception pipeline color_blob needs a colour "
            "camera (mode: rgb)");
}

TEST_F(LoaderTest, ActorPathTimes) {
  const std::string actor =
      "actors:\n  - name: box1\n    path:\n      - {t: 0, position: [0, 0, 1]}\n"
      "      - {t: 5, position: [1, 0, 1]}\n      - {t: 5, position: [2, 0, 1]}\n";
  EXPECT_EQ(Error(std::string(kValid) + actor),
            "s.yaml:34: key 'actors[0].path[2].t': t must be > the previous t (5), got 5");
  std::string late = actor;
  Replace(late, "t: 0", "t: 1");
  EXPECT_EQ(Error(std::string(kValid) + late),
            "s.yaml:32: key 'actors[0].path[0].t': the first t must be 0, got 1");
  std::string clash = actor;
  Replace(clash, "box1", "leader");
  EXPECT_EQ(Error(std::string(kValid) + clash),
            "s.yaml:30: key 'actors[0].name': name 'leader' is already used by a vehicle or actor");
}

TEST_F(LoaderTest, AirframesAndActorOrientationsLoad) {
  std::string text = Valid("    start: {position: [0, 0, 30]}\n",
                           "    start: {position: [0, 0, 30]}\n"
                           "    airframe: {class: cessna_like, size_m: 1.5}\n");
  text +=
      "actors:\n"
      "  - name: airliner\n"
      "    airframe: {class: airliner_twin}\n"
      "    rgb: [0.9, 0.1, 0.1]\n"
      "    path:\n"
      "      - {t: 0, position: [0, 100, 50], rpy_deg: [0, 0, 90]}\n"
      "      - {t: 10, position: [0, 200, 50], rpy_deg: [30, 5, 180]}\n";
  const StatusOr<Scenario> r = Load(text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->vehicles[0].airframe.has_value());
  EXPECT_EQ(r->vehicles[0].airframe->class_name, "cessna_like");
  EXPECT_DOUBLE_EQ(r->vehicles[0].airframe->size_m, 1.5);
  EXPECT_FALSE(r->vehicles[1].airframe.has_value());
  ASSERT_EQ(r->actors.size(), 1u);
  const sim::ActorSpec& a = r->actors[0];
  ASSERT_TRUE(a.airframe.has_value());
  EXPECT_EQ(a.airframe->class_name, "airliner_twin");
  EXPECT_DOUBLE_EQ(a.airframe->size_m, 0.0);  // native size
  EXPECT_EQ(a.rpy_deg, (std::vector<Vec3>{Vec3(0, 0, 90), Vec3(30, 5, 180)}));
}

TEST_F(LoaderTest, BadAirframesAndOrientationsAreNamed) {
  const std::string at_leader = "    start: {position: [0, 0, 30]}\n";
  auto leader_with = [&](const std::string& airframe) {
    return Valid(at_leader, at_leader + "    airframe: " + airframe + "\n");
  };
  EXPECT_EQ(Error(leader_with("{class: cesna_like}")),
            "s.yaml:8: key 'vehicles[0].airframe.class': unknown airframe class 'cesna_like' "
            "(did you mean 'cessna_like'?)");
  EXPECT_EQ(Error(leader_with("{class: cessna_like, size_m: -1}")),
            "s.yaml:8: key 'vehicles[0].airframe.size_m': size_m must be >= 0, got -1");
  EXPECT_EQ(Error(leader_with("{size_m: 2}")),
            "s.yaml:8: key 'vehicles[0].airframe.class': required key is missing");
  EXPECT_EQ(Error(leader_with("{class: cessna_like, scale: 2}")),
            "s.yaml:8: key 'vehicles[0].airframe.scale': unknown key 'scale' (known: class, "
            "size_m)");
  EXPECT_EQ(Error(Valid("  - name: leader\n", "  - name: world\n")),
            "s.yaml:6: key 'vehicles[0].name': name 'world' is reserved (world cameras are "
            "named 'world/<camera>')");
  const std::string actor =
      "actors:\n  - name: kite\n    airframe: {class: glider_ttail}\n    path:\n"
      "      - {t: 0, position: [0, 0, 10], rpy_deg: [0, 0, 0]}\n"
      "      - {t: 5, position: [1, 0, 10]}\n";
  EXPECT_EQ(Error(std::string(kValid) + actor),
            "s.yaml:34: key 'actors[0].path[1]': rpy_deg must be given for every path point or "
            "for none (the first point has one)");
  std::string late = actor;
  Replace(late, ", rpy_deg: [0, 0, 0]}", "}");
  Replace(late, "[1, 0, 10]}", "[1, 0, 10], rpy_deg: [0, 0, 0]}");
  EXPECT_EQ(Error(std::string(kValid) + late),
            "s.yaml:34: key 'actors[0].path[1].rpy_deg': rpy_deg must be given for every path "
            "point or for none (the first point has none)");
  std::string far = actor;
  Replace(far, "rpy_deg: [0, 0, 0]", "rpy_deg: [0, 0, 400]");
  EXPECT_EQ(Error(std::string(kValid) + far),
            "s.yaml:33: key 'actors[0].path[0].rpy_deg[2]': rpy_deg[2] must be <= 360, got 400");
  std::string shaped = actor;
  Replace(shaped, "    airframe:", "    shape: sphere\n    airframe:");
  EXPECT_EQ(Error(std::string(kValid) + shaped),
            "s.yaml:31: key 'actors[0].shape': shape does not apply to an actor with an airframe");
}

TEST_F(LoaderTest, OptionsValidateIsReportedAtItsBlock) {
  const std::string message = Error(Valid(
      "      target: leader\n", "      target: leader\n      detector: {h_min: 30, h_max: 10}\n"));
  const std::string prefix = "s.yaml:21: key 'cameras[0].perception.detector': ";
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_GT(message.size(), prefix.size());
}

TEST_F(LoaderTest, FirstErrorWins) {
  std::string text = Valid("duration: 30", "duration: -1");
  Replace(text, "fovy_deg: 60", "fovy_deg: 0");
  EXPECT_EQ(Error(text), "s.yaml:2: key 'duration': duration must be > 0, got -1");
}

// A landing vehicle: the landing_spot pipeline on a belly camera and a
// landing controller; the line numbers below refer to it.
constexpr char kLanding[] = R"(name: land
duration: 30
world: world.xml
vehicle_template: quad.xml
vehicles:
  - name: uav
    start: {position: [0, 0, 30]}
cameras:
  - name: belly
    vehicle: uav
    mount: {rpy_deg: [0, -90, 0]}
    perception:
      pipeline: landing_spot
      cut: {tau: 10, lambda: 3}
      selection: {history: 8}
controllers:
  - type: landing
    vehicle: uav
    camera: belly
    landing: {descend_speed: 0.5, abort_radius_m: 2}
expectations:
  - {metric: landing_success, min: 1}
)";

std::string Landing(const std::string& from, const std::string& to) {
  std::string text = kLanding;
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST_F(LoaderTest, LandingPipelineAndControllerLoadWithTheirOptions) {
  const StatusOr<Scenario> s = Load(kLanding);
  ASSERT_TRUE(s.ok()) << s.status().message();
  const PerceptionConfig& p = *s.value().cameras[0].perception;
  EXPECT_EQ(p.pipeline, "landing_spot");
  EXPECT_TRUE(p.target.empty());
  EXPECT_EQ(p.landing_spot.cut.tau, 10);
  EXPECT_EQ(p.landing_spot.cut.lambda, 3);
  EXPECT_EQ(p.landing_spot.selection.history, 8);
  // The paper's tracking by default, and no thermal correction on an RGB camera.
  EXPECT_EQ(p.landing_spot.stabilizer.corner_response, perception::CornerResponse::kHarris);
  EXPECT_FALSE(p.landing_spot.nuc);
  const ControllerConfig& c = s.value().controllers[0];
  EXPECT_EQ(c.type, "landing");
  EXPECT_FALSE(c.formation_type());
  EXPECT_EQ(c.landing.descend_speed, 0.5);
  EXPECT_EQ(c.landing.abort_radius_m, 2);
}

TEST_F(LoaderTest, LandingPolicyIsAChoice) {
  const StatusOr<Scenario> s = Load(Landing(
      "landing: {descend_speed: 0.5,", "landing: {policy: straight_down, descend_speed: 0.5,"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s.value().controllers[0].landing.policy, control::LandingPolicy::kStraightDown);
  const std::string bad = Error(
      Landing("landing: {descend_speed: 0.5,", "landing: {policy: sideways, descend_speed: 0.5,"));
  EXPECT_EQ(bad.rfind("s.yaml:20: key 'controllers[0].landing.policy': ", 0), 0u) << bad;
}

TEST_F(LoaderTest, ThermalLandingCamerasCorrectTheirPattern) {
  const StatusOr<Scenario> s = Load(Landing("    mount: {rpy_deg: [0, -90, 0]}\n",
                                            "    mount: {rpy_deg: [0, -90, 0]}\n    mode: ir\n"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  const perception::LandingSpotOptions& o = s.value().cameras[0].perception->landing_spot;
  EXPECT_TRUE(o.nuc);
  EXPECT_EQ(o.stabilizer.grid_step_px, 32);
}

TEST_F(LoaderTest, BadLandingBlocksNameTheirKey) {
  EXPECT_EQ(Error(Landing("      cut: {tau: 10, lambda: 3}\n",
                          "      cut: {tau: 10, lambda: 3}\n      detector: {h_min: 3}\n")),
            "s.yaml:15: key 'cameras[0].perception.detector': key 'detector' is not used by "
            "pipeline landing_spot");
  EXPECT_EQ(Error(Landing("      cut: {tau: 10, lambda: 3}\n", "      cut: {tau: 10, lamda: 3}\n")),
            "s.yaml:14: key 'cameras[0].perception.cut.lamda': unknown key 'lamda' (did you mean "
            "'lambda'?)");
  EXPECT_EQ(Error(Landing("abort_radius_m: 2}", "abort_radius_m: 3}")),
            "s.yaml:20: key 'controllers[0].landing': landing.abort_radius_m (3) must be less than "
            "the pipeline's required_radius_m (3)");
  EXPECT_EQ(Error(Landing("    camera: belly\n    landing:",
                          "    camera: belly\n    gains: {kp: 1}\n    landing:")),
            "s.yaml:20: key 'controllers[0].gains': key 'gains' is not used by controller type "
            "landing");
  EXPECT_EQ(
      Error(Landing("    landing: {descend_speed: 0.5, abort_radius_m: 2}\n",
                    "    landing: {descend_speed: 0, abort_radius_m: 2}\n")),
      "s.yaml:20: key 'controllers[0].landing.descend_speed': descend_speed must be > 0, got 0");
}

TEST_F(LoaderTest, LandingControllerNeedsALandingCamera) {
  // A camera with a leader pipeline cannot feed a landing controller.
  std::string text = kValid;
  Replace(text, "  - type: formation\n    vehicle: follower\n    camera: nose\n",
          "  - type: landing\n    vehicle: follower\n    camera: nose\n");
  const std::string message = Error(text);
  EXPECT_NE(message.find("has no perception block with pipeline landing_spot"), std::string::npos)
      << message;
}

TEST_F(LoaderTest, StabilizerVariantsAreReadByName) {
  const StatusOr<Scenario> s =
      Load(Valid("      target: leader\n",
                 "      target: leader\n      pipeline: leader_moments\n      identify: none\n     "
                 " pose: none\n"
                 "      stabilizer: {corner_response: harris, harris_k: 0.05, fit: dlt_lm, "
                 "keep_tracks: true,\n"
                 "                   redetect_below_tracks: 80, redetect_every_frames: 10}\n"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  const perception::StabilizerOptions& o =
      s.value().cameras[0].perception->leader_moments.options.stabilizer;
  EXPECT_EQ(o.corner_response, perception::CornerResponse::kHarris);
  EXPECT_EQ(o.harris_k, 0.05);
  EXPECT_EQ(o.fit, perception::HomographyFit::kDltLm);
  EXPECT_TRUE(o.keep_tracks);
  EXPECT_EQ(o.redetect_below_tracks, 80);
  EXPECT_EQ(o.redetect_every_frames, 10);
}

TEST_F(LoaderTest, BadStabilizerVariantsNameTheirKey) {
  const std::string head =
      "      target: leader\n      pipeline: leader_moments\n      identify: none\n      pose: "
      "none\n";
  const std::string fit =
      Error(Valid("      target: leader\n", head + "      stabilizer: {fit: svd}\n"));
  EXPECT_EQ(fit.rfind("s.yaml:24: key 'cameras[0].perception.stabilizer.fit': ", 0), 0u) << fit;
  const std::string response =
      Error(Valid("      target: leader\n", head + "      stabilizer: {corner_response: fast}\n"));
  EXPECT_EQ(
      response.rfind("s.yaml:24: key 'cameras[0].perception.stabilizer.corner_response': ", 0), 0u)
      << response;
  const std::string k =
      Error(Valid("      target: leader\n", head + "      stabilizer: {harris_k: 0.5}\n"));
  EXPECT_EQ(k,
            "s.yaml:24: key 'cameras[0].perception.stabilizer': stabilizer: harris_k must be in "
            "[0.0001, 0.25], got 0.5")
      << k;
}

}  // namespace
}  // namespace uavtb::scenarios
