// Per-frame cost of the leader_moments pipeline on 640 x 480 colour frames,
// one core (cv::setNumThreads(1)), with the time of each stage. The scene is
// the pipeline tests' (tests/perception/leader_moments_scene.h): a sky over
// a textured ground, the camera panning 1 px per frame back and forth, a
// 40 x 15 px leader held still in the view. Tables: 343 entries (the size of the
// paper's Database-2) of Zernike order 10, made of the leader's silhouette
// turned in 343 steps. Identification runs on every frame here (the
// pipeline's default is every 5th). Reported as the median of 5
// repetitions, per frame:
//   bench_leader_pipeline --benchmark_report_aggregates_only=true
// The counters are milliseconds per frame: `target_ms` is stabilise +
// background subtraction (with the window's background) + blob +
// identification + pose; `track_ms` (mean shift) and `filter_ms` (the
// Kalman filter) come on top. dm642 = 1: the same pipeline on the DM642
// fixed-point kernels as emulated here (arithmetic: dm642; their table
// measured by the kernels), to set beside the float ones, not a DM642 time.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "support/leader_moments_scene.h"
#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

namespace {

namespace perception = uavtb::perception;
using perception::LeaderStage;

constexpr int kFrames = 64;
const cv::Point2d kCentre(319.5, 239.5);

struct Fixture {
  std::vector<uavtb::render::Frame> frames;
  std::shared_ptr<const perception::PoseTable> table;
  // The same entries measured by the DM642 kernels (arithmetic: dm642).
  std::shared_ptr<const perception::PoseTable> dm642_table;
};

const Fixture& Scene() {
  static const Fixture fixture = [] {
    Fixture f;
    const perception::testing::LeaderScene scene;
    // Back and forth, so that the sequence can loop without a jump.
    for (int k = 0; k < 2 * kFrames; ++k) {
      const int x = k < kFrames ? k : 2 * kFrames - 1 - k;
      f.frames.push_back(perception::testing::MakeFrame(scene.Frame({x, 0}, kCentre, 1.0),
                                                        uavtb::FromSeconds(k / 15.0)));
    }
    cv::Mat sky, grey;
    cv::cvtColor(scene.Frame({0, 0}, kCentre, 0), sky, cv::COLOR_BGR2GRAY);
    cv::cvtColor(scene.Frame({0, 0}, kCentre, 1.0), grey, cv::COLOR_BGR2GRAY);
    const auto cut = perception::CutLeaderSilhouette(grey, sky, {});
    perception::PoseTableOptions options;
    options.reference_range_m = 20;
    auto table = perception::CreatePoseTable(options).value();
    perception::PoseTableOptions fixed_options = options;
    fixed_options.signature.vector.zernike.grid_size = 64;
    auto fixed = perception::CreateEmptyDm642PoseTable(fixed_options).value();
    const cv::Mat padded = [&] {
      cv::Mat m = cv::Mat::zeros(cut->mask.rows + 40, cut->mask.cols + 40, CV_8UC1);
      cut->mask.copyTo(m(cv::Rect(20, 20, cut->mask.cols, cut->mask.rows)));
      return m;
    }();
    const std::vector<perception::PoseAngles> poses = GridPoses(perception::kDatabase2Grid);
    for (size_t k = 0; k < poses.size(); ++k) {
      const cv::Point2f c(padded.cols / 2.0f, padded.rows / 2.0f);
      cv::Mat turned;
      cv::warpAffine(padded, turned, cv::getRotationMatrix2D(c, 0.5 * k, 1.0), padded.size(),
                     cv::INTER_NEAREST);
      if (!table->Add(0, poses[k], turned).ok()) std::abort();
      if (!fixed->Add(0, poses[k], turned).ok()) std::abort();
    }
    f.table = std::move(table);
    f.dm642_table = std::move(fixed);
    return f;
  }();
  return fixture;
}

void BM_LeaderPipeline(benchmark::State& state) {
  cv::setNumThreads(1);
  const Fixture& f = Scene();
  perception::LeaderMomentsOptions o;
  o.bgsub = static_cast<perception::BgsubMethod>(state.range(0));
  o.identify_every_n_frames = 1;
  o.tracker.leader_span_m = 2.0;
  const bool dm642 = state.range(1) == 1;
  perception::LeaderMomentsResources resources{f.table, f.table, nullptr};
  if (dm642) resources = {f.dm642_table, f.dm642_table, perception::Dm642LeaderKernels()};
  auto made = perception::CreateLeaderMomentsPipeline(o, resources);
  if (!made.ok()) {
    state.SkipWithError(made.status().message().c_str());
    return;
  }
  auto pipeline = std::move(made).value();
  uavtb::VehicleState ego = perception::testing::Ego();
  const uavtb::Vec3 expected(20, 0, 0);
  // Acquire first: the measured frames are tracked ones.
  for (int k = 0; k < 8; ++k) {
    pipeline->ProcessFrame(f.frames[k], ego, expected);
  }
  if (!pipeline->tracking()) state.SkipWithError("the leader was not acquired");
  std::array<double, perception::kLeaderStageCount> sum{};
  long n = 0;
  int k = 8;
  long tick = k;
  for (auto _ : state) {
    uavtb::render::Frame frame = f.frames[k];  // shares the pixels
    frame.stamp = uavtb::FromSeconds(static_cast<double>(tick++) / 15.0);
    benchmark::DoNotOptimize(pipeline->ProcessFrame(frame, ego, expected));
    for (int s = 0; s < perception::kLeaderStageCount; ++s) sum[s] += pipeline->last_stage_ms()[s];
    ++n;
    k = (k + 1) % static_cast<int>(f.frames.size());
  }
  const auto mean = [&](LeaderStage s) { return sum[static_cast<int>(s)] / std::max(n, 1L); };
  double target = 0;
  for (const LeaderStage s : {LeaderStage::kGrey, LeaderStage::kNoise, LeaderStage::kStabilize, LeaderStage::kBgsub,
                              LeaderStage::kBlob, LeaderStage::kIdentify, LeaderStage::kPose}) {
    state.counters[std::string(perception::LeaderStageName(s)) + "_ms"] = mean(s);
    target += mean(s);
  }
  state.counters["target_ms"] = target;
  state.counters["track_ms"] = mean(LeaderStage::kTrack);
  state.counters["filter_ms"] = mean(LeaderStage::kFilter);
  state.SetLabel(std::string(perception::BgsubMethodName(o.bgsub)) + (dm642 ? " dm642" : " float"));
}

BENCHMARK(BM_LeaderPipeline)
    ->ArgNames({"bgsub", "dm642"})
    ->Args({static_cast<int>(perception::BgsubMethod::kFrameDifference), 0})
    ->Args({static_cast<int>(perception::BgsubMethod::kApproxMedian), 0})
    ->Args({static_cast<int>(perception::BgsubMethod::kMixtureOfGaussians), 0})
    // The DM642 kernels, emulated on this host (arithmetic: dm642).
    ->Args({static_cast<int>(perception::BgsubMethod::kFrameDifference), 1})
    ->Args({static_cast<int>(perception::BgsubMethod::kApproxMedian), 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
