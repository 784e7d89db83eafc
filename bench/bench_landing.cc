// Per-frame cost of the landing-spot pipeline (perception/landing/) on one
// core (cv::setNumThreads(1)): 640 x 480 grey frames of a textured ground
// seen by a hovering camera that wanders (0.7 px per frame and a slight
// rotation), with four walkers; and the thermal path on the same frames with
// fixed-pattern offsets (sigma 6). The time per frame is the benchmark's; the
// counters split it by stage (the pipeline's own clock, mean over the
// iterations). Median of 5 repetitions:
//   bench_landing --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "support/ego_scene.h"
#include "uavtb/perception/landing/landing_spot.h"

namespace {

namespace perception = uavtb::perception;
namespace testing = uavtb::perception::testing;

constexpr int kFrames = 40;

// `pattern_sigma` > 0: a thermal camera's fixed-pattern offsets on top.
std::vector<cv::Mat> Frames(double pattern_sigma) {
  const cv::Mat texture = testing::AerialTexture(3);
  cv::Mat pattern(texture.size(), CV_16SC1, cv::Scalar(0));
  cv::RNG rng(5);
  if (pattern_sigma > 0) rng.fill(pattern, cv::RNG::NORMAL, 0, pattern_sigma);
  std::vector<cv::Mat> frames;
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  for (int k = 0; k < kFrames; ++k) {
    // Forth and back, so the sequence repeats without a jump.
    const int phase = k < kFrames / 2 ? k : kFrames - 1 - k;
    H_frame_ref = testing::AboutCentre(0.02 * phase, 1.0, 0.7 * phase, 0.3 * phase);
    cv::Mat frame = testing::FrameThrough(texture, H_frame_ref);
    for (int w = 0; w < 4; ++w) {
      testing::PaintObject(frame(cv::Rect(80 + 120 * w + 2 * phase, 120 + 60 * w, 12, 28)));
    }
    cv::add(frame, pattern(cv::Rect(0, 0, frame.cols, frame.rows)), frame, cv::noArray(), CV_8U);
    frames.push_back(frame);
  }
  return frames;
}

// Arg 0: the RGB path (grey frames); arg 1: the thermal path, with the
// non-uniformity correction and grid-based motion on patterned frames.
void BM_LandingSpotFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  const bool ir = state.range(0) != 0;
  static const std::vector<cv::Mat> rgb = Frames(0), thermal = Frames(6);
  const std::vector<cv::Mat>& frames = ir ? thermal : rgb;
  perception::LandingSpotOptions options;
  if (ir) {
    options.nuc = true;
    options.stabilizer.grid_step_px = 32;
  }
  perception::LandingSpotFinder finder(options);
  uavtb::render::Frame frame;
  frame.camera_model = uavtb::render::CameraModel::FromFovy(60.0, 640, 480);
  uavtb::VehicleState nav;
  nav.p_world = uavtb::Vec3(0, 0, 30);
  std::array<double, perception::kLandingStageCount> sum{};
  std::size_t i = 0;
  int lost = 0;
  for (int k = 0; k < 12; ++k) {  // past the model's first frames
    frame.image = frames[i++ % frames.size()];
    finder.Process(frame, nav);
  }
  for (auto _ : state) {
    frame.image = frames[i++ % frames.size()];
    const perception::LandingSpot spot = finder.Process(frame, nav);
    lost += spot.motion.valid ? 0 : 1;
    for (int s = 0; s < perception::kLandingStageCount; ++s) sum[s] += finder.stage_ms()[s];
    benchmark::DoNotOptimize(spot.spot_px);
  }
  if (lost > 0) state.SkipWithError("the stabiliser lost the sequence");
  for (int s = 0; s < perception::kLandingStageCount; ++s) {
    state.counters[std::string(
                       perception::LandingStageName(static_cast<perception::LandingStage>(s))) +
                   "_ms"] = sum[s] / static_cast<double>(state.iterations());
  }
}

BENCHMARK(BM_LandingSpotFrame)
    ->ArgName("ir")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
