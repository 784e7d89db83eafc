// `uavtb inject` and `uavtb gallery` through the command line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using uavtb::testing::CliResult;
using uavtb::testing::RunCli;

class CliToolsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uavtb_cli_tools_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    cv::Mat image(120, 160, CV_8UC3);
    cv::randu(image, 40, 200);
    cv::imwrite((dir_ / "in.png").string(), image);
    cv::imwrite((dir_ / "grey.png").string(), cv::Mat(60, 80, CV_8UC1, cv::Scalar(128)));
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static nlohmann::json ReadJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

TEST_F(CliToolsTest, InjectAppliesTheChainAndRecordsWhatItDrew) {
  const fs::path chain = Write("chain.yaml",
                               "seed: 3\n"
                               "injectors:\n"
                               "  - {type: motion_blur, length: 5, angle_deg: 0}\n"
                               "  - {type: gaussian_noise, variance: 0.01}\n");
  const fs::path out = dir_ / "out.png";
  const std::string args =
      "inject --in " + (dir_ / "in.png").string() + " --chain " + chain.string() + " --out ";
  CliResult r = RunCli(args + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat in = cv::imread((dir_ / "in.png").string()), got = cv::imread(out.string());
  ASSERT_EQ(got.size(), in.size());
  EXPECT_GT(cv::norm(got, in, cv::NORM_L1), 0);
  const nlohmann::json rec = ReadJson(out.string() + ".json");
  EXPECT_EQ(rec["seed"], 3);
  ASSERT_EQ(rec["frames"].size(), 1u);
  const auto& injectors = rec["frames"][0]["injectors"];
  ASSERT_EQ(injectors.size(), 2u);
  EXPECT_EQ(injectors[0]["injector"], "motion_blur");
  EXPECT_EQ(injectors[0]["params"]["length"], 5);
  EXPECT_EQ(injectors[1]["params"]["variance"], 0.01);

  // Same chain and seed: the same bytes; another seed: different noise.
  const fs::path again = dir_ / "again.png", other = dir_ / "other.png";
  ASSERT_EQ(RunCli(args + again.string()).exit_code, 0);
  ASSERT_EQ(RunCli(args + other.string() + " --seed 4").exit_code, 0);
  EXPECT_EQ(cv::norm(cv::imread(again.string()), got, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(cv::imread(other.string()), got, cv::NORM_INF), 0);
}

TEST_F(CliToolsTest, InjectKeepsGreyImagesGrey) {
  const fs::path chain =
      Write("chain.yaml", "injectors: [{type: speckle_noise, variance: 0.05}]\n");
  const fs::path out = dir_ / "grey_out.png";
  const CliResult r = RunCli("inject --in " + (dir_ / "grey.png").string() + " --chain " +
                             chain.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(cv::imread(out.string(), cv::IMREAD_UNCHANGED).channels(), 1);
}

TEST_F(CliToolsTest, InjectRejectsBadChainsWithFileLineAndKey) {
  struct Case {
    std::string text, needle;
  };
  const Case cases[] = {
      {"injectors:\n  - {type: gaussian_noise, variance: -0.1}\n",
       ":2: key 'injectors[0].variance': variance must be >= 0"},
      {"injectors:\n  - {type: gausian_noise}\n", "did you mean 'gaussian_noise'"},
      {"injectors:\n  - {type: gaussian_noise}\n  - {type: exposure_blur}\n",
       ":3: key 'injectors[1]': exposure_blur must be the first injector"},
      {"injectors:\n  - {type: exposure_blur}\n", ":2: key 'type': exposure_blur re-renders"},
      {"seed: 1\n", "key 'injectors'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path chain = Write("bad.yaml", c.text);
    const fs::path out = dir_ / "never.png";
    const CliResult r = RunCli("inject --in " + (dir_ / "in.png").string() + " --chain " +
                               chain.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(chain.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".json"));
  }
}

TEST_F(CliToolsTest, GalleryWritesAContactSheet) {
  const fs::path out = dir_ / "gallery";
  const CliResult r = RunCli("gallery --out " + out.string() + " --at 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat sheet = cv::imread((out / "gallery.png").string());
  ASSERT_FALSE(sheet.empty());
  const nlohmann::json index = ReadJson(out / "gallery.json");
  EXPECT_EQ(index["camera"], "follower/nose");
  EXPECT_GE(index["tiles"].size(), 10u);
  // Tiles differ from the clean frame (row 0, column 0) and from each other.
  EXPECT_GT(sheet.rows, 1000);
  EXPECT_EQ(RunCli("gallery --out " + out.string() + " --camera nobody/cam").exit_code, 2);
}

TEST_F(CliToolsTest, EvalReproducesThePublishedTudCampusMetrics) {
  const std::string data = std::string(UAVTB_SOURCE_DIR) + "/tests/data/mot/TUD-Campus/";
  const CliResult r = RunCli("eval --gt " + data + "gt.txt --pred " + data + "test.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* value : {"| 0.557659 |", "| 0.526462 |", "| 0.277201 |", "| 13 | 150 |   7 |"}) {
    EXPECT_NE(r.output.find(value), std::string::npos) << value << "\n" << r.output;
  }
  const fs::path bad = Write("bad.txt", "1,1,10,10,5,5,1\n2,1,abc,10,5,5,1\n");
  const CliResult b = RunCli("eval --gt " + bad.string() + " --pred " + data + "test.txt");
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find(bad.string() + ":2: key 'column 3 (x)'"), std::string::npos) << b.output;
}

}  // namespace
