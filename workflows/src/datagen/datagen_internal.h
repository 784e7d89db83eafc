// Pieces of `uavtb datagen` shared by its translation units (private).
#pragma once

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "uavtb/core/rng.h"
#include "uavtb/core/status.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/workflows/datagen.h"
#include "uavtb/workflows/json_file.h"

namespace uavtb::workflows::datagen_internal {

using Json = nlohmann::ordered_json;

// The folder-level identity of a dataset (info.json): spec name and
// checksum, seed, sizes, categories. Written first, identical in every shard.
Json DatasetInfo(const DatagenSpec& spec, std::uint64_t seed);

// "seq_0003".
std::string SequenceName(int k);

// A randomised injector entry with its samplers drawn from `rng`.
StatusOr<InjectorConfig> DrawInjector(const DatagenSpec& spec, const InjectorTemplate& t, Rng& rng);

// Renders sequence k into `dir` (its frames, then sequences/<seq>.json);
// `on_frame` is called after each frame is written. The run's stage times
// (and "write": encoding, checksums, files) are added to *timings if given.
Status RenderSequence(const DatagenSpec& spec, const Json& info, int k,
                      const std::filesystem::path& dir, const std::function<void()>& on_frame,
                      std::vector<StageTiming>* timings = nullptr);

// Whether sequences/<seq>.json exists, belongs to this dataset and every file
// it lists is present with its recorded size.
bool SequenceComplete(const std::filesystem::path& dir, const Json& info, int k);

// Writes the dataset-level files from info.json and the sequence records:
// annotations/coco.json, yolo/classes.txt and yolo/data.yaml, mot/<seq>/
// (gt/gt.txt, seqinfo.ini), then dataset.json (the manifest) last.
Status Finalize(const std::filesystem::path& dir, const Json& info);

// Removes temporary files ("<name>.tmp-<pid>") a killed run left under dir.
void RemoveTempFiles(const std::filesystem::path& dir);

// Numbers in the JSON outputs: rounded to fixed decimals so that the files
// do not depend on the last bit of a floating-point sum.
inline double Round(double v, double scale = 1e6) {
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;
}

inline Json Vec(const Vec3& v, double scale = 1e6) {
  return Json::array({Round(v.x(), scale), Round(v.y(), scale), Round(v.z(), scale)});
}

// Replaces every sampler in `n` (a clone) by a value: drawn from `rng`, or
// the low / high end when `rng` is null (`high` picks which). Keys are
// visited in document order, which fixes the order of the draws.
void Substitute(YAML::Node n, Rng* rng, bool high, std::string* error);
// Reads `key`, [lo, hi] with each end in `each`, into `out` (given = true).
void ReadDraw(const yaml_reader::Map& m, std::string_view key, DrawRange& out,
              const yaml_reader::Range& each, bool integer = false);

// The scenario of sequence k, and what was drawn for it (in draw order).
StatusOr<Scenario> SequenceScenario(const DatagenSpec& spec, std::uint64_t seed, int k,
                                    Json& drawn);

// JSON files (reading: errors name the file; writing: atomic).
inline StatusOr<Json> ReadJson(const std::filesystem::path& path) { return ReadJsonFile(path); }
inline Status WriteJson(const std::filesystem::path& path, const Json& j) {
  return WriteJsonFile(path, j);
}

}  // namespace uavtb::workflows::datagen_internal
