// Labelled frames per second of `uavtb datagen` at 640 x 480 (the
// acceptance target is 50 per second with 2 processes on a 2-core machine):
// examples/datagen_leader.yaml cut to 2 sequences x 40 frames, rendered into
// a fresh folder per iteration, with 2 processes and then 1 (in this order:
// forked renderers must start from a process that has not rendered yet,
// see RunDatagen), each with the world's 4x MSAA and without (msaa 0,
// `images: {msaa_samples: 0}`). With 1 process the
// counters also split the time per frame by stage (render: image,
// segmentation, depth and visibility passes; inject; write: PNG encoding,
// SHA-256 and files; sim: physics and autopilots; other: the rest).
//
//   bench_datagen --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "uavtb/workflows/datagen.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;

// msaa: the colour pass's samples (4: the world's own; 0: none).
const DatagenSpec* Spec(int msaa) {
  static const DatagenSpec* specs[2] = {nullptr, nullptr};
  const DatagenSpec*& spec = specs[msaa == 0 ? 0 : 1];
  if (spec) return spec;
  spec = [&]() -> const DatagenSpec* {
    const fs::path src = fs::path(UAVTB_SOURCE_DIR) / "examples/datagen_leader.yaml";
    std::ifstream in(src);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    yaml.replace(yaml.find("frames_per_sequence: 100"), 24, "frames_per_sequence: 40");
    const std::string rel = "scenario: ../";
    yaml.replace(yaml.find(rel), rel.size(), "scenario: " + std::string(UAVTB_SOURCE_DIR) + "/");
    const fs::path copy =
        fs::temp_directory_path() / ("uavtb_bench_datagen_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(copy) << yaml;
    auto loaded = LoadDatagenSpec(copy);
    fs::remove(copy);
    if (!loaded.ok()) return nullptr;
    auto* s = new DatagenSpec(loaded.value());
    if (msaa == 0) s->msaa_samples = 0;
    return s;
  }();
  return spec;
}

void BM_Datagen(benchmark::State& state) {
  const DatagenSpec* spec = Spec(static_cast<int>(state.range(1)));
  if (!spec) {
    state.SkipWithError("cannot load the spec");
    return;
  }
  const fs::path out =
      fs::temp_directory_path() / ("uavtb_bench_datagen_" + std::to_string(::getpid()));
  long frames = 0;
  double wall_s = 0;
  std::map<std::string, double> stage_ms;
  for (auto _ : state) {
    fs::remove_all(out);
    DatagenOptions opt;
    opt.out_dir = out;
    opt.jobs = static_cast<int>(state.range(0));
    auto r = RunDatagen(*spec, opt);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      break;
    }
    frames += r->frames;
    wall_s += r->wall_s;
    for (const auto& t : r->timings) stage_ms[t.stage] += t.total_ms;
  }
  fs::remove_all(out);
  state.counters["frames_per_s"] = wall_s > 0 ? frames / wall_s : 0;
  if (frames > 0 && !stage_ms.empty()) {
    const double per_frame = 1.0 / static_cast<double>(frames);
    const double total = wall_s * 1000.0 * per_frame;
    double known = 0;
    for (const char* s : {"render", "inject", "write"}) {
      state.counters[std::string(s) + "_ms"] = stage_ms[s] * per_frame;
      known += stage_ms[s] * per_frame;
    }
    const double sim = (stage_ms["physics"] + stage_ms["autopilot"]) * per_frame;
    state.counters["sim_ms"] = sim;
    state.counters["other_ms"] = total - known - sim;
  }
}
BENCHMARK(BM_Datagen)
    ->Args({2, 4})
    ->Args({2, 0})
    ->Args({1, 4})
    ->Args({1, 0})
    ->ArgNames({"processes", "msaa"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace uavtb::workflows

BENCHMARK_MAIN();
