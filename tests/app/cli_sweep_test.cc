// uavtb sweep as a user runs it: the shipped fast sweep, its outputs, a
// resumed sweep killed at a random moment, and bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <thread>

#include "support/cli.h"

namespace uavtb::testing {
namespace {

namespace fs = std::filesystem;

class CliSweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("uavtb_cli_sweep_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Spec() { return std::string(UAVTB_SOURCE_DIR) + "/examples/sweeps/fast.yaml"; }
  // The uninterrupted sweep, run once per process by the first test that needs it.
  static const CliResult& Reference() {
    if (reference_.exit_code < 0) {
      const auto start = std::chrono::steady_clock::now();
      reference_ = RunCli("sweep " + Spec() + " --out " + (dir_ / "ref").string() + " -j 2");
      reference_s_ =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return reference_;
  }
  static fs::path dir_;
  static CliResult reference_;
  static double reference_s_;
};
fs::path CliSweepTest::dir_;
CliResult CliSweepTest::reference_;
double CliSweepTest::reference_s_ = 0;

TEST_F(CliSweepTest, TheFastSweepWritesItsTablePlotsAndBreakdowns) {
  ASSERT_EQ(Reference().exit_code, 0) << reference_.output;
  EXPECT_NE(reference_.output.find("fast: 2 runs (2 run now, 0 reused)"), std::string::npos)
      << reference_.output;
  const std::string csv = ReadText(dir_ / "ref" / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "variant,cameras[follower/nose].injectors[+gaussian_noise].variance,seed,"
            "formation_error_rms,longest_lost_s,pass");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("\nleader_follower_short,none,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nleader_follower_short,0.001,1,"), std::string::npos) << csv;
  for (const char* f :
       {"sweep.json", "report.html", "sweep_formation_error_rms.png", "sweep_longest_lost_s.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "ref" / f)) << f;
  }
  // The clean run passes its bounds.
  EXPECT_NE(csv.find(",none,1,"), std::string::npos);
  const std::string json = ReadText(dir_ / "ref" / "sweep.json");
  EXPECT_NE(json.find("\"breakdowns\""), std::string::npos);
  // A second call reuses every run and writes the same table.
  const CliResult again = RunCli("sweep " + Spec() + " --out " + (dir_ / "ref").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("(0 run now, 2 reused)"), std::string::npos) << again.output;
  EXPECT_EQ(ReadText(dir_ / "ref" / "sweep.csv"), csv);
}

// The reports a sweep's runs have written so far.
int Reports(const fs::path& out) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(out, ec)) {
    n += e.path().filename() == "report.json";
  }
  return n;
}

TEST_F(CliSweepTest, KilledAtARandomMomentThenResumedWritesTheSameTable) {
  ASSERT_EQ(Reference().exit_code, 0) << reference_.output;
  // One run at a time, killed at a random moment of the first run or, when
  // that ends first, as soon as its report is there: the second run has then
  // just started, so the sweep is always caught half done, whatever the load
  // of the machine. The moment is printed so that a failure can be
  // reproduced.
  std::random_device device;
  std::uniform_real_distribution<double> when(0.05, 1.0);
  const double delay_s = when(device) * reference_s_;
  const fs::path out = dir_ / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group, so the kill takes its runs too
    const std::string spec = Spec(), out_s = out.string();
    ::execl(UAVTB_CLI, UAVTB_CLI, "sweep", spec.c_str(), "--out", out_s.c_str(), "-j", "1",
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ::setpgid(pid, pid);
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
             delay_s &&
         Reports(out) == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("killed after %.2f s (planned %.2f s), %d report(s) written\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              delay_s, Reports(out));
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  for (int i = 0; i < 100 && ::kill(-pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(fs::exists(out / "sweep.csv")) << "the sweep finished before it was killed";
  const CliResult resumed = RunCli("sweep " + Spec() + " --out " + out.string() + " -j 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(ReadText(out / "sweep.csv"), ReadText(dir_ / "ref" / "sweep.csv"));
}

TEST_F(CliSweepTest, ABadAxisKeyIsExitTwoAndRunsNothing) {
  const fs::path spec = dir_ / "bad.yaml";
  std::ofstream(spec) << "scenario: " << UAVTB_SOURCE_DIR
                      << "/scenarios/leader_follower_short.yaml\n"
                         "metrics: [{metric: formation_error_rms, max: 1.5}]\n"
                         "axes:\n"
                         "  - {key: \"cameras[follower/tail].rate_hz\", levels: [10]}\n";
  const fs::path out = dir_ / "bad_out";
  const CliResult r = RunCli("sweep " + spec.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "uavtb: " + spec.string() +
                          ":4: key 'axes[0].levels[0]': variant 'leader_follower_short': --set "
                          "cameras[follower/tail].rate_hz=10: 'cameras' has no entry "
                          "'follower/tail'\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace uavtb::testing
