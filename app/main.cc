// uavtb: the command line. Thin: parses arguments and calls library code.
// Exit codes: 0 all expectations pass, 1 an expectation failed, 2 bad input,
// 3 an internal error.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "datagen_cli.h"
#include "exit_code.h"
#include "leader_cli.h"
#include "uavtb/perception/metrics/coco_eval.h"
#include "uavtb/perception/metrics/mot_metrics.h"
#include "uavtb/scenarios/config/chain_file.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/workflows/regress.h"
#include "uavtb/workflows/sweep.h"
#include "uavtb/workflows/tools.h"
#include "uavtb/workflows/tune.h"

namespace {

using uavtb::app::ExitFor;
using uavtb::scenarios::RunResult;
using uavtb::scenarios::Scenario;

constexpr int kExitPass = 0, kExitFail = 1, kExitBadInput = 2, kExitInternal = 3;

// The scenario file (the default scenario if none), with its --set overrides.
uavtb::StatusOr<Scenario> Load(const std::string& file, const std::vector<std::string>& sets = {}) {
  std::vector<uavtb::scenarios::ScenarioOverride> overrides;
  for (const std::string& text : sets) {
    auto o = uavtb::scenarios::ParseOverride(text);
    if (!o.ok()) return o.status();
    overrides.push_back(o.value());
  }
  return file.empty() ? uavtb::scenarios::LoadDefaultScenario(overrides)
                      : uavtb::scenarios::LoadScenarioFile(file, overrides);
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

int Run(const std::string& file, const std::vector<std::string>& sets,
        const uavtb::scenarios::RunOptions& options) {
  auto scenario = Load(file, sets);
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

int Inject(const std::string& chain_file, const uavtb::workflows::InjectImageOptions& options) {
  auto chain = uavtb::scenarios::LoadChainFile(chain_file);
  if (!chain.ok()) return ExitFor(chain.status());
  if (uavtb::Status st = uavtb::workflows::InjectImage(chain.value(), options); !st.ok()) {
    return ExitFor(st);
  }
  std::printf("wrote %s (records: %s.json)\n", options.out.string().c_str(),
              options.out.string().c_str());
  return kExitPass;
}

int Gallery(const std::string& file, const uavtb::workflows::GalleryOptions& options) {
  auto scenario = Load(file);
  if (!scenario.ok()) return ExitFor(scenario.status());
  auto result = uavtb::workflows::WriteGallery(scenario.value(), options);
  if (!result.ok()) return ExitFor(result.status());
  std::printf("wrote %s (%d tiles)\n", result->sheet.string().c_str(), result->tiles);
  return kExitPass;
}

int RunRegress(uavtb::workflows::RegressOptions options) {
  if (options.paths.empty()) {
    std::error_code ec;
    options.paths = {std::filesystem::is_directory("scenarios", ec)
                         ? std::filesystem::path("scenarios")
                         : uavtb::scenarios::DataRoot() / "scenarios"};
  }
  std::error_code ec;
  options.uavtb = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "uavtb: cannot find its own executable\n";
    return kExitInternal;
  }
  auto result = uavtb::workflows::Regress(options);
  if (!result.ok()) return ExitFor(result.status());
  std::fputs(uavtb::workflows::RegressSummary(result.value()).c_str(), stdout);
  std::printf("junit: %s\nreport: %s\n", (options.out_dir / "junit.xml").string().c_str(),
              (options.out_dir / "report.html").string().c_str());
  return result->all_pass ? kExitPass : kExitFail;
}

int RunTune(const std::string& file, const uavtb::workflows::TuneOptions& options) {
  auto spec = uavtb::workflows::LoadTuneSpec(file);
  if (!spec.ok()) return ExitFor(spec.status());
  auto r = uavtb::workflows::Tune(spec.value(), options);
  if (!r.ok()) return ExitFor(r.status());
  const auto& best = r->evaluations[r->best];
  std::printf("%s: %zu evaluations (%s), seeds", spec->scenario.name.c_str(), r->evaluations.size(),
              spec->method.c_str());
  for (const auto seed : spec->seeds) std::printf(" %llu", static_cast<unsigned long long>(seed));
  std::printf("\n  %-10s %12s %12s\n", "", "scenario's", "best");
  for (size_t i = 0; i < spec->gains.size(); ++i) {
    std::printf("  %-10s %12.4g %12.4g\n", spec->gains[i].name.c_str(), r->default_gains[i],
                best.gains[i]);
  }
  std::printf("  %-10s %12.4g %12.4g\n", "cost", r->default_cost, best.cost);
  for (size_t k = 0; k < r->held_out_best.size(); ++k) {
    std::printf("  held-out %s: %.4g (scenario's gains) vs %.4g (best)\n",
                spec->cost[k].first.c_str(), r->held_out_default[k], r->held_out_best[k]);
  }
  std::printf("  outputs: %s (tune.csv, tune.json, best.yaml, cost.png)\n",
              r->out_dir.string().c_str());
  return kExitPass;
}

int RunSweep(const std::string& file, const uavtb::workflows::SweepOptions& options) {
  auto spec = uavtb::workflows::LoadSweepSpec(file);
  if (!spec.ok()) return ExitFor(spec.status());
  auto r = uavtb::workflows::RunSweep(spec.value(), options);
  if (!r.ok()) return ExitFor(r.status());
  std::fputs(uavtb::workflows::SweepSummary(spec.value(), r.value()).c_str(), stdout);
  std::printf("  outputs: %s (sweep.csv, sweep.json, report.html, sweep_<metric>.png)\n",
              r->out_dir.string().c_str());
  return kExitPass;
}

// One line of a `uavtb tune --batch-command` batch file (a Slurm array task).
int RunTuneWorker(const std::string& file, const std::string& batch_file, int task) {
  auto spec = uavtb::workflows::LoadTuneSpec(file);
  if (!spec.ok()) return ExitFor(spec.status());
  auto r = uavtb::workflows::RunTuneTask(spec.value(), batch_file, task);
  if (!r.ok()) return ExitFor(r.status());
  std::printf("%s task %d (seed %llu): %s\n", batch_file.c_str(), task,
              static_cast<unsigned long long>(r->seed),
              (r->out_dir / "report.json").string().c_str());
  return kExitPass;
}

int RunEval(const std::string& gt_file, const std::string& pred_file, const std::string& format,
            double iou) {
  if (format == "coco") {
    auto r = uavtb::perception::EvaluateCoco(gt_file, pred_file, iou);
    if (!r.ok()) return ExitFor(r.status());
    std::fputs(uavtb::perception::CocoEvalTable(r.value()).c_str(), stdout);
    return kExitPass;
  }
  namespace perception = uavtb::perception;
  auto gt = perception::ReadMotFile(gt_file);
  if (!gt.ok()) return ExitFor(gt.status());
  auto pred = perception::ReadMotFile(pred_file);
  if (!pred.ok()) return ExitFor(pred.status());
  perception::MotOptions options;
  options.max_distance = 1.0 - iou;
  options.detection_min_iou = iou;
  auto summary = perception::EvaluateMot(gt.value(), pred.value(), options);
  if (!summary.ok()) return ExitFor(summary.status());
  std::fputs(perception::MotSummaryTable(summary.value()).c_str(), stdout);
  return kExitPass;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"uavtb: closed-loop simulation and synthetic-data testbed for vision-guided UAVs"};
  app.set_version_flag("--version", "uavtb 0.1.0");
  app.require_subcommand(1);

  std::string file, out;
  std::uint64_t seed = 0;
  bool no_video = false, no_plots = false, quiet = false;
  std::vector<std::string> sets;
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario (the default leader/follower scenario if none is given)");
  run->add_option("scenario", file, "scenario YAML file")->check(CLI::ExistingFile);
  CLI::Option* seed_opt = run->add_option("--seed", seed, "override the scenario's seed");
  run->add_option("--out", out, "output folder (default out/<scenario name>)");
  run->add_flag("--no-video", no_video, "do not write the camera video");
  run->add_flag("--no-plots", no_plots, "do not write PNG plots");
  run->add_flag("-q,--quiet", quiet, "no progress bar");
  run->add_option("--set", sets,
                  "change a scenario key, KEY=VALUE (repeatable; e.g. navigation.model=truth, "
                  "docs/scenarios.md, Overrides)");

  std::string check_file;
  CLI::App* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", check_file, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("--set", sets, "change a scenario key, KEY=VALUE (repeatable)");

  std::string chain_file;
  uavtb::workflows::InjectImageOptions inject_options;
  std::uint64_t inject_seed = 0;
  CLI::App* inject = app.add_subcommand(
      "inject", "Apply an injector chain (docs/injectors.md) to an image from disk");
  inject->add_option("--in", inject_options.in, "input image (8-bit grey or colour)")
      ->required()
      ->check(CLI::ExistingFile);
  inject->add_option("--chain", chain_file, "chain YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  inject->add_option("--out", inject_options.out, "output image; records go to <out>.json")
      ->required();
  CLI::Option* inject_seed_opt =
      inject->add_option("--seed", inject_seed, "override the chain file's seed");
  inject
      ->add_option("--frames", inject_options.frames,
                   "apply the chain to N copies in sequence (<stem>_0000<ext> ...)")
      ->check(CLI::Range(1, 100000));
  inject->add_option("--rate", inject_options.rate_hz, "frame rate of that sequence, Hz")
      ->check(CLI::PositiveNumber);

  std::string gallery_file;
  uavtb::workflows::GalleryOptions gallery_options;
  std::uint64_t gallery_seed = 0;
  CLI::App* gallery = app.add_subcommand(
      "gallery", "Contact sheet of one frame through every injector at three strengths");
  gallery
      ->add_option("scenario", gallery_file, "scenario YAML file (default: the default scenario)")
      ->check(CLI::ExistingFile);
  gallery->add_option("--out", gallery_options.out_dir, "output folder")->required();
  gallery->add_option("--camera", gallery_options.camera,
                      "camera <vehicle>/<camera> (default: the first with perception)");
  gallery->add_option("--at", gallery_options.at_s, "simulated time of the frame, s (default 4)");
  CLI::Option* gallery_seed_opt =
      gallery->add_option("--seed", gallery_seed, "override the scenario's seed");

  uavtb::workflows::RegressOptions regress_options;
  std::string baseline_dir;
  bool regress_no_video = false;
  CLI::App* regress = app.add_subcommand(
      "regress", "Run every scenario under the paths (default scenarios/) per seed and compare");
  regress->add_option("paths", regress_options.paths, "scenario files or folders");
  regress->add_option("-j,--jobs", regress_options.jobs, "runs at a time (default: the core count)")
      ->check(CLI::Range(1, 1024));
  regress->add_option("--out", regress_options.out_dir, "output folder (default out/regress)");
  regress->add_option("--baseline", baseline_dir, "compare with DIR/baseline.json");
  regress->add_flag("--update-baseline", regress_options.update_baseline,
                    "write this run's metrics into the baseline instead of comparing");
  regress->add_option("--skip-tag", regress_options.skip_tags, "leave out scenarios with this tag");
  regress->add_option("--tag", regress_options.only_tags, "run only scenarios with this tag");
  regress->add_flag("--no-video", regress_no_video, "do not write camera videos");

  std::string tune_file;
  uavtb::workflows::TuneOptions tune_options;
  CLI::App* tune =
      app.add_subcommand("tune", "Tune formation gains over closed-loop runs (docs/tune.md)");
  tune->add_option("spec", tune_file, "tune spec YAML file")->required()->check(CLI::ExistingFile);
  tune->add_option("-j,--jobs", tune_options.jobs, "runs at a time (default: the core count)")
      ->check(CLI::Range(1, 1024));
  tune->add_option("--out", tune_options.out_dir, "output folder (default out/tune/<scenario>)");
  tune->add_option("--batch-command", tune_options.batch_command,
                   "run each batch through CMD BATCH_FILE instead of locally (docs/cluster.md)");

  std::string sweep_file;
  uavtb::workflows::SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Fly a scenario over a grid of key values and seeds; breakdown points (docs/sweep.md)");
  sweep->add_option("spec", sweep_file, "sweep spec YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("-j,--jobs", sweep_options.jobs, "runs at a time (default: the core count)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--out", sweep_options.out_dir, "output folder (default out/sweep/<name>)");

  std::string worker_spec, worker_batch;
  int worker_task = 0;
  CLI::App* tune_worker = app.add_subcommand(
      "tune-worker", "Run one line of a `tune --batch-command` batch file (docs/cluster.md)");
  tune_worker->add_option("spec", worker_spec, "tune spec YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  tune_worker->add_option("--batch", worker_batch, "batch file")
      ->required()
      ->check(CLI::ExistingFile);
  tune_worker->add_option("--task", worker_task, "line of the batch file, from 0")
      ->required()
      ->check(CLI::NonNegativeNumber);

  std::string eval_gt, eval_pred, eval_format = "mot";
  double eval_iou = 0.5;
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Tracking metrics (CLEAR-MOT, IDF1, detection P/R/F) of MOTChallenge files, "
      "detection P/R/F and AP of COCO files");
  eval->add_option("--gt", eval_gt, "ground truth: MOTChallenge text or COCO JSON")
      ->required()
      ->check(CLI::ExistingFile);
  eval->add_option("--pred", eval_pred,
                   "tracker or detector output: MOTChallenge text, COCO results or COCO JSON")
      ->required()
      ->check(CLI::ExistingFile);
  eval->add_option("--format", eval_format, "input format: mot (default) or coco")
      ->check(CLI::IsMember({"mot", "coco"}));
  eval->add_option("--iou", eval_iou, "IoU a match needs (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));

  const uavtb::app::DatagenCli datagen(app);
  const uavtb::app::LeaderCli leader(app);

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
      auto scenario = Load(check_file, sets);
      if (!scenario.ok()) {
        std::cerr << "uavtb: " << scenario.status().message() << "\n";
        return kExitBadInput;
      }
      std::printf("%s: ok\n", check_file.c_str());
      return kExitPass;
    }
    if (*regress) {
      if (!baseline_dir.empty()) regress_options.baseline = baseline_dir;
      if (regress_options.update_baseline && baseline_dir.empty()) {
        std::cerr << "uavtb: --update-baseline needs --baseline DIR\n";
        return kExitBadInput;
      }
      if (regress->count("--jobs") == 0) {
        regress_options.jobs = std::max(1u, std::thread::hardware_concurrency());
      }
      regress_options.video = !regress_no_video;
      regress_options.progress = !quiet && ::isatty(STDERR_FILENO);
      return RunRegress(regress_options);
    }
    if (datagen.Selected()) return datagen.Run(quiet);
    if (leader.Selected()) return leader.Run(quiet);
    if (*eval) return RunEval(eval_gt, eval_pred, eval_format, eval_iou);
    if (*tune) {
      if (tune->count("--jobs") == 0) {
        tune_options.jobs = std::max(1u, std::thread::hardware_concurrency());
      }
      tune_options.progress = !quiet && ::isatty(STDERR_FILENO);
      std::error_code ec;
      tune_options.uavtb = std::filesystem::read_symlink("/proc/self/exe", ec);
      return RunTune(tune_file, tune_options);
    }
    if (*tune_worker) return RunTuneWorker(worker_spec, worker_batch, worker_task);
    if (*sweep) {
      if (sweep->count("--jobs") == 0) {
        sweep_options.jobs = std::max(1u, std::thread::hardware_concurrency());
      }
      sweep_options.progress = !quiet && ::isatty(STDERR_FILENO);
      std::error_code ec;
      sweep_options.uavtb = std::filesystem::read_symlink("/proc/self/exe", ec);
      return RunSweep(sweep_file, sweep_options);
    }
    if (*inject) {
      if (*inject_seed_opt) inject_options.seed = inject_seed;
      return Inject(chain_file, inject_options);
    }
    if (*gallery) {
      if (*gallery_seed_opt) gallery_options.seed = gallery_seed;
      return Gallery(gallery_file, gallery_options);
    }
    uavtb::scenarios::RunOptions options;
    options.out_dir = out;
    if (*seed_opt) options.seed = seed;
    options.video = !no_video;
    options.plots = !no_plots;
    options.progress = !quiet && ::isatty(STDERR_FILENO);
    return Run(file, sets, options);
  } catch (const std::exception& e) {
    std::cerr << "uavtb: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
