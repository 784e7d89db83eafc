// Per-frame cost of the colour-blob pipeline (detector + leader tracker) on a
// synthetic 640 x 480 frame: sky gradient, checker ground, grey/white/brown
// structures and a leader ~12 px wide (20 m away), and on an all-black frame
// (camera blackout); the same scene under Gaussian noise of sigma 36
// (variance 0.02: the figure-ground path, segment/noise.h and
// detect/figure_ground.h), and the noise estimator alone. Run with
//   bench_perception --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <random>

#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/perception/segment/noise.h"

namespace {

using uavtb::Vec3;
using uavtb::VehicleState;
namespace perception = uavtb::perception;
namespace render = uavtb::render;

constexpr int kWidth = 640, kHeight = 480, kHorizon = 250;

cv::Mat SyntheticScene() {
  cv::Mat img(kHeight, kWidth, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
      if (r < kHorizon) {
        const double t = static_cast<double>(r) / kHorizon;
        px = cv::Vec3b(static_cast<uchar>(225 - 10 * t), static_cast<uchar>(170 + 40 * t),
                       static_cast<uchar>(120 + 85 * t));
      } else {
        const int size = 4 + (r - kHorizon) / 4;
        const bool odd = ((c / size) + ((r - kHorizon) / size)) % 2;
        px = odd ? cv::Vec3b(60, 125, 70) : cv::Vec3b(70, 90, 120);
      }
    }
  }
  cv::rectangle(img, cv::Rect(40, kHorizon - 60, 50, 80), cv::Scalar(150, 150, 150), cv::FILLED);
  cv::rectangle(img, cv::Rect(120, kHorizon - 35, 70, 55), cv::Scalar(240, 240, 240), cv::FILLED);
  cv::rectangle(img, cv::Rect(420, kHorizon - 45, 60, 65), cv::Scalar(85, 110, 150), cv::FILLED);
  // Leader from behind: two rotor-disc ellipses and an arm bar, anti-aliased.
  const cv::Scalar livery(0, 89, 255);
  cv::ellipse(img, cv::Point(318, 200), cv::Size(3, 1), 0, 0, 360, livery, cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, cv::Point(327, 200), cv::Size(3, 1), 0, 0, 360, livery, cv::FILLED, cv::LINE_AA);
  cv::line(img, cv::Point(318, 201), cv::Point(327, 201), livery, 1, cv::LINE_AA);
  return img;
}

render::Frame MakeFrame(cv::Mat image) {
  render::Frame f;
  f.image = std::move(image);
  f.camera_model = render::CameraModel::FromFovy(60.0, kWidth, kHeight);
  return f;
}

cv::Mat WithNoise(cv::Mat img, double sigma) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, sigma);
  for (int r = 0; r < img.rows; ++r) {
    uchar* p = img.ptr<uchar>(r);
    for (int c = 0; c < img.cols * 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] + n(rng));
  }
  return img;
}

// `frame` after one clean frame of the scene (the track whose prediction is
// the figure-ground detector's prior).
void RunPipeline(benchmark::State& state, render::Frame frame, bool expect_detection) {
  auto pipeline = perception::CreateColorBlobPipeline({});
  VehicleState ego;
  ego.p_world = Vec3(0, 0, 30);
  pipeline->ProcessFrame(MakeFrame(SyntheticScene()), ego);
  for (auto _ : state) {
    frame.stamp += 66'000;
    const perception::LeaderEstimate est = pipeline->ProcessFrame(frame, ego);
    benchmark::DoNotOptimize(est);
  }
  if (pipeline->last_detections().empty() == expect_detection) {
    state.SkipWithError("unexpected detection result");
  }
}

void BM_ColorBlobPipeline_Scene(benchmark::State& state) {
  RunPipeline(state, MakeFrame(SyntheticScene()), true);
}
void BM_ColorBlobPipeline_BlackFrame(benchmark::State& state) {
  RunPipeline(state, MakeFrame(cv::Mat::zeros(kHeight, kWidth, CV_8UC3)), false);
}

void BM_ColorBlobPipeline_Noisy(benchmark::State& state) {
  RunPipeline(state, MakeFrame(WithNoise(SyntheticScene(), 36.0)), true);
}
// The estimator as the pipelines call it (every fourth row).
void BM_NoiseEstimate(benchmark::State& state) {
  const cv::Mat img = WithNoise(SyntheticScene(), 36.0);
  for (auto _ : state) benchmark::DoNotOptimize(perception::EstimateNoiseSigma(img, perception::kFrontEndNoiseRowStep));
}

BENCHMARK(BM_ColorBlobPipeline_Scene)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColorBlobPipeline_BlackFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColorBlobPipeline_Noisy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NoiseEstimate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
