#include "uavtb/render/inject/lens_distortion.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <utility>

namespace uavtb::render {
namespace {

constexpr double kAssumedFovyDeg = 60;  // for frames whose camera model does not fit the image
// Map entry of output pixels that see nothing: far enough outside the input
// that all four bilinear neighbours are border (0).
constexpr float kOutside = -2;

// The frame's camera model when it describes the frame's image, else the
// assumed pinhole (an image from disk, or one resized after rendering).
CameraModel ModelOf(const Frame& frame) {
  const CameraModel& model = frame.camera_model;
  if (model.width() == frame.image.cols && model.height() == frame.image.rows) return model;
  return CameraModel::FromFovy(kAssumedFovyDeg, frame.image.cols, frame.image.rows);
}

// What the warp maps depend on besides the injector's own coefficients.
struct MapKey {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Distortion source;
  bool operator==(const MapKey&) const = default;
};

MapKey KeyOf(const CameraModel& m) {
  return {m.width(), m.height(), m.fx(), m.fy(), m.cx(), m.cy(), m.distortion()};
}

// For every output pixel of `target`, where the `source` image shows the
// direction that pixel sees (kOutside where it sees beyond the image).
void DistortionMaps(const CameraModel& source, const CameraModel& target, cv::Mat& map_x,
                    cv::Mat& map_y) {
  const int w = source.width(), h = source.height();
  map_x.create(h, w, CV_32F);
  map_y.create(h, w, CV_32F);
  for (int r = 0; r < h; ++r) {
    float* mx = map_x.ptr<float>(r);
    float* my = map_y.ptr<float>(r);
    for (int c = 0; c < w; ++c) {
      const Vec2 xy = target.Undistort(
          Vec2((c - target.cx()) / target.fx(), (r - target.cy()) / target.fy()));
      const std::optional<Vec2> uv = source.Project(Vec3(xy.x(), xy.y(), 1));
      if (!uv || !source.InImage(*uv)) {
        mx[c] = my[c] = kOutside;
        continue;
      }
      // Between the outer pixel centres and edges: the edge pixel (replicate).
      mx[c] = static_cast<float>(std::clamp(uv->x(), 0.0, w - 1.0));
      my[c] = static_cast<float>(std::clamp(uv->y(), 0.0, h - 1.0));
    }
  }
}

class LensDistortion final : public Injector {
 public:
  explicit LensDistortion(const LensDistortionOptions& o) : options_(o) {}
  const std::string& name() const override { return name_; }
  void Apply(Frame& frame, InjectContext& ctx) override {
    if (frame.image.empty()) return;
    CV_Assert(frame.image.depth() == CV_8U);
    const CameraModel source = ModelOf(frame);
    CameraModel target = source;
    target.SetDistortion(options_.distortion());
    if (map1_.empty() || !(KeyOf(source) == key_)) {
      if (const Status valid = options_.ValidateFor(source); !valid.ok()) {
        if (ctx.status != nullptr && ctx.status->ok()) *ctx.status = valid;
        return;
      }
      BuildMaps(source, target);
      key_ = KeyOf(source);
    }
    cv::Mat distorted;  // a new image: other copies of the frame keep the input
    cv::remap(frame.image, distorted, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
    frame.image = distorted;
    frame.camera_model = target;
    Append(ctx);
  }

 private:
  // For every output pixel, where the input image shows the direction that
  // pixel sees through the target lens.
  void BuildMaps(const CameraModel& source, const CameraModel& target) {
    cv::Mat map_x, map_y;
    DistortionMaps(source, target, map_x, map_y);
    // Fixed point (1/32 px, what remap uses internally for bilinear anyway).
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
  }

  void Append(InjectContext& ctx) const {
    if (ctx.record == nullptr) return;
    ctx.record->push_back(
        {name_,
         {{"k1", options_.k1}, {"k2", options_.k2}, {"p1", options_.p1}, {"p2", options_.p2}}});
  }

  const std::string name_ = "lens_distortion";
  LensDistortionOptions options_;
  MapKey key_;           // what map1_, map2_ were built for
  cv::Mat map1_, map2_;  // cv::convertMaps output: CV_16SC2 and CV_16UC1
};

}  // namespace

GroundTruth DistortGroundTruth(const GroundTruth& truth, const CameraModel& pinhole,
                               const CameraModel& lensed) {
  GroundTruth out = truth;
  // New buffers: the copy shares the input's pixels, which remap would
  // overwrite while reading them.
  out.depth_m = cv::Mat();
  out.object_id = cv::Mat();
  const cv::Mat& ids = truth.object_id.empty() ? truth.depth_m : truth.object_id;
  if (ids.empty() || ids.cols != pinhole.width() || ids.rows != pinhole.height()) return truth;
  cv::Mat map_x, map_y;
  DistortionMaps(pinhole, lensed, map_x, map_y);
  // Nearest neighbour: ids are labels, not values to blend.
  if (!truth.depth_m.empty()) {
    cv::remap(truth.depth_m, out.depth_m, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
  }
  if (truth.object_id.empty()) return out;
  cv::remap(truth.object_id, out.object_id, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
            cv::Scalar::all(0));
  for (ObjectLabel& label : out.labels) {
    if (!label.in_view) continue;
    const cv::Mat mine = out.object_id == label.label_id;
    const int px = cv::countNonZero(mine);
    if (label.visible_px > 0 && label.unoccluded_px > 0) {
      label.unoccluded_px = static_cast<int>(
          std::lround(label.unoccluded_px * static_cast<double>(px) / label.visible_px));
    }
    label.visible_px = px;
    label.in_view = px > 0;
    label.box = px > 0 ? cv::boundingRect(mine) : cv::Rect();
  }
  return out;
}

Status LensDistortionOptions::Validate() const {
  const std::pair<const char*, double> coefficients[] = {
      {"k1", k1}, {"k2", k2}, {"p1", p1}, {"p2", p2}};
  for (const auto& [key, value] : coefficients) {
    if (!std::isfinite(value)) {
      return Status::Error(std::string("lens_distortion: ") + key + " must be finite, got " +
                           FormatNumber(value));
    }
  }
  return Status::Ok();
}

Status LensDistortionOptions::ValidateFor(const CameraModel& camera) const {
  if (const Status finite = Validate(); !finite.ok()) return finite;
  if (camera.width() <= 0 || camera.height() <= 0) return Status::Ok();  // no image to cover
  const double fold = distortion().FoldRadius();
  if (std::isinf(fold)) return Status::Ok();
  // Distorted normalised radius of the farthest corner pixel, and the largest
  // distorted radius the increasing part of the radial map reaches.
  double corner = 0;
  for (const double u : {0.0, camera.width() - 1.0}) {
    for (const double v : {0.0, camera.height() - 1.0}) {
      corner = std::max(
          corner, std::hypot((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy()));
    }
  }
  const double fold2 = fold * fold;
  const double fold_distorted = fold * (1 + k1 * fold2 + k2 * fold2 * fold2);
  if (corner < fold_distorted) return Status::Ok();
  return Status::Error(
      "lens_distortion: k1, k2 must keep the radial distortion increasing out to the corner of "
      "the " +
      std::to_string(camera.width()) + "x" + std::to_string(camera.height()) +
      " image (distorted normalised radius " + FormatNumber(corner) + "), got k1 " +
      FormatNumber(k1) + ", k2 " + FormatNumber(k2) + ", which fold over at " +
      FormatNumber(fold_distorted));
}

std::unique_ptr<Injector> CreateLensDistortion(const LensDistortionOptions& options) {
  return std::make_unique<LensDistortion>(options);
}

}  // namespace uavtb::render
