// `uavtb regress` through the command line: verdicts, JUnit XML, the HTML
// report, baselines and bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using uavtb::testing::CliResult;
using uavtb::testing::ReadText;
using uavtb::testing::RunCli;

size_t Count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++n;
  }
  return n;
}

class CliRegressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uavtb_cli_regress_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "suite");
    default_ = ReadText(fs::path(UAVTB_SOURCE_DIR) / "scenarios" / "leader_follower.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The default scenario, 8 s long, under another name, with replacements.
  void Scenario(const std::string& file, const std::string& name,
                std::vector<std::pair<std::string, std::string>> edits = {}) {
    std::string text = default_;
    edits.insert(edits.begin(), {{"name: leader_follower\n", "name: " + name + "\n"},
                                 {"duration: 60", "duration: 8"}});
    for (const auto& [from, to] : edits) {
      const auto pos = text.find(from);
      ASSERT_NE(pos, std::string::npos) << from;
      text.replace(pos, from.size(), to);
    }
    std::ofstream(dir_ / "suite" / file) << text;
  }
  CliResult Regress(const std::string& args) {
    return RunCli("regress " + (dir_ / "suite").string() + " --no-video -j 2 --out " +
                  (dir_ / "out").string() + " " + args);
  }

  fs::path dir_;
  std::string default_;
};

TEST_F(CliRegressTest, VerdictsJunitAndHtml) {
  Scenario("a.yaml", "pass_a", {{"seed: 1\n", "seeds: [1, 2]\n"}});
  Scenario(
      "b.yaml", "fail_b",
      {{"{metric: formation_error_rms, max: 1.5}", "{metric: formation_error_rms, max: 0.001}"}});
  const CliResult r = Regress("");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("2 of 3 runs passed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expectation formation_error_rms"), std::string::npos) << r.output;

  const std::string junit = ReadText(dir_ / "out" / "junit.xml");
  EXPECT_EQ(junit.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  EXPECT_EQ(Count(junit, "<testcase "), 3u);
  EXPECT_EQ(Count(junit, "</testcase>"), 3u);
  EXPECT_EQ(Count(junit, "<failure "), 1u);
  EXPECT_NE(junit.find("tests=\"3\" failures=\"1\" errors=\"0\""), std::string::npos);
  EXPECT_NE(junit.find("bound &lt;= 0.001"), std::string::npos) << "escaped bound";
  EXPECT_EQ(junit.find("<= 0.001"), std::string::npos) << "unescaped < in XML";

  // Every plot the HTML shows exists beside it.
  const std::string html = ReadText(dir_ / "out" / "report.html");
  EXPECT_EQ(Count(html, "<tr><td>"), 3u);
  const std::regex img("<img src=\"([^\"]+)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / (*it)[1].str())) << (*it)[1].str();
    ++images;
  }
  EXPECT_EQ(images, 9);  // three plots per run
  EXPECT_TRUE(fs::exists(dir_ / "out" / "pass_a" / "seed2" / "report.json"));
}

TEST_F(CliRegressTest, BaselineIsWrittenThenHeldThenBroken) {
  Scenario("a.yaml", "base_a");
  const std::string baseline = "--baseline " + (dir_ / "base").string();
  CliResult r = Regress(baseline + " --update-baseline");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path file = dir_ / "base" / "baseline.json";
  nlohmann::json j = nlohmann::json::parse(ReadText(file));
  ASSERT_TRUE(j["runs"].contains("base_a/seed1"));
  EXPECT_EQ(j["tolerances"]["default"]["rel"], 0.05);
  // The same run again: within tolerance (it is deterministic).
  r = Regress(baseline);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // A stored value 50 % off: the baseline check fails and names the metric.
  j["runs"]["base_a/seed1"]["formation_error_rms"] =
      j["runs"]["base_a/seed1"]["formation_error_rms"].get<double>() * 1.5;
  std::ofstream(file) << j.dump(2);
  r = Regress(baseline);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("baseline formation_error_rms"), std::string::npos) << r.output;
}

// A sweep spec among the scenarios is a family of runs, one per grid point
// and seed, judged by the spec's bounds rather than the scenario's own
// expectations; its tags select it like a scenario's.
TEST_F(CliRegressTest, ASweepSpecIsOneRunPerPointAndSeedJudgedByItsBounds) {
  Scenario("a.yaml", "plain");
  std::ofstream(dir_ / "suite" / "s.yaml")
      << "name: family\n"
         "tags: [robust]\n"
         "scenario: a.yaml\n"
         "seeds: [1, 2]\n"
         "metrics:\n"
         "  - {metric: formation_error_rms, max: 1.5}\n"
         "  - {metric: longest_lost_s, max: 1.0}\n"
         "  - {metric: formation_error_max}\n"
         "axes:\n"
         "  - key: cameras[follower/nose].injectors[+gaussian_noise].variance\n"
         "    levels: [none, 0.5]\n";
  CliResult r = Regress("--tag robust");
  // Variance 0.5 hides the leader: that point fails on both seeds.
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("2 of 4 runs passed (1 scenarios skipped by tag)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("cameras[follower/nose].injectors[+gaussian_noise].variance=0.5"),
            std::string::npos)
      << r.output;
  const std::string junit = ReadText(dir_ / "out" / "junit.xml");
  EXPECT_EQ(Count(junit, "<testcase "), 4u);
  EXPECT_NE(junit.find("tests=\"4\" failures=\"2\""), std::string::npos) << junit;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("(family/[a-z_]+/p0001)"))) << r.output;
  const std::string point = m[1].str();
  EXPECT_TRUE(fs::exists(dir_ / "out" / point / "seed2" / "report.json"));
  // Only the spec's two bounds are checked: the scenario's own three
  // expectations (formation_error_max among them) are not.
  const std::string summary = ReadText(dir_ / "out" / "summary.txt");
  EXPECT_EQ(summary.find("formation_error_max"), std::string::npos) << summary;
  EXPECT_EQ(Count(summary, "longest_lost_s"), 2u) << summary;  // the failing point's two seeds
  // Skipped by its tag, the spec leaves the scenario alone.
  r = Regress("--skip-tag robust");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 1 runs passed (1 scenarios skipped by tag)"), std::string::npos)
      << r.output;
}

TEST_F(CliRegressTest, BadInputIsExitTwoAndRunsNothing) {
  Scenario("a.yaml", "ok_a");
  Scenario("b.yaml", "bad_b", {{"duration: 8", "duraton: 8"}});
  CliResult r = Regress("");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("b.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'duration'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  r = Regress("--update-baseline");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
