// Sub-frame injectors on the real world: exposure_blur and rolling_shutter
// re-render the camera at later instants (render/inject/subframes.h), so
// their cost is dominated by one render per sub-frame. A 640x480 nose camera
// on a follower 20 m behind a leader in open_field.xml; the vehicles hover
// under constant motor commands (the look-ahead steps the physics too).
// Counters: ms_per_subframe is the wall time of one frame divided by its
// sub-frame renders; renders is the count per frame. A plain render of the
// same camera is the reference.
//
//   bench_subframes --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "support/world_renderer.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/inject/subframe_blur.h"
#include "uavtb/render/inject/subframes.h"
#include "uavtb/render/renderer.h"
#include "uavtb/sim/world.h"

namespace uavtb::render {
namespace {

constexpr char kCamera[] = "follower/nose";

struct Bench {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<WorldSubframeSource> source;
  RenderRequest request;
  std::string error;
};

Bench& GetBench() {
  static Bench* bench = [] {
    auto* b = new Bench;
    sim::WorldSpec spec = uavtb::testing::OpenFieldSpec();
    sim::CameraMount nose;
    nose.name = "nose";
    sim::VehicleSpec follower = uavtb::testing::Quadrotor("follower", Vec3(0, 0, 30), {nose});
    follower.livery_rgb = Vec3(0.2, 0.3, 0.9);
    spec.vehicles = {uavtb::testing::Quadrotor("leader", Vec3(20, 0, 30)), follower};
    auto built = uavtb::testing::CreateWorldRenderer(spec);
    if (!built.ok()) {
      b->error = built.status().message();
      return b;
    }
    b->world = std::move(built->world);
    b->renderer = std::move(built->renderer);
    b->request.labels = false;
    b->source = std::make_unique<WorldSubframeSource>(*b->world, *b->renderer, kCamera, b->request);
    return b;
  }();
  return *bench;
}

// cppcheck-suppress constParameter ; the range-for needs a mutable State
void RunSubframeInjector(benchmark::State& state, Injector& injector) {
  Bench& b = GetBench();
  if (!b.error.empty()) {
    state.SkipWithError(b.error.c_str());
    return;
  }
  auto rendered = b.renderer->Render(*b.world, kCamera, b.request, nullptr);
  if (!rendered.ok()) {
    state.SkipWithError(rendered.status().message().c_str());
    return;
  }
  const Frame clean = rendered.value();
  Rng rng(1, "inject." + injector.name(), kCamera);
  Status status;
  InjectContext ctx{rng, nullptr, nullptr, b.source.get(), &status};
  const int renders_before = b.source->renders();
  double wall_s = 0;
  for (auto _ : state) {
    Frame frame = clean;
    frame.image = clean.image.clone();
    const auto t0 = std::chrono::steady_clock::now();
    injector.Apply(frame, ctx);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(frame.image.data);
  }
  if (!status.ok()) state.SkipWithError(status.message().c_str());
  const double renders = b.source->renders() - renders_before;
  state.counters["renders"] = renders / static_cast<double>(state.iterations());
  state.counters["ms_per_subframe"] = renders > 0 ? 1e3 * wall_s / renders : 0;
}

void BM_PlainRender(benchmark::State& state) {
  Bench& b = GetBench();
  if (!b.error.empty()) {
    state.SkipWithError(b.error.c_str());
    return;
  }
  for (auto _ : state) {
    auto frame = b.renderer->Render(*b.world, kCamera, b.request, nullptr);
    benchmark::DoNotOptimize(frame.ok());
  }
}

void BM_ExposureBlur(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto injector = CreateExposureBlur({.exposure_ms = 2.0 * (n - 1), .subframes = n});
  RunSubframeInjector(state, *injector);
}

void BM_RollingShutter(benchmark::State& state) {
  auto injector =
      CreateRollingShutter({.readout_ms = 30, .bands = static_cast<int>(state.range(0))});
  RunSubframeInjector(state, *injector);
}

#define UAVTB_SUBFRAME_BENCH(fn) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true)

UAVTB_SUBFRAME_BENCH(BM_PlainRender);
UAVTB_SUBFRAME_BENCH(BM_ExposureBlur)->Arg(5)->Arg(11);
UAVTB_SUBFRAME_BENCH(BM_RollingShutter)->Arg(8)->Arg(16);

}  // namespace
}  // namespace uavtb::render

BENCHMARK_MAIN();
