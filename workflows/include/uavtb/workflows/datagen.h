// Labelled training data (`uavtb datagen SPEC.yaml --out DIR`,
// docs/datagen.md): closed-loop runs of a scenario, randomised per sequence
// from named seeded streams, with every frame of one camera written out with
// the renderer's own ground truth: images, COCO, YOLO, MOTChallenge, pose,
// depth, masks and the injector parameters applied.
//
// Identity: sequence k of a spec and seed is the same whoever renders it. Its
// draws come from Rng(seed, "datagen.sequence", k) and its run's seed is
// drawn there too, so `--shard i/N` (the sequences k with k mod N = i) writes
// exactly the files an unsharded run writes for those sequences, and
// MergeDatagen joins shards into the unsharded dataset byte for byte.
//
// Crash safety: every file is written under a temporary name and renamed; a
// sequence's record (sequences/<seq>.json, with the checksum of each of its
// files) is written after its frames, and the dataset-level files (COCO,
// MOT, the manifest dataset.json last) after every sequence. Running the same
// command again skips the sequences whose records verify and redoes the rest.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

// A drawn number: uniform real in [lo, hi], or an integer in [lo, hi].
struct DrawRange {
  double lo = 0, hi = 0;
  bool integer = false;
  bool given = false;  // false: the key was absent, nothing is drawn
};

struct LabelFilter {
  double min_visible_fraction = 0.05;  // below: no label at all
  int min_box_px = 2;                  // smaller side of the box, below: no label
  // Labelled but flagged `difficult` (as PASCAL VOC and KITTI do) below these.
  double difficult_visible_fraction = 0.5;
  int difficult_box_px = 12;
};

// One injector of the randomised chain: its YAML entry with {uniform: [a, b]},
// {integer: [a, b]} or {choice: [...]} in place of values, applied to a
// sequence with `probability`.
struct InjectorTemplate {
  std::string type;
  std::string yaml;  // the entry as written, samplers included (re-parsed per sequence)
  double probability = 1.0;
  int line = 0;
};

struct DatagenRandomization {
  std::vector<std::filesystem::path> worlds;  // resolved; empty: the scenario's
  // A catalogue airframe per sequence for one vehicle (uniform over the
  // classes), scaled to a drawn largest extent; "" : no airframe draw.
  std::string airframe_vehicle;
  std::vector<std::string> airframe_classes;
  DrawRange airframe_size_m;
  std::string livery_vehicle;  // "" : no livery draw
  Vec3 livery_min = Vec3::Zero(), livery_max = Vec3::Ones();
  // The formation offset of the capture camera's vehicle (leader frame), per axis.
  DrawRange offset[3];
  DrawRange speed;  // every waypoint speed of every path (the capture vehicle's path too)
  // The scenario's environment (sim::EnvironmentOptions), per sequence: a
  // time of day or sun angles, sun and sky strength, a ground material
  // (uniform over the names) and a ground tint (uniform per channel).
  DrawRange time_of_day_h, sun_elevation_deg, sun_azimuth_deg, sun_intensity, ambient;
  std::vector<std::string> grounds;
  bool ground_tint = false;
  Vec3 ground_tint_min = Vec3::Ones(), ground_tint_max = Vec3::Ones();
  DrawRange fovy_deg, camera_pitch_deg;
  std::vector<InjectorTemplate> injectors;
};

struct DatagenSpec {
  std::filesystem::path source;
  std::string text;  // the spec file as read (its checksum identifies the dataset)
  std::string name;
  std::filesystem::path scenario_file;
  Scenario scenario;
  std::uint64_t seed = 1;
  int sequences = 1;
  int frames_per_sequence = 100;
  std::string camera;         // "<vehicle>/<camera>"; default: the first with perception
  double frame_rate_hz = 10;  // capture rate (the camera runs at it)
  double warmup_s = 2;        // simulated time before the first frame
  // path: the capture vehicle flies the leader's path shifted by the
  // formation offset (autopilot only, so appearance draws cannot make it lose
  // the leader); closed_loop: the scenario's own perception and formation
  // controller fly it.
  std::string flight = "path";
  std::string image_format = "png";  // png | jpg
  int jpeg_quality = 95;
  std::optional<int> msaa_samples;  // images.msaa_samples: overrides the scenario's
  bool depth = true, masks = true;
  std::string segmentation = "rle";  // rle | polygon (COCO)
  LabelFilter filter;
  DatagenRandomization randomize;
};

StatusOr<DatagenSpec> LoadDatagenSpec(const std::filesystem::path& path);

struct Shard {
  int index = 0, count = 1;
};
// "i/N" with 0 <= i < N.
StatusOr<Shard> ParseShard(const std::string& text);

struct DatagenOptions {
  std::filesystem::path out_dir;
  std::optional<std::uint64_t> seed;  // overrides the spec's
  Shard shard;
  // Sequences rendered at a time. 1: in this process; more: in forked
  // processes, which needs a process that has not rendered before (the
  // software rasteriser's worker threads do not survive a fork).
  int jobs = 1;
  bool progress = false;  // progress bar with ETA on stderr
};

struct DatagenResult {
  int sequences_done = 0;     // rendered by this call
  int sequences_skipped = 0;  // already complete (resume)
  long frames = 0;            // labelled frames rendered by this call
  double wall_s = 0;
  double frames_per_s = 0;
  bool finalized = false;  // dataset-level files written (unsharded runs)
  // With jobs = 1: total milliseconds and calls per stage over the rendered
  // sequences (render, inject, physics, ..., and write: encoding, checksums,
  // files); empty with several processes.
  std::vector<StageTiming> timings;
};

StatusOr<DatagenResult> RunDatagen(const DatagenSpec& spec, const DatagenOptions& options);

// Joins shard folders (every shard of one spec and seed, each once) into
// `out_dir`, which then equals the unsharded run byte for byte.
Status MergeDatagen(const std::vector<std::filesystem::path>& shard_dirs,
                    const std::filesystem::path& out_dir);

struct VerifyResult {
  long files = 0;
  std::vector<std::string> problems;  // missing, wrong size, wrong checksum, unlisted
};
// Checks every file dataset.json lists (size and SHA-256) and that no other
// file is present.
StatusOr<VerifyResult> VerifyDataset(const std::filesystem::path& dir);

}  // namespace uavtb::workflows
