#include "uavtb/scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "build/builder.h"
#include "output/run_plots.h"
#include "output/video.h"
#include "run/camera_stages.h"
#include "run/report_json.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/output/progress_bar.h"
#include "uavtb/scenarios/run/stage_timer.h"

namespace uavtb::scenarios {

std::optional<double> RunResult::Metric(const std::string& name) const {
  for (const auto& m : metrics) {
    if (m.name == name) return m.value;
  }
  return std::nullopt;
}

namespace {

// The files a run writes (docs/outputs.md), removed before a new run writes
// into the same folder; other files there are left alone.
void RemovePreviousOutputs(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* f : {"report.json", "timing.json", "timeseries.csv", "injections.jsonl",
                        "trajectories.png", "formation_error.png", "range.png", "landing.png"}) {
    std::filesystem::remove(dir / f, ec);
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".avi") std::filesystem::remove(entry.path(), ec);
  }
}

Status Internal(const Status& st) { return st.internal() ? st : Status::Internal(st.message()); }

// The camera the video films: output.video_camera, else the first with a
// pipeline; -1: none.
int VideoCamera(const Scenario& s, const RunState& run) {
  for (size_t i = 0; i < run.cameras.size(); ++i) {
    const CameraStats& c = run.cameras[i];
    if (s.output.video_camera.empty() ? c.has_pipeline : s.output.video_camera == c.full_name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::vector<RunResult::CameraRun> CameraRuns(const RunState& run) {
  std::vector<RunResult::CameraRun> out;
  for (const CameraStats& cam : run.cameras) {
    if (!cam.has_pipeline) continue;
    RunResult::CameraRun c{cam.full_name, cam.frames, cam.frames - cam.frames_busy, cam.frames_busy,
                           0};
    if (!cam.modelled_ms.empty()) {
      std::vector<double> ms = cam.modelled_ms;
      std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
      c.modelled_ms_median = ms[ms.size() / 2];
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

StatusOr<RunResult> RunScenario(const Scenario& s, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.scenario = s.name;
  result.seed = opt.seed.value_or(s.seed);
  auto built = BuildRun(s, result.seed);
  if (!built.ok()) return built.status();
  RunState& run = *built.value();
  result.notes = run.notes;
  result.out_dir = opt.out_dir.empty() ? std::filesystem::path("out") / s.name : opt.out_dir;

  // Nothing is written before the world and renderer built successfully.
  std::unique_ptr<VideoRecorder> video;
  if (opt.write_outputs) {
    std::error_code ec;
    std::filesystem::create_directories(result.out_dir, ec);
    if (ec) return Status::Error("cannot create output folder " + result.out_dir.string());
    // A previous run's files must not sit beside this run's: report.json, the
    // marker of a complete run, goes first and is written last.
    RemovePreviousOutputs(result.out_dir);
    const int camera = VideoCamera(s, run);
    if (opt.video && s.output.video && camera >= 0) {
      const CameraStats& c = run.cameras[camera];
      std::string file = c.full_name;
      std::replace(file.begin(), file.end(), '/', '_');
      video = std::make_unique<VideoRecorder>(result.out_dir / (file + ".avi"),
                                              1e6 / static_cast<double>(c.period));
      AddObserver(run, std::make_unique<VideoStage>(c, *video));
    }
  }
  if (opt.on_frame) {
    const auto it = std::find_if(run.cameras.begin(), run.cameras.end(),
                                 [&](const auto& c) { return c.full_name == opt.capture_camera; });
    if (it == run.cameras.end())
      return Status::Error("no camera " + opt.capture_camera + " to capture");
    AddObserver(run, std::make_unique<CaptureStage>(*it, opt.on_frame, run.stop));
  }
  if (Status st = ConnectStages(run); !st.ok()) return st;

  StageTimer timer;
  ProgressBar progress(opt.progress, s.duration_s, "s simulated");
  if (Status st = RunStages(run.stages, run.world->timestep(), run.end, run.stop, timer,
                            [&](Tick t) { progress.Set(ToSeconds(t)); });
      !st.ok()) {
    progress.Done();
    return st;
  }
  progress.Done();

  // The formation metrics of the formation controllers, the landing
  // metrics of the landing ones.
  std::vector<MetricsAccumulator> followers;
  std::vector<const LandingMetrics*> landings;
  for (size_t k = 0; k < s.controllers.size(); ++k) {
    if (s.controllers[k].formation_type()) {
      followers.push_back(run.metrics[k]);
    } else {
      landings.push_back(&run.landing[k]);
    }
  }
  // A run with landing controllers only has no formation to report.
  if (!followers.empty() || landings.empty()) result.metrics = WorstOf(followers);
  for (const MetricValue& m : WorstLanding(landings)) result.metrics.push_back(m);
  result.expectations = CheckExpectations(s.expectations, result.metrics);
  result.passed = std::all_of(result.expectations.begin(), result.expectations.end(),
                              [](const ExpectationResult& e) { return e.pass; });
  result.timings = timer.Summary();
  result.cameras = CameraRuns(run);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.real_time_factor = s.duration_s / result.wall_s;

  if (opt.write_outputs) {
    if (video) {
      if (Status st = video->Finish(); !st.ok()) return Internal(st);
    }
    if (Status st = run.recorder.WriteCsv(result.out_dir / "timeseries.csv"); !st.ok()) {
      return Internal(st);
    }
    if (!run.injections.empty()) {
      if (Status st = WriteFileAtomic(result.out_dir / "injections.jsonl", run.injections);
          !st.ok()) {
        return Internal(st);
      }
    }
    if (opt.plots) {
      if (Status st = WriteRunPlots(s, run.recorder, result.out_dir); !st.ok()) return Internal(st);
    }
    if (Status st = WriteFileAtomic(result.out_dir / "timing.json", TimingJson(s, result));
        !st.ok()) {
      return Internal(st);
    }
    if (Status st = WriteFileAtomic(result.out_dir / "report.json", ReportJson(s, run, result));
        !st.ok()) {
      return Internal(st);
    }
  }
  return result;
}

}  // namespace uavtb::scenarios
