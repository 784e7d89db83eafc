// `uavtb datagen` through the command line, on examples/datagen_leader.yaml
// (2 sequences x 100 frames at 640 x 480): killed with SIGKILL at a random
// moment and resumed, it equals an uninterrupted run byte for byte; shards
// merged equal it too; bad input exits 2 with one message.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using uavtb::testing::CliResult;
using uavtb::testing::RunCli;

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      out[fs::relative(e.path(), dir).generic_string()] = ReadBytes(e.path());
  }
  return out;
}

// Names of files that differ or exist on one side only (at most 5).
std::vector<std::string> Differences(const fs::path& a, const fs::path& b) {
  const auto ta = Tree(a), tb = Tree(b);
  std::vector<std::string> out;
  for (const auto& [name, bytes] : ta) {
    auto it = tb.find(name);
    if ((it == tb.end() || it->second != bytes) && out.size() < 5) out.push_back(name);
  }
  for (const auto& [name, bytes] : tb) {
    if (!ta.count(name) && out.size() < 5) out.push_back(name + " (only in " + b.string() + ")");
  }
  if (ta.empty()) out.push_back(a.string() + " is empty");
  return out;
}

class CliDatagenTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("uavtb_cli_datagen_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  // The uninterrupted run, rendered once per process by the first test that
  // needs it (CTest runs each test in a process of its own). Its wall time
  // only places the random kill.
  static const CliResult& Reference() {
    if (reference_.exit_code < 0) {
      const auto start = std::chrono::steady_clock::now();
      reference_ = RunCli("datagen " + Spec() + " --out " + (dir_ / "ref").string() + " -j 2 -q");
      reference_s_ =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return reference_;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Spec() {
    return std::string(UAVTB_SOURCE_DIR) + "/examples/datagen_leader.yaml";
  }

  static fs::path dir_;
  static CliResult reference_;
  static double reference_s_;
};
fs::path CliDatagenTest::dir_;
CliResult CliDatagenTest::reference_;
double CliDatagenTest::reference_s_ = 0;

TEST_F(CliDatagenTest, UninterruptedRunVerifies) {
  ASSERT_EQ(Reference().exit_code, 0) << reference_.output;
  EXPECT_NE(reference_.output.find("200 labelled frames"), std::string::npos) << reference_.output;
  const CliResult verify = RunCli("datagen-verify " + (dir_ / "ref").string());
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_NE(verify.output.find(", 0 problems"), std::string::npos) << verify.output;
}

TEST_F(CliDatagenTest, KilledAtARandomMomentThenResumedEqualsTheUninterruptedRun) {
  ASSERT_EQ(Reference().exit_code, 0) << reference_.output;
  // Between 5 % and 90 % of an uninterrupted run; the moment is printed so
  // that a failure can be reproduced.
  std::random_device device;
  std::uniform_real_distribution<double> when(0.05, 0.9);
  const double delay_s = when(device) * reference_s_;
  std::printf("killing after %.2f s of %.2f s\n", delay_s, reference_s_);
  const fs::path out = dir_ / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group, so the kill takes its workers too
    const std::string spec = Spec(), out_s = out.string();
    ::execl(UAVTB_CLI, UAVTB_CLI, "datagen", spec.c_str(), "--out", out_s.c_str(), "-j", "2", "-q",
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ::setpgid(pid, pid);
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  // Workers are reaped by init once the group is gone; wait until none is left.
  for (int i = 0; i < 100 && ::kill(-pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(fs::exists(out / "dataset.json")) << "the run finished before it was killed";
  const CliResult resumed = RunCli("datagen " + Spec() + " --out " + out.string() + " -j 2 -q");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const CliResult verify = RunCli("datagen-verify " + out.string());
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_EQ(Differences(dir_ / "ref", out), std::vector<std::string>{});
}

TEST_F(CliDatagenTest, ShardsMergedEqualTheUnshardedRun) {
  ASSERT_EQ(Reference().exit_code, 0) << reference_.output;
  std::string shards;
  for (int i = 0; i < 2; ++i) {
    const fs::path s = dir_ / ("shard" + std::to_string(i));
    const CliResult r = RunCli("datagen " + Spec() + " --out " + s.string() + " --shard " +
                               std::to_string(i) + "/2 -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("datagen-merge"), std::string::npos) << r.output;
    shards += " " + s.string();
  }
  const CliResult merge = RunCli("datagen-merge --out " + (dir_ / "merged").string() + shards);
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(Differences(dir_ / "ref", dir_ / "merged"), std::vector<std::string>{});
}

TEST_F(CliDatagenTest, BadInputExitsTwoWithOneMessage) {
  const CliResult shard =
      RunCli("datagen " + Spec() + " --out " + (dir_ / "x").string() + " --shard 2/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.output.find("--shard: expected i/N with 0 <= i < N, got '2/2'"),
            std::string::npos)
      << shard.output;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "scenario: " << UAVTB_SOURCE_DIR
                     << "/scenarios/leader_follower_short.yaml\n"
                     << "sequences: 0\n";
  const CliResult spec = RunCli("datagen " + bad.string() + " --out " + (dir_ / "y").string());
  EXPECT_EQ(spec.exit_code, 2);
  EXPECT_NE(spec.output.find("bad.yaml:2: key 'sequences': sequences must be >= 1, got 0"),
            std::string::npos)
      << spec.output;
  EXPECT_FALSE(fs::exists(dir_ / "y"));
  const fs::path not_a_shard = dir_ / "not_a_shard";
  fs::create_directories(not_a_shard);
  std::ofstream(not_a_shard / "info.json") << "{}";
  const CliResult merge =
      RunCli("datagen-merge --out " + (dir_ / "z").string() + " " + not_a_shard.string());
  EXPECT_EQ(merge.exit_code, 2);
  EXPECT_NE(merge.output.find("no shard.json"), std::string::npos) << merge.output;
  const CliResult verify = RunCli("datagen-verify " + dir_.string());
  EXPECT_EQ(verify.exit_code, 2) << verify.output;
}

}  // namespace
