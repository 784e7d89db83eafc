#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace uavtb::scenarios {
namespace {

// Every case: kValid with one text replaced, and the exact message.
struct BadInput {
  const char* name;
  const char* from;
  const char* to;
  const char* message;
};

const BadInput kBadInputs[] = {
    {"TypoedKeySuggestsTheClosestKey1", "vehicles:", "vehicels:",
     "s.yaml:5: key 'vehicels': unknown key 'vehicels' (did you mean 'vehicles'?)"},
    {"TypoedKeySuggestsTheClosestKey2", "yaw_deg: 0", "yaw_dge: 0",
     "s.yaml:13: key 'vehicles[1].start.yaw_dge': unknown key 'yaw_dge' "
     "(did you mean 'yaw_deg'?)"},
    {"UnknownKeyFarFromAnyListsTheKnownKeys", "    fovy_deg: 60\n",
     "    fovy_deg: 60\n    zoom: 2\n",
     "s.yaml:18: key 'cameras[0].zoom': unknown key 'zoom' (known: name, vehicle, mode, ir, "
     "mount, fovy_deg, width, height, rate_hz, depth, segmentation, injectors, perception)"},
    {"NegativeRate", "rate_hz: 15", "rate_hz: -5",
     "s.yaml:18: key 'cameras[0].rate_hz': rate_hz must be > 0, got -5"},
    {"RateFasterThanThePhysics", "rate_hz: 15", "rate_hz: 600",
     "s.yaml:18: key 'cameras[0].rate_hz': rate_hz 600 is faster than the physics rate "
     "(500 Hz, physics_dt 0.002)"},
    {"WrongTypes1", "duration: 30", "duration: abc",
     "s.yaml:2: key 'duration': expected a number, got 'abc'"},
    {"WrongTypes2", "duration: 30", "duration: \"30\"",
     "s.yaml:2: key 'duration': expected a number, got the string '30'"},
    {"WrongTypes3", "position: [-20, 0, 30]", "position: [-20, x, 30]",
     "s.yaml:12: key 'vehicles[1].start.position[1]': expected a number, got 'x'"},
    {"WrongTypes4", "position: [-20, 0, 30]", "position: [-20, 0]",
     "s.yaml:12: key 'vehicles[1].start.position': expected a list of 3 numbers, got 2 "
     "items"},
    {"WrongTypes5", "    rate_hz: 15\n", "    rate_hz: 15\n    depth: yes\n",
     "s.yaml:19: key 'cameras[0].depth': expected true or false, got 'yes'"},
    {"WrongTypes6", "cameras:\n  - name: nose", "cameras:\n  - name: [nose]",
     "s.yaml:15: key 'cameras[0].name': expected a string, got a list"},
    {"WrongTypes7", "    start:\n      position: [-20, 0, 30]\n      yaw_deg: 0\n",
     "    start: 5\n", "s.yaml:11: key 'vehicles[1].start': expected a mapping, got '5'"},
    {"WrongTypes8", "name: test-run\n", "name: test-run\nseed: -1\n",
     "s.yaml:2: key 'seed': expected a non-negative integer, got '-1'"},
    {"OutOfRangeValues1", "fovy_deg: 60", "fovy_deg: 179",
     "s.yaml:17: key 'cameras[0].fovy_deg': fovy_deg must be < 179, got 179"},
    {"OutOfRangeValues2", "speed: 6", "speed: 31",
     "s.yaml:9: key 'vehicles[0].path[0].speed': speed must be <= 30, got 31"},
    {"OutOfRangeValues3", "    rate_hz: 15\n", "    rate_hz: 15\n    width: 8\n",
     "s.yaml:19: key 'cameras[0].width': width must be >= 16, got 8"},
    {"OutOfRangeValues4", "    rate_hz: 15\n", "    rate_hz: 15\n    width: 640.5\n",
     "s.yaml:19: key 'cameras[0].width': expected an integer, got '640.5'"},
    {"OutOfRangeValues5", "duration: 30\n", "duration: 30\nphysics_dt: 0.02\n",
     "s.yaml:3: key 'physics_dt': physics_dt must be <= 0.01, got 0.02"},
    {"OutOfRangeValues6", "duration: 30\n", "duration: 30\nmetrics_after: 30\n",
     "s.yaml:3: key 'metrics_after': metrics_after must be < 30, got 30"},
    {"OutOfRangeValues7", "duration: 30", "duration: 0",
     "s.yaml:2: key 'duration': duration must be > 0, got 0"},
    {"OutOfRangeValues8", "start: {position: [0, 0, 30]}",
     "start: {position: [0, 0, 30]}\n    livery: [1, 0.5, 2]",
     "s.yaml:8: key 'vehicles[0].livery[2]': livery[2] must be <= 1, got 2"},
    {"MissingRequiredKeyIsReportedAtItsParentMapping1", "duration: 30\n", "",
     "s.yaml:1: key 'duration': required key is missing"},
    {"MissingRequiredKeyIsReportedAtItsParentMapping2", "target: leader", "latency_ms: 20",
     "s.yaml:19: key 'cameras[0].perception.target': required key is missing"},
    {"MissingRequiredKeyIsReportedAtItsParentMapping3", "      position: [-20, 0, 30]\n", "",
     "s.yaml:11: key 'vehicles[1].start.position': required key is missing"},
    {"DuplicateKeyInAMapping", "duration: 30\n", "duration: 30\nduration: 40\n",
     "s.yaml:3: key 'duration': duplicate key (first given at line 2)"},
    {"BadNames1", "name: test-run", "name: test run",
     "s.yaml:1: key 'name': name must match [A-Za-z0-9_-]+, got 'test run'"},
    {"BadNames2", "  - name: leader", "  - name: lead-er",
     "s.yaml:6: key 'vehicles[0].name': name must match [A-Za-z0-9_]+, got 'lead-er'"},
    {"UndefinedVehicleInCamera", "vehicle: follower", "vehicle: folower",
     "s.yaml:16: key 'cameras[0].vehicle': vehicle 'folower' is not defined "
     "(did you mean 'follower'?)"},
    {"UndefinedCameraInEvent1", "camera: follower/nose", "camera: follower/tail",
     "s.yaml:26: key 'events[0].camera': camera 'follower/tail' is not defined (cameras "
     "are named '<vehicle>/<camera>') (known: follower/nose)"},
    {"UndefinedCameraInEvent2", "camera: follower/nose", "camera: follower/nsoe",
     "s.yaml:26: key 'events[0].camera': camera 'follower/nsoe' is not defined (cameras "
     "are named '<vehicle>/<camera>') (did you mean 'follower/nose'?)"},
    {"DuplicateVehicleNames", "name: follower", "name: leader",
     "s.yaml:10: key 'vehicles[1].name': duplicate vehicle name 'leader' (first at line 6)"},
    {"DuplicateCameraOnAVehicle", "controllers:\n",
     "  - {name: nose, vehicle: follower}\ncontrollers:\n",
     "s.yaml:21: key 'cameras[1].name': duplicate camera 'nose' on vehicle 'follower' "
     "(first at line 15)"},
    {"UnknownMetric", "metric: formation_error_rms", "metric: formation_eror_rms",
     "s.yaml:28: key 'expectations[0].metric': unknown metric 'formation_eror_rms' "
     "(did you mean 'formation_error_rms'?)"},
    {"ExpectationBounds1", "{metric: formation_error_rms, max: 1.5}", "{metric: time_lost_s}",
     "s.yaml:28: key 'expectations[0]': an expectation needs min, max or both"},
    {"ExpectationBounds2", "max: 1.5}", "min: 2, max: 1.5}",
     "s.yaml:28: key 'expectations[0].min': min (2) must be <= max (1.5)"},
    {"ControllerOnVehicleWithPath", "    vehicle: follower\n    camera: nose",
     "    vehicle: leader\n    camera: nose",
     "s.yaml:23: key 'controllers[0].vehicle': vehicle 'leader' flies a path (vehicle at "
     "line 6); a vehicle with a controller must not also have one"},
    {"SecondControllerOnAVehicle", "events:\n", "  - {vehicle: follower, camera: nose}\nevents:\n",
     "s.yaml:25: key 'controllers[1].vehicle': vehicle 'follower' already has a "
     "controller (at line 22)"},
    {"PerceptionTargetMustBeAnotherVehicle", "target: leader", "target: follower",
     "s.yaml:20: key 'cameras[0].perception.target': target must be a vehicle other than "
     "the camera's own ('follower')"},
    {"EventTimesAndTypes1", "to: 12", "to: 31",
     "s.yaml:26: key 'events[0].to': to must be <= 30, got 31"},
    {"EventTimesAndTypes2", "to: 12", "to: 9",
     "s.yaml:26: key 'events[0].to': to must be > from (10), got 9"},
    {"EventTimesAndTypes3", "from: 10", "from: -1",
     "s.yaml:26: key 'events[0].from': from must be >= 0, got -1"},
    {"EventTimesAndTypes4", "type: camera_blackout", "type: camera_blackot",
     "s.yaml:26: key 'events[0].type': unknown event type 'camera_blackot' "
     "(did you mean 'camera_blackout'?)"},
    {"EventTimesAndTypes5", "camera: follower/nose", "vehicle: leader",
     "s.yaml:26: key 'events[0].vehicle': unknown key 'vehicle' (known: type, camera, "
     "from, to)"},
    {"PathChangeNeedsAPathFlownVehicle",
     "  - {type: camera_blackout, camera: follower/nose, from: 10, to: 12}",
     "  - {type: path_change, at: 5, vehicle: follower, path: "
     "[{position: [0, 0, 10]}]}",
     "s.yaml:26: key 'events[0].vehicle': vehicle 'follower' is flown by a controller; "
     "path_change needs a vehicle that flies a path"},
    {"ChoicesSuggestTheClosest", "start: {position: [0, 0, 30]}",
     "type: quadrotr\n    start: {position: [0, 0, 30]}",
     "s.yaml:7: key 'vehicles[0].type': unknown vehicle type 'quadrotr' "
     "(did you mean 'quadrotor'?)"},
    {"SeedsAreNonNegativeAndDistinct1", "duration: 30\n", "duration: 30\nseeds: [1, 2, 1]\n",
     "s.yaml:3: key 'seeds[2]': seed 1 is listed twice"},
    {"SeedsAreNonNegativeAndDistinct2", "duration: 30\n", "duration: 30\nseeds: []\n",
     "s.yaml:3: key 'seeds': seeds must list at least one seed"},
    {"LayoutAndCrowdKeys1", "duration: 30\n", "duration: 30\nlayout: {tres: 3}\n",
     "s.yaml:3: key 'layout.tres': unknown key 'tres' (did you mean 'trees'?)"},
    {"LayoutAndCrowdKeys2", "duration: 30\n", "duration: 30\nlayout: {trees: -2}\n",
     "s.yaml:3: key 'layout.trees': trees must be >= 0, got -2"},
    {"LayoutAndCrowdKeys3", "duration: 30\n", "duration: 30\nlayout: {tree_height_m: [9, 5]}\n",
     "s.yaml:3: key 'layout': tree_height_m must be [lo, hi] with 0 < lo <= hi"},
    {"LayoutAndCrowdKeys4", "duration: 30\n", "duration: 30\ncrowd: {speed_mps: [1]}\n",
     "s.yaml:3: key 'crowd.speed_mps': expected a list of 2 numbers, got 1 items"},
    {"LayoutAndCrowdKeys5", "duration: 30\n", "duration: 30\ncrowd: {standing_fraction: 2}\n",
     "s.yaml:3: key 'crowd.standing_fraction': standing_fraction must be <= 1, got 2"},
    {"LayoutAndCrowdKeys6", "duration: 30\n", "duration: 30\nlayout: {paths: 0}\n",
     "s.yaml:3: key 'layout': driving_cars need at least one path"},
};

class BadInputTest : public LoaderTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(BadInputTest, IsReportedWithFileLineAndKey) {
  const BadInput& c = GetParam();
  EXPECT_EQ(Error(Valid(c.from, c.to)), c.message);
}

INSTANTIATE_TEST_SUITE_P(Loader, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return std::string(info.param.name);
                         });

TEST_F(LoaderTest, EmptyValuesAndEmptyLists) {
  EXPECT_EQ(Error(Valid("expectations:\n  - {metric: formation_error_rms, max: 1.5}\n",
                        "expectations:\n")),
            "s.yaml:27: key 'expectations': expected a list, got an empty value");
  EXPECT_EQ(Error("name: a\nduration: 1\nworld: world.xml\nvehicle_template: quad.xml\n"
                  "vehicles: []\n"),
            "s.yaml:5: key 'vehicles': vehicles must not be empty");
}

TEST_F(LoaderTest, DefaultScenarioResolvesAgainstTheDataRoot) {
  // The fixture's data root has no worlds/open_field.xml.
  const StatusOr<Scenario> r = LoadDefaultScenario();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            "<default:scenarios/leader_follower.yaml>:11: key 'world': world file "
            "'open_field.xml' not found (looked in " +
                (data_ / "scenarios" / "open_field.xml").string() + ", " +
                (data_ / "worlds" / "open_field.xml").string() + ")");
}

TEST_F(LoaderTest, MissingWorldFileListsWhereItLooked) {
  EXPECT_EQ(Error(Valid("world: world.xml", "world: nope.xml")),
            "s.yaml:3: key 'world': world file 'nope.xml' not found (looked in " +
                (dir_ / "nope.xml").string() + ", " + (data_ / "worlds" / "nope.xml").string() +
                ")");
  EXPECT_EQ(Error(Valid("vehicle_template: quad.xml\n", "")),
            "s.yaml:1: key 'vehicle_template': vehicle template file 'quadrotor.xml' not found "
            "(looked in " +
                (dir_ / "quadrotor.xml").string() + ", " +
                (data_ / "worlds" / "quadrotor.xml").string() + ")");
}

TEST_F(LoaderTest, NotYaml) {
  const fs::path p = dir_ / "bad.yaml";
  Write(p, "name: x\nvehicles: [1, 2\nduration: 3\n");
  const StatusOr<Scenario> r = LoadScenarioFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            p.string() + ":3: not valid YAML: end of sequence flow not found");
}

TEST_F(LoaderTest, NotAMapping) {
  EXPECT_EQ(Error("- a\n- b\n"), "s.yaml:1: not a YAML mapping (got a list)");
  EXPECT_EQ(Error("# a comment\njust some text\n"), "s.yaml:2: not a YAML mapping (got a scalar)");
  EXPECT_EQ(Error("# nothing here\n"), "s.yaml: not a YAML mapping (the file is empty)");
  EXPECT_EQ(Error(std::string(kValid) + "---\nname: other\n"),
            "s.yaml:30: more than one YAML document");
}

TEST_F(LoaderTest, FileThatDoesNotExist) {
  const fs::path p = dir_ / "nope.yaml";
  const StatusOr<Scenario> r = LoadScenarioFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), p.string() + ": scenario file not found");
}

TEST_F(LoaderTest, CameraReferenceWithNoCamerasDefined) {
  std::string text = Valid(
      "cameras:\n  - name: nose\n    vehicle: follower\n    fovy_deg: 60\n"
      "    rate_hz: 15\n    perception:\n      target: leader\n",
      "");
  Replace(text, "controllers:\n  - type: formation\n    vehicle: follower\n    camera: nose\n", "");
  EXPECT_EQ(Error(text),
            "s.yaml:15: key 'events[0].camera': camera 'follower/nose' is not defined (cameras "
            "are named '<vehicle>/<camera>') (none are defined)");
}

TEST_F(LoaderTest, UndefinedVehicleAndCameraInController) {
  EXPECT_EQ(
      Error(Valid("    vehicle: follower\n    camera: nose", "    vehicle: x\n    camera: nose")),
      "s.yaml:23: key 'controllers[0].vehicle': vehicle 'x' is not defined (known: leader, "
      "follower)");
  EXPECT_EQ(Error(Valid("    camera: nose\n", "    camera: tail\n")),
            "s.yaml:24: key 'controllers[0].camera': camera 'tail' is not defined on vehicle "
            "'follower' (known: nose)");
}

TEST_F(LoaderTest, ControllerCameraNeedsPerception) {
  std::string text = Valid("    perception:\n      target: leader\n", "");
  EXPECT_EQ(Error(text),
            "s.yaml:22: key 'controllers[0].camera': camera 'follower/nose' has no perception "
            "block");
}

}  // namespace
}  // namespace uavtb::scenarios
