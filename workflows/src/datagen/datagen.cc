// `uavtb datagen` and `uavtb datagen-merge` (docs/datagen.md): which
// sequences a call renders, resuming, processes, progress, shards.
#include "uavtb/workflows/datagen.h"

#include <cstdio>
#include <map>
#include <set>

#include "datagen_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/core/sha256.h"
#include "uavtb/scenarios/output/progress_bar.h"
#include "uavtb/workflows/process_pool.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using datagen_internal::Json;
using scenarios::ProgressBar;

// Renders `todo` with up to `jobs` forked processes; each child reports one
// byte per frame for the progress bar. The first sequence that fails stops
// the rest from starting.
Status RenderInProcesses(const DatagenSpec& spec, const Json& info, const std::vector<int>& todo,
                         const fs::path& dir, int jobs, ProgressBar& progress) {
  std::string failure;
  ProcessPoolCallbacks cb;
  cb.child = [&](int task, int out_fd) {
    const Status st = datagen_internal::RenderSequence(spec, info, todo[task], dir, [&] {
      if (!WriteAll(out_fd, "\1")) std::_Exit(3);
    });
    if (!st.ok()) std::fprintf(stderr, "uavtb: %s\n", st.message().c_str());
    return st.ok() ? 0 : (st.internal() ? 3 : 2);
  };
  cb.on_data = [&](int, std::string_view bytes) {
    progress.Add(static_cast<double>(bytes.size()));
  };
  cb.on_exit = [&](const ChildExit& e) {
    if (!e.ok() && failure.empty()) {
      failure = datagen_internal::SequenceName(todo[e.task]) + " failed (" + e.Describe() + ")";
    }
    return failure.empty();
  };
  if (Status st = RunInProcesses(static_cast<int>(todo.size()), jobs, cb); !st.ok()) return st;
  return failure.empty() ? Status::Ok() : Status::Internal(failure);
}

}  // namespace

namespace datagen_internal {

Json DatasetInfo(const DatagenSpec& spec, std::uint64_t seed) {
  const std::string capture_vehicle = spec.camera.substr(0, spec.camera.find('/'));
  Json object_categories = Json::object();
  std::set<std::string> names;
  // A vehicle's category: its airframe class (drawn, or fixed by the
  // scenario), else its type.
  for (const auto& v : spec.scenario.vehicles) {
    if (v.name == capture_vehicle) continue;
    if (v.name == spec.randomize.airframe_vehicle) {
      names.insert(spec.randomize.airframe_classes.begin(), spec.randomize.airframe_classes.end());
      continue;
    }
    const std::string category = v.airframe ? v.airframe->class_name : v.type;
    object_categories[v.name] = category;
    names.insert(category);
  }
  for (const auto& a : spec.scenario.actors) {
    object_categories[a.name] = a.category;
    names.insert(a.category);
  }
  Json categories = Json::array();
  int id = 0;
  for (const auto& n : names) {
    categories.push_back({{"id", ++id}, {"name", n}, {"supercategory", "object"}});
  }
  return {{"name", spec.name},
          {"tool", std::string("uavtb ") + UAVTB_VERSION},
          {"spec_sha256", Sha256Hex(spec.text)},
          {"seed", seed},
          {"sequences", spec.sequences},
          {"frames_per_sequence", spec.frames_per_sequence},
          {"frame_rate_hz", spec.frame_rate_hz},
          {"camera", spec.camera},
          {"image_format", spec.image_format},
          {"categories", categories},
          {"object_categories", object_categories}};
}

}  // namespace datagen_internal

StatusOr<DatagenResult> RunDatagen(const DatagenSpec& spec, const DatagenOptions& opt) {
  if (opt.out_dir.empty()) return Status::Error("datagen needs --out DIR");
  if (opt.jobs < 1) return Status::Error("-j must be >= 1");
  const Json info = datagen_internal::DatasetInfo(spec, opt.seed.value_or(spec.seed));
  const fs::path& dir = opt.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::Error("cannot create output folder " + dir.string());
  if (fs::exists(dir / "info.json", ec)) {
    StatusOr<Json> old = datagen_internal::ReadJson(dir / "info.json");
    if (!old.ok() || old.value() != info) {
      return Status::Error(dir.string() +
                           " holds another dataset (different spec or seed): use a new folder");
    }
  }
  const bool sharded = opt.shard.count > 1;
  const fs::path marker = sharded ? dir / "shard.json" : dir / "dataset.json";
  DatagenResult r;
  if (fs::exists(marker, ec)) {  // already complete
    r.finalized = !sharded;
    return r;
  }
  if (Status st = datagen_internal::WriteJson(dir / "info.json", info); !st.ok()) return st;
  if (Status st = WriteFileAtomic(dir / "spec.yaml", spec.text); !st.ok()) return st;
  datagen_internal::RemoveTempFiles(dir);

  std::vector<int> mine, todo;
  for (int k = opt.shard.index; k < spec.sequences; k += opt.shard.count) {
    mine.push_back(k);
    if (datagen_internal::SequenceComplete(dir, info, k)) {
      ++r.sequences_skipped;
    } else {
      todo.push_back(k);
    }
  }
  ProgressBar progress(opt.progress, static_cast<long>(todo.size()) * spec.frames_per_sequence,
                       "frames");
  if (opt.jobs == 1) {
    for (int k : todo) {
      if (Status st = datagen_internal::RenderSequence(
              spec, info, k, dir, [&] { progress.Add(1); }, &r.timings);
          !st.ok()) {
        progress.Done();
        return st;
      }
    }
  } else if (Status st = RenderInProcesses(spec, info, todo, dir, opt.jobs, progress); !st.ok()) {
    progress.Done();
    return st;
  }
  progress.Done();
  r.sequences_done = static_cast<int>(todo.size());
  r.frames = static_cast<long>(progress.done());
  r.wall_s = progress.Seconds();
  r.frames_per_s = r.wall_s > 0 ? r.frames / r.wall_s : 0;
  if (sharded) {
    Json shard = {{"index", opt.shard.index}, {"count", opt.shard.count}, {"sequences", mine}};
    if (Status st = datagen_internal::WriteJson(marker, shard); !st.ok()) return st;
  } else {
    if (Status st = datagen_internal::Finalize(dir, info); !st.ok()) return st;
    r.finalized = true;
  }
  return r;
}

Status MergeDatagen(const std::vector<fs::path>& shard_dirs, const fs::path& out_dir) {
  if (shard_dirs.empty()) return Status::Error("datagen-merge: name the shard folders");
  Json info;
  std::set<int> seen;
  int count = 0;
  std::vector<std::pair<fs::path, Json>> shards;
  std::error_code ec;
  for (const fs::path& d : shard_dirs) {
    if (fs::exists(out_dir, ec) && fs::equivalent(d, out_dir, ec)) {
      return Status::Error("datagen-merge: --out must not be one of the shards (" + d.string() +
                           ")");
    }
    StatusOr<Json> i = datagen_internal::ReadJson(d / "info.json");
    StatusOr<Json> s = datagen_internal::ReadJson(d / "shard.json");
    if (!i.ok()) return Status::Error(d.string() + " is not a datagen shard (no info.json)");
    if (!s.ok()) {
      return Status::Error(d.string() +
                           " is incomplete (no shard.json): run its datagen command again");
    }
    if (shards.empty()) {
      info = i.value();
      count = (*s)["count"];
    }
    if (i.value() != info) return Status::Error(d.string() + " is a shard of another dataset");
    if ((*s)["count"] != count) {
      return Status::Error(d.string() + " is shard " + (*s)["index"].dump() + " of " +
                           (*s)["count"].dump() + ", the first shard said " +
                           std::to_string(count));
    }
    if (!seen.insert((*s)["index"].get<int>()).second) {
      return Status::Error(d.string() + ": shard " + (*s)["index"].dump() + " given twice");
    }
    shards.emplace_back(d, s.value());
  }
  for (int i = 0; i < count; ++i) {
    if (!seen.count(i)) {
      return Status::Error("datagen-merge: shard " + std::to_string(i) + "/" +
                           std::to_string(count) + " is missing");
    }
  }
  fs::create_directories(out_dir, ec);
  if (ec) return Status::Error("cannot create output folder " + out_dir.string());
  if (fs::exists(out_dir / "info.json", ec)) {
    StatusOr<Json> old = datagen_internal::ReadJson(out_dir / "info.json");
    if (!old.ok() || old.value() != info) {
      return Status::Error(out_dir.string() + " holds another dataset: use a new folder");
    }
  }
  auto copy = [&](const fs::path& from_dir, const std::string& rel) -> Status {
    const fs::path to = out_dir / rel;
    fs::create_directories(to.parent_path(), ec);
    const fs::path tmp = TempPathFor(to);
    if (!fs::copy_file(from_dir / rel, tmp, fs::copy_options::overwrite_existing, ec)) {
      return Status::Internal("cannot copy " + (from_dir / rel).string());
    }
    return CommitTempFile(tmp, to);
  };
  for (const char* f : {"info.json", "spec.yaml"}) {
    if (Status st = copy(shards[0].first, f); !st.ok()) return st;
  }
  for (const auto& [d, s] : shards) {
    for (const Json& k : s["sequences"]) {
      const std::string rel = "sequences/" + datagen_internal::SequenceName(k.get<int>()) + ".json";
      StatusOr<Json> rec = datagen_internal::ReadJson(d / rel);
      if (!rec.ok()) return Status::Error(rec.status().message());
      for (const Json& f : (*rec)["files"]) {
        if (Status st = copy(d, f["path"].get<std::string>()); !st.ok()) return st;
      }
      if (Status st = copy(d, rel); !st.ok()) return st;
    }
  }
  return datagen_internal::Finalize(out_dir, info);
}

}  // namespace uavtb::workflows
