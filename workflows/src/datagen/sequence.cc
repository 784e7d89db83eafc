// One datagen sequence (docs/datagen.md): the scenario with this sequence's
// draws applied, flown closed loop, and every captured frame written with
// its labels; the sequence record last.
#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datagen_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/core/frames.h"
#include "uavtb/core/sha256.h"
#include "uavtb/render/inject/lens_distortion.h"
#include "uavtb/scenarios/output/injection_records.h"
#include "uavtb/scenarios/output/png.h"
#include "uavtb/scenarios/runner.h"

namespace uavtb::workflows::datagen_internal {
namespace {

namespace fs = std::filesystem;

std::string FrameName(int i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", i);
  return buf;
}

Vec3 YawPitchRollDeg(const Quat& q_cam_obj) {
  Mat3 flu_from_cv;
  flu_from_cv << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Mat3 R = flu_from_cv * q_cam_obj.toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  return Vec3(RadToDeg(yaw), RadToDeg(pitch), RadToDeg(roll));
}

// COCO run-length encoding (uncompressed): counts of alternating 0 / 1 runs
// over the mask in column-major order, starting with zeros.
Json Rle(const cv::Mat& mask) {
  Json counts = Json::array();
  std::uint8_t current = 0;
  long run = 0;
  for (int x = 0; x < mask.cols; ++x) {
    for (int y = 0; y < mask.rows; ++y) {
      const std::uint8_t v = mask.at<std::uint8_t>(y, x) ? 1 : 0;
      if (v != current) {
        counts.push_back(run);
        run = 0;
        current = v;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return {{"size", {mask.rows, mask.cols}}, {"counts", counts}};
}

// Outer contours as COCO polygons [x1, y1, x2, y2, ...] (at least 3 points).
Json Polygons(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  Json out = Json::array();
  for (const auto& c : contours) {
    if (c.size() < 3) continue;
    Json poly = Json::array();
    for (const auto& p : c) poly.insert(poly.end(), {p.x, p.y});
    out.push_back(poly);
  }
  return out;
}

class SequenceWriter {
 public:
  SequenceWriter(const DatagenSpec& spec, const Json& info, int k, const fs::path& dir,
                 std::string drawn_airframe)
      : spec_(spec),
        info_(info),
        seq_(SequenceName(k)),
        dir_(dir),
        drawn_airframe_(std::move(drawn_airframe)) {}

  Status Write(const std::string& rel, const std::string& bytes) {
    if (Status st = WriteFileAtomic(dir_ / rel, bytes); !st.ok())
      return Status::Internal(st.message());
    files_.push_back({{"path", rel}, {"size", bytes.size()}, {"sha256", Sha256Hex(bytes)}});
    return Status::Ok();
  }

  // PNG through EncodePng (fixed row filter: `sub_filter` for images and
  // depth, none for masks); JPEG through OpenCV at the spec's quality.
  Status WriteImage(const std::string& rel, const cv::Mat& image, bool sub_filter = true) {
    if (fs::path(rel).extension() == ".png") {
      StatusOr<std::string> png = scenarios::EncodePng(image, sub_filter);
      if (!png.ok()) return png.status();
      return Write(rel, png.value());
    }
    std::vector<unsigned char> buf;
    if (!cv::imencode(".jpg", image, buf, {cv::IMWRITE_JPEG_QUALITY, spec_.jpeg_quality})) {
      return Status::Internal("cannot encode " + rel);
    }
    return Write(rel, std::string(buf.begin(), buf.end()));
  }

  Status AddFrame(const CapturedFrame& f) {
    const int i = frames_;
    const std::string stem = seq_ + "/" + FrameName(i);
    const render::Frame& frame = *f.frame;
    // Labels describe the image as written: after a lens_distortion injector
    // (the frame's model then has its coefficients), through the same lens.
    render::GroundTruth lensed;
    if (!frame.camera_model.distortion().IsZero()) {
      render::CameraModel pinhole = frame.camera_model;
      pinhole.SetDistortion({});
      lensed = render::DistortGroundTruth(*f.truth, pinhole, frame.camera_model);
    }
    const render::GroundTruth& truth = frame.camera_model.distortion().IsZero() ? *f.truth : lensed;
    Json rec;
    rec["index"] = i;
    rec["t_us"] = f.t;
    const std::string image = "images/" + stem + "." + spec_.image_format;
    rec["image"] = image;
    if (Status st = WriteImage(image, frame.image); !st.ok()) return st;
    if (spec_.depth && !truth.depth_m.empty()) {
      // Millimetres; 0 = no return within 65.535 m (sky, far ground).
      cv::Mat mm(truth.depth_m.size(), CV_16UC1);
      truth.depth_m.forEach<float>([&](float d, const int* p) {
        const double v = std::round(static_cast<double>(d) * 1000.0);
        mm.at<std::uint16_t>(p[0], p[1]) =
            (std::isfinite(v) && v > 0 && v <= 65535) ? static_cast<std::uint16_t>(v) : 0;
      });
      rec["depth"] = "depth/" + stem + ".png";
      if (Status st = WriteImage(rec["depth"], mm); !st.ok()) {
        return st;
      }
    }
    if (spec_.masks && !truth.object_id.empty()) {
      rec["mask"] = "masks/" + stem + ".png";
      if (Status st = WriteImage(rec["mask"], truth.object_id, /*sub_filter=*/false); !st.ok()) {
        return st;
      }
    }
    rec["objects"] = Objects(frame, truth);
    rec["injections"] = scenarios::InjectionRecordsJson(*f.injections);
    if (Status st = WriteYolo(stem, rec["objects"], frame); !st.ok()) return st;
    const std::string pose = "pose/" + stem + ".json";
    if (Status st = Write(pose, PoseJson(rec, frame).dump(2) + "\n"); !st.ok()) return st;
    frames_json_.push_back(std::move(rec));
    ++frames_;
    return Status::Ok();
  }

  int frames() const { return frames_; }
  const std::string& sequence() const { return seq_; }

  Status Finish(const Json& drawn, const render::CameraModel& model) {
    Json rec;
    rec["dataset"] = info_["spec_sha256"];
    rec["seed"] = info_["seed"];
    rec["sequence"] = seq_;
    rec["index"] = std::stoi(seq_.substr(4));
    rec["drawn"] = drawn;
    rec["camera"] = CameraJson(model);
    rec["frame_rate_hz"] = spec_.frame_rate_hz;
    rec["frames"] = frames_json_;
    rec["files"] = files_;
    return WriteJson(dir_ / "sequences" / (seq_ + ".json"), rec);
  }

 private:
  static Json CameraJson(const render::CameraModel& m) {
    return {{"width", m.width()},  {"height", m.height()}, {"fx", Round(m.fx())},
            {"fy", Round(m.fy())}, {"cx", Round(m.cx())},  {"cy", Round(m.cy())}};
  }

  int CategoryId(const std::string& category) const {
    const Json& cats = info_["categories"];
    for (size_t i = 0; i < cats.size(); ++i) {
      if (cats[i]["name"] == category) return cats[i]["id"];
    }
    return 0;
  }

  Json Objects(const render::Frame& frame, const render::GroundTruth& truth) const {
    Json out = Json::array();
    const LabelFilter& f = spec_.filter;
    for (const auto& l : truth.labels) {
      if (!l.in_view || l.visible_px <= 0) continue;
      const int side = std::min(l.box.width, l.box.height);
      const double vis = l.unoccluded_px > 0 ? l.visible_fraction : 1.0;
      if (vis < f.min_visible_fraction || side < f.min_box_px) continue;
      Json o;
      o["id"] = l.label_id;
      o["name"] = l.name;
      std::string category = info_["object_categories"].value(l.name, "");
      if (l.name == spec_.randomize.airframe_vehicle) category = drawn_airframe_;
      o["category_id"] = CategoryId(category);
      o["bbox"] = {l.box.x, l.box.y, l.box.width, l.box.height};
      o["area"] = l.visible_px;
      o["visible_fraction"] = Round(vis);
      o["occlusion"] = Round(1.0 - vis);
      o["difficult"] = (vis < f.difficult_visible_fraction || side < f.difficult_box_px) ? 1 : 0;
      o["range_m"] = Round(l.range_m);
      o["p_cam_m"] = Vec(l.p_cam_obj);
      o["q_cam_wxyz"] = {Round(l.q_cam_obj.w()), Round(l.q_cam_obj.x()), Round(l.q_cam_obj.y()),
                         Round(l.q_cam_obj.z())};
      o["ypr_deg"] = Vec(YawPitchRollDeg(l.q_cam_obj));
      o["azimuth_deg"] = Round(RadToDeg(l.azimuth_rad));
      o["elevation_deg"] = Round(RadToDeg(l.elevation_rad));
      cv::Mat mask = truth.object_id == l.label_id;
      o["segmentation"] = spec_.segmentation == "rle" ? Rle(mask) : Polygons(mask);
      out.push_back(std::move(o));
    }
    (void)frame;
    return out;
  }

  Status WriteYolo(const std::string& stem, const Json& objects, const render::Frame& frame) {
    std::string txt;
    char buf[128];
    const double w = frame.image.cols, h = frame.image.rows;
    for (const auto& o : objects) {
      const double bx = o["bbox"][0], by = o["bbox"][1], bw = o["bbox"][2], bh = o["bbox"][3];
      std::snprintf(buf, sizeof buf, "%d %.6f %.6f %.6f %.6f\n", o["category_id"].get<int>() - 1,
                    (bx + bw / 2) / w, (by + bh / 2) / h, bw / w, bh / h);
      txt += buf;
    }
    return Write("labels/" + stem + ".txt", txt);
  }

  Json PoseJson(const Json& rec, const render::Frame& frame) const {
    Json p;
    p["sequence"] = seq_;
    p["frame"] = rec["index"];
    p["t_us"] = rec["t_us"];
    p["camera"] = CameraJson(frame.camera_model);
    Json objects = Json::array();
    for (const auto& o : rec["objects"]) {
      objects.push_back({{"id", o["id"]},
                         {"name", o["name"]},
                         {"category_id", o["category_id"]},
                         {"range_m", o["range_m"]},
                         {"p_cam_m", o["p_cam_m"]},
                         {"q_cam_wxyz", o["q_cam_wxyz"]},
                         {"ypr_deg", o["ypr_deg"]},
                         {"azimuth_deg", o["azimuth_deg"]},
                         {"elevation_deg", o["elevation_deg"]}});
    }
    p["objects"] = objects;
    return p;
  }

  const DatagenSpec& spec_;
  const Json& info_;
  std::string seq_;
  fs::path dir_;
  std::string drawn_airframe_;  // the category of the airframe vehicle this sequence
  int frames_ = 0;
  Json frames_json_ = Json::array();
  Json files_ = Json::array();
};

}  // namespace

std::string SequenceName(int k) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "seq_%04d", k);
  return buf;
}

Status RenderSequence(const DatagenSpec& spec, const Json& info, int k, const fs::path& dir,
                      const std::function<void()>& on_frame, std::vector<StageTiming>* timings) {
  Json drawn;
  StatusOr<Scenario> s = SequenceScenario(spec, info["seed"].get<std::uint64_t>(), k, drawn);
  if (!s.ok()) return s.status();
  SequenceWriter writer(spec, info, k, dir, drawn.value("airframe", ""));
  std::error_code ec;
  for (const char* sub : {"images", "depth", "masks", "labels", "pose"}) {
    fs::create_directories(dir / sub / writer.sequence(), ec);
  }
  fs::create_directories(dir / "sequences", ec);
  RunOptions opt;
  opt.write_outputs = false;
  opt.capture_camera = spec.camera;
  const Tick first = FromSeconds(spec.warmup_s);
  render::CameraModel model;
  double write_ms = 0;
  opt.on_frame = [&](const CapturedFrame& f, bool& stop) -> Status {
    if (f.t < first || !f.frame->valid) return Status::Ok();
    model = f.frame->camera_model;
    const auto start = std::chrono::steady_clock::now();
    const Status st = writer.AddFrame(f);
    write_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!st.ok()) return st;
    if (on_frame) on_frame();
    stop = writer.frames() >= spec.frames_per_sequence;
    return Status::Ok();
  };
  StatusOr<RunResult> run = RunScenario(s.value(), opt);
  if (!run.ok()) return run.status();
  if (timings) {
    std::vector<StageTiming> stages = run->timings;
    stages.push_back({"write", write_ms, 0, 0, writer.frames()});
    for (const StageTiming& t : stages) {
      auto it = std::find_if(timings->begin(), timings->end(),
                             [&](const StageTiming& x) { return x.stage == t.stage; });
      if (it == timings->end()) it = timings->insert(timings->end(), {t.stage, 0, 0, 0, 0});
      it->total_ms += t.total_ms;
      it->calls += t.calls;
    }
  }
  if (writer.frames() < spec.frames_per_sequence) {
    return Status::Internal(writer.sequence() + ": only " + std::to_string(writer.frames()) +
                            " of " + std::to_string(spec.frames_per_sequence) +
                            " frames were delivered (frames dropped by an injector?)");
  }
  return writer.Finish(drawn, model);
}

bool SequenceComplete(const fs::path& dir, const Json& info, int k) {
  const fs::path rec_path = dir / "sequences" / (SequenceName(k) + ".json");
  std::error_code ec;
  if (!fs::is_regular_file(rec_path, ec)) return false;
  StatusOr<Json> rec = ReadJson(rec_path);
  if (!rec.ok() || rec->value("dataset", "") != info["spec_sha256"] ||
      rec->value("seed", std::uint64_t{0}) != info["seed"].get<std::uint64_t>()) {
    return false;
  }
  for (const auto& f : (*rec)["files"]) {
    const fs::path p = dir / f["path"].get<std::string>();
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) != f["size"].get<std::uintmax_t>()) {
      return false;
    }
  }
  return true;
}

}  // namespace uavtb::workflows::datagen_internal
