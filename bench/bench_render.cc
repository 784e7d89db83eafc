// Render cost per frame on the real world: open_field.xml with a leader 20 m
// ahead of a follower whose nose cameras (320x240, 640x480, 1280x720) render
// it. Request levels: colour only; colour + depth; colour + depth +
// segmentation + labels (with unoccluded counts); colour + labels. An
// infrared-class camera (640x512, 32 deg horizontal field of view, as a FLIR
// Quark) compares the infrared mode (RenderRequest::ir, default IrOptions)
// with colour, alone and with labels. Counters break each frame down as
// RenderTimings does (ms per frame, averaged over iterations); proc_cpu_ms is
// the CPU time of all threads per frame.
//
//   bench_render --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   UAVTB_BENCH_WORLD=/path/to/variant.xml bench_render ...   (another base world)
#include <benchmark/benchmark.h>
#include <time.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "support/world_renderer.h"
#include "uavtb/core/frames.h"
#include "uavtb/render/renderer.h"
#include "uavtb/sim/world.h"

namespace uavtb::render {
namespace {

struct Resolution {
  const char* camera;
  int width, height;
  double hfov_deg;  // 0: CameraMount's default fovy
};
constexpr Resolution kResolutions[] = {{"nose320", 320, 240, 0},
                                       {"nose640", 640, 480, 0},
                                       {"nose1280", 1280, 720, 0},
                                       {"quark", 640, 512, 32}};
constexpr int kQuark = 3;

sim::WorldSpec BenchSpec() {
  sim::WorldSpec spec = uavtb::testing::OpenFieldSpec();
  // UAVTB_BENCH_WORLD compares variants of the base world (MSAA, plane grid).
  if (const char* world_override = std::getenv("UAVTB_BENCH_WORLD")) {
    spec.world_file = world_override;
  }
  const sim::VehicleSpec leader = uavtb::testing::Quadrotor("leader", Vec3(20, 0, 30));
  sim::VehicleSpec follower = uavtb::testing::Quadrotor("follower", Vec3(0, 0, 30));
  follower.livery_rgb = Vec3(0.2, 0.3, 0.9);
  for (const Resolution& r : kResolutions) {
    sim::CameraMount mount;
    mount.name = r.camera;
    mount.width = r.width;
    mount.height = r.height;
    if (r.hfov_deg > 0) {
      const double tan_half = std::tan(DegToRad(r.hfov_deg / 2)) * r.height / r.width;
      mount.fovy_deg = RadToDeg(2.0 * std::atan(tan_half));
    }
    follower.cameras.push_back(mount);
  }
  spec.vehicles = {leader, follower};
  return spec;
}

// One world and renderer for every benchmark (creating them takes seconds).
struct Bench {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<Renderer> renderer;
  std::string error;
};

Bench& GetBench() {
  static Bench* bench = [] {
    auto* b = new Bench;
    StatusOr<uavtb::testing::WorldRenderer> built =
        uavtb::testing::CreateWorldRenderer(BenchSpec());
    if (!built.ok()) {
      b->error = built.status().message();
      return b;
    }
    b->world = std::move(built->world);
    b->renderer = std::move(built->renderer);
    b->world->Step();  // kinematics of a stepped state
    return b;
  }();
  return *bench;
}

// CPU time of the whole process, llvmpipe's rasteriser threads included (the
// benchmark's own CPU column counts the calling thread only).
double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// kRgbLabels is what a closed-loop run needs (image for perception, labels
// for metrics); kAll is what datagen needs. kIr and kIrLabels are kRgb and
// kRgbLabels with an infrared image.
enum Level { kRgb = 0, kRgbDepth = 1, kAll = 2, kRgbLabels = 3, kIr = 4, kIrLabels = 5 };

void BM_Render(benchmark::State& state) {
  Bench& bench = GetBench();
  if (!bench.error.empty()) {
    state.SkipWithError(bench.error.c_str());
    return;
  }
  const Resolution& resolution = kResolutions[state.range(0)];
  const auto level = static_cast<Level>(state.range(1));
  RenderRequest request;
  request.depth = level == kRgbDepth || level == kAll;
  request.segmentation = level == kAll;
  request.labels = request.visibility = level == kAll || level == kRgbLabels || level == kIrLabels;
  if (level == kIr || level == kIrLabels) request.ir = IrOptions{};
  const std::string camera = std::string("follower/") + resolution.camera;

  GroundTruth truth;
  RenderTimings sum;
  const double cpu_start_ms = ProcessCpuMs();
  for (auto _ : state) {
    StatusOr<Frame> frame = bench.renderer->Render(*bench.world, camera, request, &truth);
    if (!frame.ok()) {
      state.SkipWithError(frame.status().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(frame->image.data);
    const RenderTimings& t = bench.renderer->last_timings();
    sum.scene_ms += t.scene_ms;
    sum.rgb_ms += t.rgb_ms;
    sum.ir_ms += t.ir_ms;
    sum.depth_ms += t.depth_ms;
    sum.segmentation_ms += t.segmentation_ms;
    sum.labels_ms += t.labels_ms;
    sum.gl_draw_ms += t.gl_draw_ms;
    sum.gl_read_ms += t.gl_read_ms;
    sum.drawn_geoms = t.drawn_geoms;
    sum.draw_calls = t.draw_calls;
  }
  const auto avg = benchmark::Counter::kAvgIterations;
  state.counters["proc_cpu_ms"] = benchmark::Counter(ProcessCpuMs() - cpu_start_ms, avg);
  state.counters["scene_ms"] = benchmark::Counter(sum.scene_ms, avg);
  state.counters["rgb_ms"] = benchmark::Counter(sum.rgb_ms, avg);
  state.counters["ir_ms"] = benchmark::Counter(sum.ir_ms, avg);
  state.counters["depth_ms"] = benchmark::Counter(sum.depth_ms, avg);
  state.counters["seg_ms"] = benchmark::Counter(sum.segmentation_ms, avg);
  state.counters["labels_ms"] = benchmark::Counter(sum.labels_ms, avg);
  state.counters["draw_ms"] = benchmark::Counter(sum.gl_draw_ms, avg);
  state.counters["read_ms"] = benchmark::Counter(sum.gl_read_ms, avg);
  state.counters["geoms"] = sum.drawn_geoms;
  state.counters["draws"] = sum.draw_calls;
  static const char* kLevelNames[] = {"rgb",        "rgb+depth", "rgb+depth+seg+labels",
                                      "rgb+labels", "ir",        "ir+labels"};
  state.SetLabel(std::to_string(resolution.width) + "x" + std::to_string(resolution.height) + " " +
                 kLevelNames[level]);
}

BENCHMARK(BM_Render)
    ->ArgsProduct({{0, 1, 2}, {kRgb, kRgbDepth, kAll, kRgbLabels}})
    ->ArgNames({"res", "level"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe rasterises on its own threads
BENCHMARK(BM_Render)
    ->ArgsProduct({{kQuark}, {kRgb, kIr, kRgbLabels, kIrLabels}})
    ->ArgNames({"res", "level"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace uavtb::render

BENCHMARK_MAIN();
