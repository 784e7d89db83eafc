// Sweep specs, the grid's order and the breakdown rule (the runs themselves:
// tests/app/cli_sweep_test.cc).
#include "uavtb/workflows/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;

class SweepSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavtb_sweep_spec_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  StatusOr<SweepSpec> Load(const std::string& text) {
    std::ofstream(dir_ / "s.yaml") << text;
    return LoadSweepSpec(dir_ / "s.yaml");
  }
  std::string Error(const std::string& text) {
    const StatusOr<SweepSpec> s = Load(text);
    EXPECT_FALSE(s.ok());
    return s.ok() ? "" : s.status().message();
  }
  std::string File() const { return (dir_ / "s.yaml").string(); }
  static std::string Scenario() {
    return std::string(UAVTB_SOURCE_DIR) + "/scenarios/leader_follower_short.yaml";
  }
  fs::path dir_;
};

TEST_F(SweepSpecTest, ASpecLoadsWithItsVariantsAxesAndDefaults) {
  const StatusOr<SweepSpec> s = Load("scenario: " + Scenario() + R"(
set: {duration: 10}
variants:
  - {name: blob}
  - {name: slow, set: {"cameras[0].rate_hz": 7.5}}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: time_tracked_fraction}
axes:
  - {key: "cameras[0].injectors[+gaussian_noise].variance", levels: [none, 0.01, 2e-2]}
  - {key: navigation.model, levels: [truth, gnss_ins], label: navigation}
)");
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->name, "s");  // the file's stem
  ASSERT_EQ(s->variants.size(), 2u);
  EXPECT_EQ(s->variants[1].set.size(), 2u);  // the spec's set, then the variant's
  EXPECT_EQ(s->variants[1].set[1].key, "cameras[0].rate_hz");
  EXPECT_EQ(s->seeds, (std::vector<std::uint64_t>{1, 2, 3}));  // the scenario's seeds
  ASSERT_EQ(s->axes.size(), 2u);
  EXPECT_EQ(s->axes[0].levels, (std::vector<std::string>{"none", "0.01", "2e-2"}));
  EXPECT_EQ(s->axes[0].label, s->axes[0].key);
  EXPECT_EQ(s->axes[1].label, "navigation");
  EXPECT_FALSE(s->metrics[1].bounded());
}

TEST_F(SweepSpecTest, BadInputNamesFileLineAndKey) {
  const std::string head =
      "scenario: " + Scenario() + "\nmetrics: [{metric: formation_error_rms}]\n";
  EXPECT_EQ(Error(head + "axes:\n  - {key: \"cameras[tail].rate_hz\", levels: [10]}\n"),
            File() +
                ":4: key 'axes[0].levels[0]': variant 'leader_follower_short': --set "
                "cameras[tail].rate_hz=10: 'cameras' has no entry 'tail'");
  EXPECT_EQ(Error(head + "axes:\n  - key: cameras[0].rate_hz\n    levels: [10, -5]\n"),
            File() + ":5: key 'axes[0].levels[1]': variant 'leader_follower_short': " + Scenario() +
                ":34: key 'cameras[0].rate_hz': rate_hz must be > 0, got -5 (with "
                "--set cameras[0].rate_hz=-5)");
  EXPECT_EQ(Error(head + "axes: []\n"),
            File() + ":3: key 'axes': axes must list at least one axis");
  EXPECT_EQ(
      Error("scenario: " + Scenario() + "\nmetrics: [{metric: formation_eror_rms}]\naxes: []\n"),
      File() +
          ":2: key 'metrics[0].metric': unknown metric 'formation_eror_rms' (did you "
          "mean 'formation_error_rms'?)");
  EXPECT_EQ(Error("scenario: nope.yaml\nmetrics: []\naxes: []\n"),
            File() + ":1: key 'scenario': scenario file '" + (dir_ / "nope.yaml").string() +
                "' not found");
}

TEST(SweepGridTest, TheFirstAxisIsSlowest) {
  SweepSpec s;
  s.axes = {{"a", {"1", "2"}, "a", 0}, {"b", {"x", "y", "z"}, "b", 0}};
  EXPECT_EQ(SweepGrid(s),
            (std::vector<SweepPoint>{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
}

TEST(SweepBreakdownTest, TheFirstLevelWhereMostSeedsFail) {
  const SweepMetric rms{"formation_error_rms", std::nullopt, 1.5};
  // Three seeds per level: one failing seed is not a breakdown, two are.
  EXPECT_EQ(BreakdownLevel(rms, {{0.5, 0.6, 0.7}, {0.9, 1.6, 0.8}, {1.7, 1.2, 1.8}, {9, 9, 9}}),
            std::optional<int>(2));
  EXPECT_EQ(BreakdownLevel(rms, {{0.5, 0.6, 0.7}, {1.4, 1.5, 1.5}}), std::nullopt);
  // A missing value (a metric without samples) fails a bounded metric.
  EXPECT_EQ(BreakdownLevel(rms, {{NAN, NAN, 0.5}}), std::optional<int>(0));
  // Even seeds: half is not a majority.
  EXPECT_EQ(BreakdownLevel(rms, {{2, 0.1}, {2, 2}}), std::optional<int>(1));
  const SweepMetric tracked{"time_tracked_fraction", 0.9, std::nullopt};
  EXPECT_EQ(BreakdownLevel(tracked, {{0.99, 0.95}, {0.5, 0.95}, {0.2, 0.1}}),
            std::optional<int>(2));
  const SweepMetric unbounded{"range_error_rms", std::nullopt, std::nullopt};
  EXPECT_EQ(BreakdownLevel(unbounded, {{100, 100}}), std::nullopt);
}

}  // namespace
}  // namespace uavtb::workflows
