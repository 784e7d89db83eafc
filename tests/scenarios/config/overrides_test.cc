// --set overrides: the paths they name, the entries they select or append,
// and their errors (and a bad value reported as any other, with the override).
#include "uavtb/scenarios/config/overrides.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "loader_fixture.h"

namespace uavtb::scenarios {
namespace {

constexpr char kDoc[] = R"(vehicles:
  - {name: leader, start: {position: [0, 0, 30]}}
  - {name: follower, start: {position: [-20, 0, 30]}}
cameras:
  - {name: nose, vehicle: follower, injectors: [{type: jpeg, quality: 50}]}
  - {name: nose, vehicle: leader}
)";

// The document after the override, or the error's message.
struct Applied {
  YAML::Node root;
  std::string error;
};
Applied ApplyTo(const std::string& text) {
  Applied a{YAML::Load(kDoc), ""};
  const StatusOr<ScenarioOverride> o = ParseOverride(text);
  if (!o.ok()) return {a.root, "parse: " + o.status().message()};
  if (const Status st = ApplyOverride(a.root, o.value()); !st.ok()) a.error = st.message();
  return a;
}
std::string Apply(const std::string& text) { return ApplyTo(text).error; }

TEST(OverridesTest, KeysAndSelectorsReachTheirValue) {
  Applied a = ApplyTo("navigation.model=truth");
  ASSERT_EQ(a.error, "");
  EXPECT_EQ(a.root["navigation"]["model"].as<std::string>(), "truth");
  a = ApplyTo("vehicles[leader].start.position=[1, 2, 3]");
  ASSERT_EQ(a.error, "");
  EXPECT_EQ(a.root["vehicles"][0]["start"]["position"][2].as<double>(), 3);
  EXPECT_EQ(a.root["vehicles"][1]["start"]["position"][0].as<double>(), -20);
  a = ApplyTo("vehicles[1].name=f2");
  EXPECT_EQ(a.root["vehicles"][1]["name"].as<std::string>(), "f2");
  a = ApplyTo("cameras[follower/nose].injectors[jpeg].quality=30");
  ASSERT_EQ(a.error, "");
  EXPECT_EQ(a.root["cameras"][0]["injectors"][0]["quality"].as<int>(), 30);
  a = ApplyTo("cameras[leader/nose].injectors[+gaussian_noise].variance=0.02");
  ASSERT_EQ(a.error, "");
  const YAML::Node added = a.root["cameras"][1]["injectors"];
  ASSERT_TRUE(added.IsSequence());
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0]["type"].as<std::string>(), "gaussian_noise");
  EXPECT_EQ(added[0]["variance"].as<double>(), 0.02);
  // A second `+` appends another entry.
  a = ApplyTo("cameras[follower/nose].injectors[+jpeg].quality=10");
  EXPECT_EQ(a.root["cameras"][0]["injectors"].size(), 2u);
}

TEST(OverridesTest, ErrorsNameTheOverride) {
  EXPECT_EQ(Apply("navigation.model"),
            "parse: --set navigation.model: expected KEY=VALUE (e.g. navigation.model=truth)");
  EXPECT_EQ(Apply("=1"), "parse: --set =1: the key is empty");
  EXPECT_EQ(Apply("vehicles[chaser].name=x"),
            "--set vehicles[chaser].name=x: 'vehicles' has no entry 'chaser'");
  EXPECT_EQ(Apply("cameras[nose].rate_hz=30"),
            "--set cameras[nose].rate_hz=30: 'cameras' has 2 entries 'nose' (name one by index or "
            "as <vehicle>/<name>)");
  EXPECT_EQ(Apply("vehicles[5].name=x"),
            "--set vehicles[5].name=x: 'vehicles' has 2 entries, no [5]");
  EXPECT_EQ(Apply("vehicles.name=x"),
            "--set vehicles.name=x: 'vehicles.name': its parent is not a mapping");
  EXPECT_EQ(Apply("cameras[0].name.x[1]=2"),
            "--set cameras[0].name.x[1]=2: 'cameras[0].name.x': its parent is not a mapping");
  EXPECT_EQ(Apply("a..b=1"), "--set a..b=1: bad key (misplaced '.')");
  EXPECT_EQ(Apply("a.b=[1, 2"),
            "--set a.b=[1, 2: the value is not YAML (end of sequence flow not found)");
}

TEST_F(LoaderTest, OverriddenValuesAreValidatedAndNamed) {
  const StatusOr<Scenario> ok =
      LoadScenarioText(kValid, "s.yaml", dir_, {{"navigation.model", "truth"}, {"duration", "12"}});
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->navigation.model, sim::NavigationOptions::Model::kTruth);
  EXPECT_EQ(ok->duration_s, 12);
  const StatusOr<Scenario> bad =
      LoadScenarioText(kValid, "s.yaml", dir_, {{"cameras[nose].rate_hz", "-5"}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(),
            "s.yaml:18: key 'cameras[0].rate_hz': rate_hz must be > 0, got -5 (with --set "
            "cameras[nose].rate_hz=-5)");
}

}  // namespace
}  // namespace uavtb::scenarios
