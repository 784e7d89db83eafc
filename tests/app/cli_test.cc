// The command line on bad input: one clear message naming file, line and key,
// exit code 2, and no output folder created.
#include "support/cli.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using uavtb::testing::CliResult;
using uavtb::testing::RunCli;

class CliBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavtb_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ifstream in(fs::path(UAVTB_SOURCE_DIR) / "scenarios" / "leader_follower.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    good_ = ss.str();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the default scenario with `from` replaced by `to` (first occurrence).
  fs::path Variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = good_;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  void ExpectRejected(const fs::path& file, const std::string& needle) {
    const fs::path out = dir_ / "out";
    const CliResult r = RunCli("run " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "output written for bad input";
    // One message: a single line.
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }

  fs::path dir_;
  std::string good_;
};

TEST_F(CliBadInputTest, TypoedKey) {
  ExpectRejected(Variant("typo.yaml", "duration:", "duraton:"), "did you mean 'duration'");
}

TEST_F(CliBadInputTest, BadInjectorOptionsAndNames) {
  ExpectRejected(
      Variant("occlusion.yaml", "    rate_hz: 15\n",
              "    rate_hz: 15\n    injectors: [{type: occlusion, fraction_max: 1.5}]\n"),
      "key 'cameras[0].injectors[0].fraction_max': fraction_max must be <= 1, got 1.5");
  ExpectRejected(
      Variant("variance.yaml", "    rate_hz: 15\n",
              "    rate_hz: 15\n    injectors: [{type: speckle_noise, variance: -0.2}]\n"),
      "key 'cameras[0].injectors[0].variance': variance must be >= 0, got -0.2");
  ExpectRejected(Variant("name.yaml", "    rate_hz: 15\n",
                         "    rate_hz: 15\n    injectors: [{type: rolling_shuter}]\n"),
                 "unknown injector 'rolling_shuter' (did you mean 'rolling_shutter'?)");
}

TEST_F(CliBadInputTest, NegativeRate) {
  ExpectRejected(Variant("rate.yaml", "rate_hz: 15", "rate_hz: -15"), "rate_hz");
}

TEST_F(CliBadInputTest, MissingWorldFile) {
  ExpectRejected(Variant("world.yaml", "open_field.xml", "no_such_world.xml"), "no_such_world.xml");
}

TEST_F(CliBadInputTest, NotYaml) {
  const fs::path p = dir_ / "binary.yaml";
  std::ofstream(p) << "{{{ [ this is : not yaml\n\t: - ]";
  ExpectRejected(p, ":");
}

TEST_F(CliBadInputTest, BadArgumentIsExitTwo) {
  const CliResult r = RunCli("run --seed notanumber");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
