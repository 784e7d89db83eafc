#include "uavtb/scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "build/builder.h"
#include "output/run_plots.h"
#include "output/video.h"
#include "recorder.h"
#include "report_json.h"
#include "runner_link.h"
#include "stage_timer.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/core/frames.h"
#include "uavtb/scenarios/output/injection_records.h"
#include "uavtb/scenarios/output/progress_bar.h"
#include "uavtb/scenarios/run/metrics.h"

namespace uavtb::scenarios {

std::optional<double> RunResult::Metric(const std::string& name) const {
  for (const auto& m : metrics) {
    if (m.name == name) return m.value;
  }
  return std::nullopt;
}

namespace {

using perception::LeaderEstimate;
using perception::TrackState;

double TrackCode(TrackState s) {
  return s == TrackState::kTracked ? 0.0 : (s == TrackState::kCoasting ? 1.0 : 2.0);
}

std::vector<std::string> Columns(const Scenario& s) {
  std::vector<std::string> c = {"t"};
  for (const auto& v : s.vehicles) {
    for (const char* k : {"_x", "_y", "_z", "_vx", "_vy", "_vz", "_yaw"}) c.push_back(v.name + k);
  }
  for (const auto& ctl : s.controllers) {
    const std::string& f = ctl.vehicle;
    for (const char* k : {"_true_rel_x",
                          "_true_rel_y",
                          "_true_rel_z",
                          "_est_rel_x",
                          "_est_rel_y",
                          "_est_rel_z",
                          "_est_leader_x",
                          "_est_leader_y",
                          "_est_leader_z",
                          "_track",
                          "_range_true",
                          "_range_est",
                          "_leader_heading_true",
                          "_leader_heading_est",
                          "_formation_err",
                          "_err_x",
                          "_err_y",
                          "_err_z",
                          "_cmd_vx",
                          "_cmd_vy",
                          "_cmd_vz",
                          "_cmd_yaw",
                          "_mode"}) {
      c.push_back(f + k);
    }
  }
  return c;
}

// The leader's heading frame: the direction of its horizontal velocity (its
// course, which is what a formation keys on and what the follower can
// observe), or its yaw when it is nearly hovering.
double TrueLeaderHeading(const VehicleState& leader) {
  constexpr double kMinCourseSpeed = 1.0;  // m/s
  const Vec2 v = leader.v_world.head<2>();
  return v.norm() >= kMinCourseSpeed ? std::atan2(v.y(), v.x()) : YawOf(leader.q_world_body);
}

// True formation error of one follower: ground truth, metrics only.
Vec3 TrueFormationError(const sim::World& w, const ControllerStage& c) {
  const VehicleState leader = w.EgoState(c.leader_vehicle);
  const Vec3 p_des =
      leader.p_world + RotZ(TrueLeaderHeading(leader)) * c.config->formation.offset_leader_frame;
  return w.EgoState(c.vehicle).p_world - p_des;
}

// The files a run writes (docs/outputs.md), removed before a new run writes
// into the same folder; other files there are left alone.
void RemovePreviousOutputs(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* f : {"report.json", "timing.json", "timeseries.csv", "injections.jsonl",
                        "trajectories.png", "formation_error.png", "range.png"}) {
    std::filesystem::remove(dir / f, ec);
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".avi") std::filesystem::remove(entry.path(), ec);
  }
}

Status Internal(const Status& st) { return st.internal() ? st : Status::Internal(st.message()); }

const render::ObjectLabel* FindLabel(const render::GroundTruth& truth, int label_id) {
  for (const auto& l : truth.labels) {
    if (l.label_id == label_id) return &l;
  }
  return nullptr;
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
  sim::World& w = *run.world;
  result.notes = run.notes;
  result.out_dir = opt.out_dir.empty() ? std::filesystem::path("out") / s.name : opt.out_dir;

  // Nothing is written before the world and renderer built successfully.
  std::unique_ptr<VideoRecorder> video;
  int video_camera = -1;
  if (opt.write_outputs) {
    std::error_code ec;
    std::filesystem::create_directories(result.out_dir, ec);
    if (ec) return Status::Error("cannot create output folder " + result.out_dir.string());
    // A previous run's files must not sit beside this run's: report.json, the
    // marker of a complete run, goes first and is written last.
    RemovePreviousOutputs(result.out_dir);
    for (size_t i = 0; i < run.cameras.size(); ++i) {
      const auto& c = run.cameras[i];
      const bool chosen = s.output.video_camera.empty() ? (c.pipeline && video_camera < 0)
                                                        : s.output.video_camera == c.full_name;
      if (chosen) video_camera = static_cast<int>(i);
    }
    if (opt.video && s.output.video && video_camera >= 0) {
      const auto& c = run.cameras[video_camera];
      std::string file = c.full_name;
      std::replace(file.begin(), file.end(), '/', '_');
      video = std::make_unique<VideoRecorder>(
          result.out_dir / (file + ".avi"),
          1e6 / static_cast<double>(run.scheduler->period(c.schedule_id)));
    }
  }

  const Tick step = w.timestep();
  const Tick end = FromSeconds(s.duration_s);
  const int record_id =
      run.scheduler->Add("recorder", RoundPeriod(s.output.record_rate_hz, step).period);
  Recorder recorder(Columns(s));
  // One accumulator per follower; the report takes the worst of them.
  std::vector<MetricsAccumulator> metrics(run.controllers.size(),
                                          MetricsAccumulator(s.metrics_after_s));
  StageTimer timer;
  std::string injections;  // injections.jsonl: what every injector applied to every frame
  ProgressBar progress(opt.progress, s.duration_s, "s simulated");
  int capture_camera = -1;
  for (size_t i = 0; i < run.cameras.size(); ++i) {
    if (opt.on_frame && run.cameras[i].full_name == opt.capture_camera) {
      capture_camera = static_cast<int>(i);
    }
  }
  if (opt.on_frame && capture_camera < 0) {
    return Status::Error("no camera " + opt.capture_camera + " to capture");
  }
  bool stop = false;

  for (Tick t = 0;; t += step) {
    ApplyEvents(s, t, run);

    for (size_t ci = 0; ci < run.cameras.size(); ++ci) {
      CameraStage& cam = run.cameras[ci];
      if (!run.scheduler->Due(cam.schedule_id, t)) continue;
      render::GroundTruth truth;
      std::vector<render::InjectionRecord> records;
      StatusOr<render::Frame> frame = [&] {
        StageTimer::Scope scope(timer, "render");
        return run.renderer->Render(w, cam.full_name, cam.request, &truth);
      }();
      if (!frame.ok()) return Internal(frame.status());
      if (cam.injectors) {
        StageTimer::Scope scope(timer, "inject");
        if (Status st = cam.injectors->Apply(frame.value(), &truth, &records, cam.subframes.get());
            !st.ok()) {
          return Internal(st);
        }
        injections += InjectionLine(t, cam.full_name, records);
      }
      // A blackout is the camera delivering black frames: after the injectors.
      const bool blacked_out = CameraBlackedOut(s, cam.full_name, t);
      if (blacked_out) frame->image.setTo(cv::Scalar::all(0));
      if (static_cast<int>(ci) == capture_camera) {
        if (Status st = opt.on_frame({t, &frame.value(), &truth, &records}, stop); !st.ok()) {
          return st;
        }
      }
      ++cam.frames;
      if (!frame->valid) ++cam.frames_dropped;
      const render::ObjectLabel* target = FindLabel(truth, cam.target_label_id);
      if (target && target->in_view && !blacked_out && frame->valid) ++cam.frames_target_visible;
      LeaderEstimate estimate;
      // latency: dm642_model: a frame that reaches the board while it is
      // busy is dropped, as on the board (no estimate from it).
      const bool board_busy = cam.dm642 && t + frame->delay < cam.busy_until;
      if (board_busy) ++cam.frames_busy;
      if (cam.pipeline && !board_busy) {
        {
          StageTimer::Scope scope(timer, "perception");
          estimate = cam.pipeline->Process(frame.value(), w.EgoState(cam.vehicle));
        }
        estimate.stamp = t;
        Tick latency = cam.latency;
        if (cam.dm642 && cam.moments) {
          const double ms = ModelledFrameMs(*cam.dm642, cam.moments->last_work());
          cam.modelled_ms.push_back(ms);
          latency = std::max<Tick>(step, RoundLatency(ms, step));
          cam.busy_until = t + frame->delay + latency;
        }
        // In order: a frame delayed less than its predecessor waits for it.
        estimate.available = std::max(t + frame->delay + latency, cam.last_available);
        cam.last_available = estimate.available;
        if (estimate.has_measurement) {
          ++cam.frames_with_detection;
          if (target && target->in_view) {
            // Filtered range against the true camera-to-leader distance; the
            // bearing of the measurement against the true direction.
            const double c = estimate.p_cam.normalized().dot(target->p_cam_obj.normalized());
            const double bearing_err_deg = RadToDeg(std::acos(std::clamp(c, -1.0, 1.0)));
            for (size_t k = 0; k < run.controllers.size(); ++k) {
              if (run.controllers[k].camera_stage != static_cast<int>(ci)) continue;
              metrics[k].AddRange(estimate.range_m, target->range_m);
              metrics[k].AddBearing(bearing_err_deg);
            }
          }
        }
        cam.estimates.Push(estimate.available, estimate);
      }
      if (video && static_cast<int>(ci) == video_camera) {
        StageTimer::Scope scope(timer, "video");
        const perception::Detections none;
        if (Status st =
                video->Add(frame.value(), cam.pipeline ? cam.pipeline->last_detections() : none,
                           cam.pipeline ? &estimate : nullptr, target);
            !st.ok()) {
          return Internal(st);
        }
      }
    }

    for (size_t k = 0; k < run.controllers.size(); ++k) {
      ControllerStage& ctl = run.controllers[k];
      SendRadio(s, run, t, ctl);
      if (!run.scheduler->Due(ctl.schedule_id, t)) continue;
      StageTimer::Scope scope(timer, "control");
      control::FormationInput in;
      in.now = t;
      in.ego = w.EgoState(ctl.vehicle);
      // A gimballed camera stays on the leader whatever the nose does.
      if (ctl.config->gimbal) in.yaw = control::YawMode::kLeaderHeading;
      const std::optional<LeaderEstimate> vision = VisionEstimate(run, ctl, t);
      const std::optional<LeaderEstimate> radio = RadioEstimate(ctl, t);
      in.leader = control::SelectLeader(ctl.config->source, vision, radio);
      ctl.has_estimate = ctl.config->source == control::LeaderSource::kVision  ? vision.has_value()
                         : ctl.config->source == control::LeaderSource::kRadio ? radio.has_value()
                                                                               : vision || radio;
      ctl.last_estimate = in.leader;
      const double dt = ToSeconds(run.scheduler->period(ctl.schedule_id));
      ctl.command = control::ComputeFormation(ctl.config->formation, in, ctl.state, dt);
      run.vehicles[ctl.vehicle].autopilot->SetVelocitySetpoint(ctl.command.v_world,
                                                               ctl.command.yaw_rad);
      if (Status st = SteerCamera(run, ctl, in, dt); !st.ok()) return Internal(st);
      // The period after the last tick is not simulated, so it is not counted.
      if (t < end) metrics[k].AddTrackState(in.leader.state, dt);
    }

    if (run.scheduler->Due(record_id, t)) {
      StageTimer::Scope scope(timer, "record");
      std::vector<double> row = {ToSeconds(t)};
      for (int v = 0; v < w.num_vehicles(); ++v) {
        const VehicleState st = w.EgoState(v);
        row.insert(row.end(), {st.p_world.x(), st.p_world.y(), st.p_world.z(), st.v_world.x(),
                               st.v_world.y(), st.v_world.z(), YawOf(st.q_world_body)});
      }
      for (size_t k = 0; k < run.controllers.size(); ++k) {
        const ControllerStage& ctl = run.controllers[k];
        const VehicleState f = w.EgoState(ctl.vehicle), l = w.EgoState(ctl.leader_vehicle);
        const Vec3 rel_true = l.p_world - f.p_world;
        // Before the first estimate there is nothing to record: NaN ("nan" in the CSV).
        const double nan = std::numeric_limits<double>::quiet_NaN();
        LeaderEstimate e = ctl.last_estimate;
        if (!ctl.has_estimate) {
          e.p_world = Vec3::Constant(nan);
          e.range_m = nan;
          e.heading_rad = nan;
        }
        const Vec3 rel_est = e.p_world - f.p_world;
        const Vec3 err = TrueFormationError(w, ctl);
        metrics[k].AddFormation(ToSeconds(t), err.norm());
        metrics[k].AddHeading(ToSeconds(t), YawOf(l.q_world_body), e.heading_rad,
                              ctl.has_estimate && e.state != TrackState::kLost);
        const auto& c = ctl.command;
        row.insert(row.end(), {rel_true.x(),
                               rel_true.y(),
                               rel_true.z(),
                               rel_est.x(),
                               rel_est.y(),
                               rel_est.z(),
                               e.p_world.x(),
                               e.p_world.y(),
                               e.p_world.z(),
                               TrackCode(e.state),
                               rel_true.norm(),
                               e.range_m,
                               TrueLeaderHeading(l),
                               e.heading_rad,
                               err.norm(),
                               err.x(),
                               err.y(),
                               err.z(),
                               c.v_world.x(),
                               c.v_world.y(),
                               c.v_world.z(),
                               c.yaw_rad,
                               static_cast<double>(c.mode)});
      }
      recorder.Add(std::move(row));
    }

    if (t >= end || stop) break;
    {
      StageTimer::Scope scope(timer, "autopilot");
      const double dt = ToSeconds(step);
      for (int v = 0; v < w.num_vehicles(); ++v) {
        w.SetMotorCommands(v, run.vehicles[v].autopilot->Update(w.EgoState(v), dt));
      }
    }
    {
      StageTimer::Scope scope(timer, "physics");
      w.Step();
    }
    progress.Set(ToSeconds(t));
  }
  progress.Done();

  result.metrics = WorstOf(metrics);
  result.expectations = CheckExpectations(s.expectations, result.metrics);
  result.passed = std::all_of(result.expectations.begin(), result.expectations.end(),
                              [](const ExpectationResult& e) { return e.pass; });
  result.timings = timer.Summary();
  for (const CameraStage& cam : run.cameras) {
    if (!cam.pipeline) continue;
    RunResult::CameraRun c{cam.full_name, cam.frames, cam.frames - cam.frames_busy, cam.frames_busy,
                           0};
    if (!cam.modelled_ms.empty()) {
      std::vector<double> ms = cam.modelled_ms;
      std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
      c.modelled_ms_median = ms[ms.size() / 2];
    }
    result.cameras.push_back(c);
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.real_time_factor = s.duration_s / result.wall_s;

  if (opt.write_outputs) {
    if (video) {
      if (Status st = video->Finish(); !st.ok()) return Internal(st);
    }
    if (Status st = recorder.WriteCsv(result.out_dir / "timeseries.csv"); !st.ok())
      return Internal(st);
    if (!injections.empty()) {
      if (Status st = WriteFileAtomic(result.out_dir / "injections.jsonl", injections); !st.ok()) {
        return Internal(st);
      }
    }
    if (opt.plots) {
      if (Status st = WriteRunPlots(s, recorder, result.out_dir); !st.ok()) return Internal(st);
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
