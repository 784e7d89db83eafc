// `uavtb tune` through the command line: a small grid over two gains, its
// outputs, bad specs, and runs through a batch command (`--batch-command`,
// `uavtb tune-worker`).
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using uavtb::testing::CliResult;
using uavtb::testing::ReadText;
using uavtb::testing::RunCli;

class CliTuneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uavtb_cli_tune_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::string text = ReadText(fs::path(UAVTB_SOURCE_DIR) / "scenarios" / "leader_follower.yaml");
    text.replace(text.find("duration: 60"), 12, "duration: 8");
    std::ofstream(dir_ / "s.yaml") << text;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Spec(const std::string& body) const {
    std::ofstream(dir_ / "t.yaml") << "scenario: s.yaml\n" << body;
    return dir_ / "t.yaml";
  }

  fs::path dir_;
};

TEST_F(CliTuneTest, GridFindsTheBestPointAndWritesItsOutputs) {
  const fs::path spec = Spec(
      "seeds: [1]\n"
      "gains: {kp: [0.3, 0.9], kff: [0.5, 1.0]}\n"
      "cost: {formation_error_rms: 1.0}\n"
      "method: grid\n"
      "grid_points: 2\n"
      "budget: 4\n");
  const fs::path out = dir_ / "out";
  const CliResult r = RunCli("tune " + spec.string() + " -j 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadText(out / "tune.json"));
  EXPECT_EQ(j["evaluations"], 4);
  // The best of the grid is no worse than any point of it: read every row.
  std::istringstream csv(ReadText(out / "tune.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "evaluation,kp,kff,seed,formation_error_rms,cost");
  int rows = 0;
  double lowest = 1e300;
  while (std::getline(csv, line)) {
    ++rows;
    lowest = std::min(lowest, std::stod(line.substr(line.rfind(',') + 1)));
  }
  EXPECT_EQ(rows, 4);
  EXPECT_NEAR(j["best"]["cost"].get<double>(), lowest, 1e-9 * lowest);  // tune.csv has 10 digits
  // best.yaml is a valid scenario carrying the best gains.
  const CliResult v = RunCli("validate " + (out / "best.yaml").string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  // The gains read back exactly, and are written as the shortest text that does (0.3, not
  // 0.29999999999999999), so a user reading best.yaml sees the grid's numbers.
  const std::string best = ReadText(out / "best.yaml");
  const YAML::Node parsed = YAML::Load(best);
  for (const char* gain : {"kp", "kff"}) {
    const double want = j["best"]["gains"][gain].get<double>();
    EXPECT_EQ(parsed["controllers"][0]["gains"][gain].as<double>(), want) << best;
    const std::string key = std::string(gain) + ": ";
    const size_t at = best.find(key);
    ASSERT_NE(at, std::string::npos) << best;
    const size_t from = at + key.size();
    const std::string token = best.substr(from, best.find_first_of(",}\n", from) - from);
    EXPECT_LE(token.size(), j["best"]["gains"][gain].dump().size()) << token << "\n" << best;
  }
  EXPECT_TRUE(fs::exists(out / "cost.png"));
  EXPECT_TRUE(fs::exists(out / "landscape.png"));
}

TEST_F(CliTuneTest, BadSpecsNameFileLineAndKey) {
  struct Case {
    std::string body, needle;
  };
  const Case cases[] = {
      {"gains: {kq: [0, 1]}\ncost: {formation_error_rms: 1}\n", "t.yaml:2: key 'gains.kq'"},
      {"gains: {kp: [1, 0.5]}\ncost: {formation_error_rms: 1}\n", "high must be > low"},
      {"gains: {kp: [0, 1]}\ncost: {formation_eror_rms: 1}\n",
       "did you mean 'formation_error_rms'"},
      {"gains: {kp: [0, 1], kd: [0, 1]}\ncost: {formation_error_rms: 1}\nmethod: grid\nbudget: 4\n",
       "the grid has 9 points, more than the budget (4)"},
      {"gains: {kp: [0, 1]}\ncost: {formation_error_rms: 1}\nmethod: newton\n",
       "unknown tune method 'newton'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.body);
    const CliResult r = RunCli("tune " + Spec(c.body).string() + " --out " + (dir_ / "o").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
}

// A batch command that runs every line of the batch file, one after another.
constexpr char kSequentialBatch[] =
    "#!/bin/sh\n"
    "set -e\n"
    "n=$(wc -l < \"$1\"); k=0\n"
    "while [ \"$k\" -lt \"$n\" ]; do\n"
    "  \"$UAVTB\" tune-worker \"$UAVTB_TUNE_SPEC\" --batch \"$1\" --task \"$k\" > /dev/null\n"
    "  k=$((k + 1))\n"
    "done\n";

TEST_F(CliTuneTest, BatchCommandWritesWhatLocalRunsWrite) {
  const fs::path spec = Spec(
      "seeds: [1]\n"
      "held_out_seeds: [2]\n"
      "gains: {kp: [0.3, 0.9]}\n"
      "cost: {formation_error_rms: 1.0, formation_error_max: 0.2}\n"
      "method: grid\n"
      "grid_points: 2\n"
      "budget: 2\n");
  std::ofstream(dir_ / "seq.sh") << kSequentialBatch;
  const CliResult local =
      RunCli("tune " + spec.string() + " -j 2 --out " + (dir_ / "local").string());
  ASSERT_EQ(local.exit_code, 0) << local.output;
  const fs::path out = dir_ / "batch";
  const CliResult batch = RunCli("tune " + spec.string() + " --out " + out.string() +
                                 " --batch-command 'sh " + (dir_ / "seq.sh").string() + "'");
  ASSERT_EQ(batch.exit_code, 0) << batch.output;
  EXPECT_EQ(ReadText(out / "tune.csv"), ReadText(dir_ / "local" / "tune.csv"));
  EXPECT_EQ(ReadText(out / "tune.json"), ReadText(dir_ / "local" / "tune.json"));
  // Two batches: the scenario's gains and the grid (3 runs), then the held-out
  // seed for the scenario's gains and the best (2 runs).
  std::istringstream first(ReadText(out / "batches" / "batch-0000.jsonl"));
  std::string line;
  int lines = 0;
  while (std::getline(first, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["run"], lines);
    EXPECT_EQ(j["seed"], 1);
    EXPECT_TRUE(j["gains"].contains("kp")) << line;
    EXPECT_TRUE(fs::exists(fs::path(j["out"].get<std::string>()) / "report.json")) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 3);
  const std::string second = ReadText(out / "batches" / "batch-0001.jsonl");
  EXPECT_EQ(std::count(second.begin(), second.end(), '\n'), 2) << second;
  EXPECT_NE(second.find("\"seed\":2"), std::string::npos) << second;
}

TEST_F(CliTuneTest, BatchCommandFailuresNameTheRun) {
  const fs::path spec = Spec(
      "gains: {kp: [0.3, 0.9]}\ncost: {formation_error_rms: 1.0}\n"
      "method: grid\ngrid_points: 2\nbudget: 2\n");
  const std::string args = "tune " + spec.string() + " --out " + (dir_ / "o").string();
  // Succeeds without running anything: every run lacks its report.
  const CliResult none = RunCli(args + " --batch-command true");
  EXPECT_EQ(none.exit_code, 3) << none.output;
  EXPECT_NE(none.output.find("3 of 3 runs have no report: run 0 (kp=0.6 seed 1): no "),
            std::string::npos)
      << none.output;
  const CliResult failed = RunCli(args + " --batch-command false");
  EXPECT_EQ(failed.exit_code, 3) << failed.output;
  EXPECT_NE(failed.output.find("exited with 1"), std::string::npos) << failed.output;
}

TEST_F(CliTuneTest, TuneWorkerRejectsBadBatchLines) {
  const fs::path spec = Spec("gains: {kp: [0.3, 0.9]}\ncost: {formation_error_rms: 1.0}\n");
  struct Case {
    std::string line;
    int task;
    std::string needle;
  };
  const std::string out = (dir_ / "run").string();
  const Case cases[] = {
      {R"({"run":0,"gains":{"kp":0.5},"seed":1,"out":")" + out + "\"}", 1,
       "has 1 runs (tasks 0-0), no task 1"},
      {R"({"run":0,"gains":{"kd":0.5},"seed":1,"out":")" + out + "\"}", 0,
       "b.jsonl:1: the gains are not the spec's (kp)"},
      {R"({"run":0,"gains":{"kp":0.5,"kd":0.1},"seed":1,"out":")" + out + "\"}", 0,
       "the gains are not the spec's"},
      {R"({"run":0,"gains":{"kp":0.5},"out":")" + out + "\"}", 0,
       "b.jsonl:1: not a batch line (run, gains, seed, out)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    std::ofstream(dir_ / "b.jsonl") << c.line << "\n";
    const CliResult r = RunCli("tune-worker " + spec.string() + " --batch " +
                               (dir_ / "b.jsonl").string() + " --task " + std::to_string(c.task));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "run"));
  }
}

}  // namespace
