// Per-frame cost of each camera-effect injector on a 640 x 480 BGR frame
// (a smooth gradient, so Poisson noise sees means from 0 to 255). Each
// iteration copies the clean frame (~0.9 MB, a few tens of microseconds)
// before applying the injector, so effects do not accumulate. Reports the
// median of 5 repetitions by default.
#include <benchmark/benchmark.h>

#include <memory>

#include "uavtb/core/rng.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"

namespace {

namespace render = uavtb::render;

constexpr int kWidth = 640, kHeight = 480;

cv::Mat GradientFrame() {
  cv::Mat img(kHeight, kWidth, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      img.at<cv::Vec3b>(r, c) =
          cv::Vec3b(static_cast<uchar>(c * 255 / kWidth), static_cast<uchar>(r * 255 / kHeight),
                    static_cast<uchar>((r + c) * 255 / (kWidth + kHeight)));
    }
  }
  return img;
}

// cppcheck-suppress constParameter ; the range-for needs a mutable State
void RunInjector(benchmark::State& state, const std::unique_ptr<render::Injector>& injector) {
  const cv::Mat clean = GradientFrame();
  render::Frame frame;
  frame.camera = "follower/nose";
  uavtb::Rng rng(1, "inject." + injector->name(), frame.camera);
  render::InjectContext ctx{rng};
  for (auto _ : state) {
    clean.copyTo(frame.image);
    injector->Apply(frame, ctx);
    benchmark::DoNotOptimize(frame.image.data);
  }
}

void BM_GaussianNoise(benchmark::State& state) {
  RunInjector(state, render::CreateGaussianNoise({}));
}
void BM_SpeckleNoise(benchmark::State& state) {
  RunInjector(state, render::CreateSpeckleNoise({}));
}
void BM_PoissonNoise(benchmark::State& state) {
  RunInjector(state, render::CreatePoissonNoise({}));
}
void BM_MotionBlur(benchmark::State& state) {
  RunInjector(state, render::CreateMotionBlur(
                         {.length = static_cast<int>(state.range(0)), .angle_deg = 16}));
}

#define UAVTB_INJECT_BENCH(fn) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)

UAVTB_INJECT_BENCH(BM_GaussianNoise);
UAVTB_INJECT_BENCH(BM_SpeckleNoise);
UAVTB_INJECT_BENCH(BM_PoissonNoise);
UAVTB_INJECT_BENCH(BM_MotionBlur)->Arg(9)->Arg(21);

}  // namespace

BENCHMARK_MAIN();
