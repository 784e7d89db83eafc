// Dataset-level files of `uavtb datagen` (docs/datagen.md, Outputs): COCO,
// YOLO class lists, MOTChallenge sequences and the manifest, all derived from
// info.json and the sequence records, so every way of producing the
// sequences (one run, resumed runs, merged shards) ends in the same bytes.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "datagen_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/core/sha256.h"

namespace uavtb::workflows::datagen_internal {
namespace {

namespace fs = std::filesystem;

class ManifestBuilder {
 public:
  explicit ManifestBuilder(fs::path dir) : dir_(std::move(dir)) {}
  Status Write(const std::string& rel, const std::string& bytes) {
    if (Status st = WriteFileAtomic(dir_ / rel, bytes); !st.ok())
      return Status::Internal(st.message());
    Add(rel, bytes.size(), Sha256Hex(bytes));
    return Status::Ok();
  }
  Status AddExisting(const std::string& rel) {
    std::error_code ec;
    const auto size = fs::file_size(dir_ / rel, ec);
    StatusOr<std::string> h = Sha256File(dir_ / rel);
    if (ec || !h.ok()) return Status::Internal("cannot read " + (dir_ / rel).string());
    Add(rel, size, h.value());
    return Status::Ok();
  }
  void Add(const std::string& rel, std::uintmax_t size, const std::string& sha) {
    files_[rel] = {{"path", rel}, {"size", size}, {"sha256", sha}};
  }
  Json Files() const {
    Json out = Json::array();
    for (const auto& [path, entry] : files_) out.push_back(entry);
    return out;
  }

 private:
  fs::path dir_;
  std::map<std::string, Json> files_;  // sorted by path
};

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

Json Coco(const Json& info, const std::vector<Json>& records) {
  Json images = Json::array(), annotations = Json::array();
  long annotation_id = 0;
  const int frames = info["frames_per_sequence"];
  for (const Json& rec : records) {
    const int k = rec["index"];
    for (const Json& f : rec["frames"]) {
      const long image_id = static_cast<long>(k) * frames + f["index"].get<int>() + 1;
      Json im = {{"id", image_id},
                 {"file_name", f["image"]},
                 {"width", rec["camera"]["width"]},
                 {"height", rec["camera"]["height"]},
                 {"sequence", rec["sequence"]},
                 {"frame_index", f["index"]},
                 {"t_us", f["t_us"]}};
      if (f.contains("depth")) im["depth_file"] = f["depth"];
      if (f.contains("mask")) im["mask_file"] = f["mask"];
      images.push_back(im);
      for (const Json& o : f["objects"]) {
        annotations.push_back({{"id", ++annotation_id},
                               {"image_id", image_id},
                               {"category_id", o["category_id"]},
                               {"bbox", o["bbox"]},
                               {"area", o["area"]},
                               {"iscrowd", 0},
                               {"segmentation", o["segmentation"]},
                               {"track_id", o["id"]},
                               {"difficult", o["difficult"]},
                               {"visible_fraction", o["visible_fraction"]},
                               {"occlusion", o["occlusion"]},
                               {"range_m", o["range_m"]},
                               {"p_cam_m", o["p_cam_m"]},
                               {"q_cam_wxyz", o["q_cam_wxyz"]},
                               {"ypr_deg", o["ypr_deg"]}});
      }
    }
  }
  return {{"info", {{"description", info["name"]}, {"version", info["tool"]}}},
          {"licenses", Json::array()},
          {"categories", info["categories"]},
          {"images", images},
          {"annotations", annotations}};
}

// MOTChallenge ground truth: frame (1-based), id, bb_left, bb_top (1-based
// pixels, as the MOTChallenge devkit reads them), width, height, conf (1, or
// 0 for a difficult object: not considered), class, visibility.
std::string MotGt(const Json& rec) {
  std::string out;
  char buf[160];
  for (const Json& f : rec["frames"]) {
    for (const Json& o : f["objects"]) {
      std::snprintf(buf, sizeof buf, "%d,%d,%d,%d,%d,%d,%d,%d,%.6f\n", f["index"].get<int>() + 1,
                    o["id"].get<int>(), o["bbox"][0].get<int>() + 1, o["bbox"][1].get<int>() + 1,
                    o["bbox"][2].get<int>(), o["bbox"][3].get<int>(),
                    o["difficult"].get<int>() ? 0 : 1, o["category_id"].get<int>(),
                    o["visible_fraction"].get<double>());
      out += buf;
    }
  }
  return out;
}

std::string SeqInfo(const Json& rec, const Json& info) {
  const std::string seq = rec["sequence"];
  std::ostringstream s;
  s << "[Sequence]\nname=" << seq << "\nimDir=../../images/" << seq
    << "\nframeRate=" << Format("%g", rec["frame_rate_hz"].get<double>())
    << "\nseqLength=" << rec["frames"].size() << "\nimWidth=" << rec["camera"]["width"]
    << "\nimHeight=" << rec["camera"]["height"] << "\nimExt=."
    << info["image_format"].get<std::string>() << "\n";
  return s.str();
}

}  // namespace

void RemoveTempFiles(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> temps;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec) &&
        it->path().filename().string().find(".tmp-") != std::string::npos) {
      temps.push_back(it->path());
    }
  }
  for (const auto& p : temps) fs::remove(p, ec);
}

Status Finalize(const fs::path& dir, const Json& info) {
  RemoveTempFiles(dir);
  std::vector<Json> records;
  ManifestBuilder manifest(dir);
  for (const char* f : {"info.json", "spec.yaml"}) {
    if (Status st = manifest.AddExisting(f); !st.ok()) return st;
  }
  const int sequences = info["sequences"];
  for (int k = 0; k < sequences; ++k) {
    const std::string rel = "sequences/" + SequenceName(k) + ".json";
    StatusOr<Json> rec = ReadJson(dir / rel);
    if (!rec.ok()) return Status::Internal(rec.status().message());
    for (const Json& f : (*rec)["files"]) {
      manifest.Add(f["path"], f["size"].get<std::uintmax_t>(), f["sha256"]);
    }
    if (Status st = manifest.AddExisting(rel); !st.ok()) return st;
    records.push_back(std::move(rec.value()));
  }
  std::error_code ec;
  for (const char* sub : {"annotations", "yolo"}) fs::create_directories(dir / sub, ec);
  if (Status st = manifest.Write("annotations/coco.json", Coco(info, records).dump() + "\n");
      !st.ok()) {
    return st;
  }
  std::string classes, names;
  for (const Json& c : info["categories"]) {
    classes += c["name"].get<std::string>() + "\n";
    names +=
        "  " + std::to_string(c["id"].get<int>() - 1) + ": " + c["name"].get<std::string>() + "\n";
  }
  if (Status st = manifest.Write("yolo/classes.txt", classes); !st.ok()) return st;
  // Ultralytics' dataset file: image folders relative to the dataset root;
  // labels/ mirrors images/.
  const std::string data_yaml = "path: ..\ntrain: images\nval: images\nnames:\n" + names;
  if (Status st = manifest.Write("yolo/data.yaml", data_yaml); !st.ok()) return st;
  for (const Json& rec : records) {
    const std::string seq = rec["sequence"];
    fs::create_directories(dir / "mot" / seq / "gt", ec);
    if (Status st = manifest.Write("mot/" + seq + "/gt/gt.txt", MotGt(rec)); !st.ok()) return st;
    if (Status st = manifest.Write("mot/" + seq + "/seqinfo.ini", SeqInfo(rec, info)); !st.ok()) {
      return st;
    }
  }
  Json m = info;
  long frames = 0, labels = 0;
  for (const Json& rec : records) {
    frames += static_cast<long>(rec["frames"].size());
    for (const Json& f : rec["frames"]) labels += static_cast<long>(f["objects"].size());
  }
  m["frames"] = frames;
  m["labels"] = labels;
  m["files"] = manifest.Files();
  return WriteJson(dir / "dataset.json", m);
}

}  // namespace uavtb::workflows::datagen_internal

namespace uavtb::workflows {

StatusOr<VerifyResult> VerifyDataset(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  using datagen_internal::Json;
  StatusOr<Json> m = datagen_internal::ReadJson(dir / "dataset.json");
  if (!m.ok()) {
    return Status::Error(dir.string() + ": no readable dataset.json (" + m.status().message() +
                         ")");
  }
  VerifyResult r;
  std::set<std::string> listed = {"dataset.json"};
  if (!m->contains("files") || !(*m)["files"].is_array()) {
    return Status::Error((dir / "dataset.json").string() + ": key 'files' missing");
  }
  for (const Json& f : (*m)["files"]) {
    const std::string rel = f.value("path", "");
    listed.insert(rel);
    ++r.files;
    std::error_code ec;
    const fs::path p = dir / rel;
    if (!fs::is_regular_file(p, ec)) {
      r.problems.push_back(rel + ": missing");
      continue;
    }
    if (fs::file_size(p, ec) != f.value("size", std::uintmax_t{0})) {
      r.problems.push_back(rel + ": size differs from the manifest");
      continue;
    }
    StatusOr<std::string> h = Sha256File(p);
    if (!h.ok() || h.value() != f.value("sha256", "")) {
      r.problems.push_back(rel + ": checksum differs from the manifest");
    }
  }
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string rel = fs::relative(it->path(), dir, ec).generic_string();
    if (!listed.count(rel)) r.problems.push_back(rel + ": not in the manifest");
  }
  std::sort(r.problems.begin(), r.problems.end());
  return r;
}

}  // namespace uavtb::workflows
