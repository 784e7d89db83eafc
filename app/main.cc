// uavtb: the command line. Thin: parses arguments and calls library code.
// Exit codes: 0 all expectations pass, 1 an expectation failed, 2 bad input,
// 3 an internal error.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"

namespace {

using uavtb::scenarios::RunResult;
using uavtb::scenarios::Scenario;

constexpr int kExitPass = 0, kExitFail = 1, kExitBadInput = 2, kExitInternal = 3;

uavtb::StatusOr<Scenario> Load(const std::string& file) {
  return file.empty() ? uavtb::scenarios::LoadDefaultScenario()
                      : uavtb::scenarios::LoadScenarioFile(file);
}

void PrintSummary(const RunResult& r) {
  std::printf("%s (seed %llu): %s\n", r.scenario.c_str(), static_cast<unsigned long long>(r.seed),
              r.passed ? "PASS" : "FAIL");
  for (const auto& e : r.expectations) {
    std::string bound;
    if (e.min) bound += ">= " + std::to_string(*e.min);
    if (e.min && e.max) bound += ", ";
    if (e.max) bound += "<= " + std::to_string(*e.max);
    std::printf("  %-4s %-24s %10.3f   (%s)\n", e.pass ? "ok" : "FAIL", e.metric.c_str(), e.value,
                bound.c_str());
  }
  std::printf("  real-time factor %.2f (%.1f s wall)\n", r.real_time_factor, r.wall_s);
  std::printf("  report: %s\n", (r.out_dir / "report.json").string().c_str());
}

int Run(const std::string& file, const uavtb::scenarios::RunOptions& options) {
  auto scenario = Load(file);
  if (!scenario.ok()) {
    std::cerr << "uavtb: " << scenario.status().message() << "\n";
    return kExitBadInput;
  }
  auto result = uavtb::scenarios::RunScenario(scenario.value(), options);
  if (!result.ok()) {
    std::cerr << "uavtb: " << result.status().message() << "\n";
    return result.status().internal() ? kExitInternal : kExitBadInput;
  }
  PrintSummary(result.value());
  return result->passed ? kExitPass : kExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"uavtb: closed-loop simulation and synthetic-data testbed for vision-guided UAVs"};
  app.set_version_flag("--version", "uavtb 0.1.0");
  app.require_subcommand(1);

  std::string file, out;
  std::uint64_t seed = 0;
  bool no_video = false, no_plots = false, quiet = false;
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario (the default leader/follower scenario if none is given)");
  run->add_option("scenario", file, "scenario YAML file")->check(CLI::ExistingFile);
  CLI::Option* seed_opt = run->add_option("--seed", seed, "override the scenario's seed");
  run->add_option("--out", out, "output folder (default out/<scenario name>)");
  run->add_flag("--no-video", no_video, "do not write the camera video");
  run->add_flag("--no-plots", no_plots, "do not write PNG plots");
  run->add_flag("-q,--quiet", quiet, "no progress bar");

  std::string check_file;
  CLI::App* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", check_file, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "uavtb: " << e.what() << "\n";
    return kExitBadInput;
  }

  try {
    if (*validate) {
      auto scenario = uavtb::scenarios::LoadScenarioFile(check_file);
      if (!scenario.ok()) {
        std::cerr << "uavtb: " << scenario.status().message() << "\n";
        return kExitBadInput;
      }
      std::printf("%s: ok\n", check_file.c_str());
      return kExitPass;
    }
    uavtb::scenarios::RunOptions options;
    options.out_dir = out;
    if (*seed_opt) options.seed = seed;
    options.video = !no_video;
    options.plots = !no_plots;
    options.progress = !quiet && ::isatty(STDERR_FILENO);
    return Run(file, options);
  } catch (const std::exception& e) {
    std::cerr << "uavtb: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
