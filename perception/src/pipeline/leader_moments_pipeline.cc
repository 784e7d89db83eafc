// The leader_moments pipeline (see the header for the stages and for what
// segments the leader): the frame's path, tracking, the measurement and the
// factory. Searching is in leader_moments_pipeline_search.cc.
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

#include "uavtb/perception/pipeline/leader_moments_internal.h"

namespace uavtb::perception {
namespace internal {
namespace {

// perception/'s kernels and OpenCV's.
class FloatKernels final : public LeaderKernels {
 public:
  const char* name() const override { return "float"; }
  std::unique_ptr<BackgroundSubtractor> Subtractor(const LeaderMomentsOptions& o) const override {
    switch (o.bgsub) {
      case BgsubMethod::kFrameDifference:
        return CreateFrameDifference(o.frame_difference);
      case BgsubMethod::kMixtureOfGaussians:
        return CreateMixtureOfGaussians(o.mixture);
      case BgsubMethod::kApproxMedian:
        break;
    }
    return CreateApproxMedian(o.approx_median);
  }
  std::vector<LeaderSilhouette> Blobs(const cv::Mat& window_grey, const cv::Mat& window_background,
                                      cv::Point origin, const LeaderBlobOptions& o) const override {
    return ExtractBlobs(window_grey, window_background, origin, o);
  }
  std::vector<std::pair<int, cv::Rect>> Components(const cv::Mat& mask) const override {
    return ComponentBoxes(mask);
  }
  cv::Mat Prefilter(const cv::Mat& grey, double sigma, const NoiseAdaptOptions& adapt,
                    double* residual_ratio) const override {
    cv::Mat out;
    cv::GaussianBlur(grey, out, cv::Size(), adapt.SmoothingPx(sigma));
    *residual_ratio = adapt.ResidualSigma(sigma) / sigma;
    return out;
  }
  StatusOr<std::unique_ptr<MeanShiftTracker>> MeanShift(
      const MeanShiftTrackerOptions& o) const override {
    return CreateMeanShiftTracker(o);
  }
};

}  // namespace

StageClock::StageClock(std::array<double, kLeaderStageCount>& ms)
    : ms_(ms), t_(std::chrono::steady_clock::now()) {
  ms_.fill(0);
}

void StageClock::Lap(LeaderStage stage) {
  const auto now = std::chrono::steady_clock::now();
  ms_[static_cast<int>(stage)] += std::chrono::duration<double, std::milli>(now - t_).count();
  t_ = now;
}

Vec2 Centre(const cv::Rect2d& r) { return Vec2(r.x + 0.5 * r.width, r.y + 0.5 * r.height); }

cv::Rect2d BoxAt(const Vec2& centre, cv::Size size) {
  return {centre.x() - 0.5 * size.width, centre.y() - 0.5 * size.height,
          static_cast<double>(size.width), static_cast<double>(size.height)};
}

std::optional<Blob> Nearest(std::vector<Blob>& blobs, const Vec2& to) {
  std::optional<Blob> best;
  for (Blob& b : blobs) {
    if (!best || (b.centroid_px - to).norm() < (best->centroid_px - to).norm()) best = b;
  }
  return best;
}

int MedianWidth(double span_px) {
  return std::clamp(static_cast<int>(std::lround(2.0 * span_px)) | 1, 9, 241);
}

MomentsPipeline::MomentsPipeline(const LeaderMomentsOptions& o, const LeaderMomentsResources& r)
    : opt_(o),
      res_(r),
      kernels_(r.kernels ? r.kernels : FloatLeaderKernels()),
      blob_opt_{o.threshold, o.close_kernel_px, o.min_area_px, o.merge_gap_px},
      stabilizer_(CreateStabilizer(o.stabilizer)),
      subtractor_(kernels_->Subtractor(o)),
      tracker_(o.tracker) {
  if (o.use_mean_shift) mean_shift_ = std::move(kernels_->MeanShift(o.mean_shift)).value();
}

LeaderEstimate MomentsPipeline::Process(const PipelineInput& input) {
  const render::Frame& frame = *input.frames.front();
  const VehicleState& ego = input.navigation;
  expected_ = input.expected_target_world;
  StageClock clock(stage_ms_);
  detections_.clear();
  pose_ = {};
  work_ = {};
  const cv::Mat& image = frame.image;
  work_.frame = image.size();
  if (frame.valid && (image.type() == CV_8UC3 || image.type() == CV_8UC1)) {
    cv::Mat grey = image;
    if (image.type() == CV_8UC3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    clock.Lap(LeaderStage::kGrey);
    grey = AdaptToNoise(grey);
    clock.Lap(LeaderStage::kNoise);
    const EgoMotion motion = stabilizer_->Update(grey);
    const cv::Matx33d* H = motion.valid ? &motion.H_curr_prev : nullptr;
    clock.Lap(LeaderStage::kStabilize);
    grey = CompensateGain(grey, H);
    clock.Lap(LeaderStage::kBgsub);
    const bool was_tracking = tracking_;
    const std::optional<Blob> blob =
        was_tracking ? Track(frame, grey, H, clock) : Search(frame, grey, H, ego, clock);
    if (blob) {
      Measure(*blob, frame.camera_model, clock);
      NoteWork(*blob);
    }
    if (blob && was_tracking) {
      Keep(*blob);
      if (mean_shift_active_ && BoxChanged(*blob)) StartMeanShift(frame.image, *blob);
      clock.Lap(LeaderStage::kTrack);
    }
  }
  // A dropped frame has no blob: the filter predicts, coasts, and loses.
  LeaderEstimate estimate = tracker_.Update(detections_, frame.camera_model, ego, frame.stamp);
  clock.Lap(LeaderStage::kFilter);
  return estimate;
}

// Global light changes (a cloud over the sun, an automatic-exposure step)
// multiply the whole frame by one gain, which a background model that
// follows the light a grey level per frame (approximate median) or by a
// learning rate cannot keep up with: the whole view turns foreground. The
// gain against the model is the median ratio frame / model over a grid of
// pixels well exposed in both (H carries the model's pixels into this
// frame; the leader covers too few of them to move the median), and the
// frame is divided by it, so the model and the threshold see the light they
// learnt; pixels the camera clipped take the model's value. The host's step: the DM642 kernels (the paper's board) keep the
// frame as it comes.
cv::Mat MomentsPipeline::CompensateGain(const cv::Mat& grey, const cv::Matx33d* H) {
  gain_ = 1.0;
  if (!opt_.compensate_gain || res_.kernels) return grey;
  const cv::Mat model = subtractor_->BackgroundImage();
  if (model.empty() || model.size() != grey.size() || model.type() != CV_8UC1) return grey;
  constexpr int kStep = 8, kLow = 16, kHigh = 240;
  constexpr size_t kMinSamples = 200;
  constexpr double kDeadband = 0.004;
  const cv::Matx33d to_model = H != nullptr ? H->inv() : cv::Matx33d::eye();
  std::vector<float> ratios;
  ratios.reserve(static_cast<size_t>(grey.rows / kStep + 1) * (grey.cols / kStep + 1));
  for (int y = kStep / 2; y < grey.rows; y += kStep) {
    const uchar* g = grey.ptr<uchar>(y);
    for (int x = kStep / 2; x < grey.cols; x += kStep) {
      if (g[x] < kLow || g[x] > kHigh) continue;
      const cv::Vec3d p = to_model * cv::Vec3d(x, y, 1.0);
      if (!(std::abs(p[2]) > 1e-9)) continue;
      const int xm = static_cast<int>(std::lround(p[0] / p[2]));
      const int ym = static_cast<int>(std::lround(p[1] / p[2]));
      if (xm < 0 || ym < 0 || xm >= model.cols || ym >= model.rows) continue;
      const uchar b = model.at<uchar>(ym, xm);
      if (b < kLow || b > kHigh) continue;
      ratios.push_back(static_cast<float>(g[x]) / b);
    }
  }
  if (ratios.size() < kMinSamples) return grey;
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double gain = ratios[ratios.size() / 2];
  if (std::abs(gain - 1.0) < kDeadband) return grey;
  gain_ = gain;
  cv::Mat out;
  grey.convertTo(out, CV_8U, 1.0 / gain);
  // A clipped pixel (the sky blown out at 255, shadows crushed to 0) says
  // nothing about the scene's value there: it takes the model's own.
  const cv::Mat clipped = (grey >= 254) | (grey <= 1);
  if (cv::countNonZero(clipped) > 0) {
    cv::Mat registered = model;
    if (H != nullptr) {
      cv::warpPerspective(model, registered, cv::Mat(*H), model.size(), cv::INTER_LINEAR,
                          cv::BORDER_REPLICATE);
    }
    registered.copyTo(out, clipped);
  }
  return out;
}

// The noise front end: the grey frame's noise followed over frames; above
// the floor, the frame smoothed and the silhouette's threshold raised to
// threshold_k deviations of the noise left (never below the paper's T).
cv::Mat MomentsPipeline::AdaptToNoise(const cv::Mat& grey) {
  if (!opt_.adapt.enabled) return grey;
  const double sigma = noise_.Update(EstimateNoiseSigma(grey, kFrontEndNoiseRowStep));
  blob_opt_.threshold = opt_.threshold;
  if (!(opt_.adapt.SmoothingPx(sigma) > 0)) return grey;
  double ratio = 1.0;
  cv::Mat smoothed = kernels_->Prefilter(grey, sigma, opt_.adapt, &ratio);
  blob_opt_.threshold = std::max(
      opt_.threshold, static_cast<int>(std::ceil(opt_.adapt.threshold_k * ratio * sigma)));
  blob_opt_.threshold = std::min(blob_opt_.threshold, 254);
  return smoothed;
}

// Tracking: predict the window, cut the silhouette against the model's
// background, and let the subtractor learn the frame without the leader.
std::optional<Blob> MomentsPipeline::Track(const render::Frame& frame, const cv::Mat& grey,
                                           const cv::Matx33d* H, StageClock& clock) {
  // A leader in formation moves with the stabilised background, so H
  // carries the last centroid into this frame; mean shift's box, where it
  // differs, widens the window to hold both.
  Vec2 centre = last_centroid_;
  if (H != nullptr) {
    const cv::Vec3d p = *H * cv::Vec3d(centre.x(), centre.y(), 1.0);
    if (std::abs(p[2]) > 1e-9) centre = Vec2(p[0] / p[2], p[1] / p[2]);
  }
  cv::Rect window =
      GrowWindow(BoxAt(centre, last_size_), opt_.window_growth, opt_.window_pad_px, grey.size());
  if (mean_shift_active_) {
    const MeanShiftResult r = mean_shift_->Update(frame.image);
    work_.mean_shift_box = r.box;
    work_.mean_shift_iterations = r.iterations;
    clock.Lap(LeaderStage::kTrack);
    if (r.redetect_needed()) {
      subtractor_->Apply(grey, H);  // keep the model registered to this frame
      Lose();
      return std::nullopt;  // re-detection starts with the next frame
    }
    window |= GrowWindow(BoxAt(Centre(cv::Rect2d(r.box)), last_size_), opt_.window_growth,
                         opt_.window_pad_px, grey.size());
  }
  if (window.empty()) {
    subtractor_->Apply(grey, H);
    Lose();
    return std::nullopt;
  }
  // Without ego motion (a fast turn of the camera, a textureless view) the
  // model is not registered to this frame: the window's row median stands
  // in for it, and the model restarts from this frame.
  const cv::Mat window_background =
      H != nullptr ? WarpWindow(subtractor_->BackgroundImage(), H, window)
                   : RowMedianPatch(grey, window, MedianWidth(last_size_.width));
  clock.Lap(LeaderStage::kBgsub);
  std::vector<Blob> blobs =
      kernels_->Blobs(grey(window), window_background, window.tl(), blob_opt_);
  std::optional<Blob> blob = Nearest(blobs, centre);
  if (blob && !LooksLikeLast(*blob)) blob.reset();
  clock.Lap(LeaderStage::kBlob);
  // The subtractor learns the frame with the leader's footprint (this
  // frame's blob, or the predicted box when there is none) painted over
  // with its own background: the rest of the window keeps learning.
  cv::Mat feed = grey.clone();
  if (blob) {
    PaintFootprint(feed, window_background, window, *blob, kFootprintGrowPx);
  } else {
    const cv::Rect predicted = cv::Rect(BoxAt(centre, last_size_)) & window;
    if (!predicted.empty()) window_background(predicted - window.tl()).copyTo(feed(predicted));
  }
  if (H == nullptr) subtractor_->Reset();
  subtractor_->Apply(feed, H);
  clock.Lap(LeaderStage::kBgsub);

  if (blob && ++since_identify_ >= opt_.identify_every_n_frames) {
    since_identify_ = 0;
    if (!IsLeader(*blob)) blob.reset();
    clock.Lap(LeaderStage::kIdentify);
  }
  if (!blob) {
    last_centroid_ = centre;
    Miss();
  }
  return blob;
}

// Between frames a leader's silhouette changes little: a blob more than
// kSizeChange wider or narrower, or kSizeChange^2 larger or smaller in area,
// than the last one is something else (or the leader merged with it).
bool MomentsPipeline::LooksLikeLast(const Blob& blob) const {
  constexpr double kSizeChange = 1.6;
  const double w = blob.box.width, w0 = last_size_.width;
  return w <= kSizeChange * w0 && w0 <= kSizeChange * w &&
         blob.area_px <= kSizeChange * kSizeChange * last_area_ &&
         last_area_ <= kSizeChange * kSizeChange * blob.area_px;
}

// Range from the area against the nearest entry's, bearing from the
// centroid; the detection's width is the one the filter's span-and-width
// model turns into that range. Without a table the blob's own width gives
// the range; when the nearest entry is farther than max_pose_distance, the
// width too (range_from_width), or no range: a zero-width detection, which
// the filter takes as a bearing.
void MomentsPipeline::Measure(const Blob& blob, const render::CameraModel& camera,
                              StageClock& clock) {
  double width_px = blob.box.width;
  if (res_.pose_table) {
    const PoseEstimate p = res_.pose_table->Lookup(blob.mask, opt_.leader_object);
    if (p.found && p.distance <= opt_.max_pose_distance) {
      const PoseEntry& entry = res_.pose_table->entries()[p.entry];
      const double fx_ratio = opt_.table_fx_px > 0 ? camera.fx() / opt_.table_fx_px : 1.0;
      const double range = res_.pose_table->options().reference_range_m *
                           std::sqrt(entry.m00 / blob.area_px) * fx_ratio;
      pose_ = {true, p.angles, p.in_plane_rad, range, p.distance};
      width_px = camera.fx() * opt_.tracker.leader_span_m / range;
    } else if (!opt_.range_from_width) {
      width_px = 0;
    }
    clock.Lap(LeaderStage::kPose);
  }
  Detection d;
  d.centroid_px = blob.centroid_px;
  d.area_px = blob.area_px;
  d.box = cv::Rect2d(blob.centroid_px.x() - 0.5 * width_px,
                     blob.centroid_px.y() - 0.5 * blob.box.height, width_px, blob.box.height);
  d.score = 1.0;
  detections_.push_back(d);
  missed_ = 0;
}

void MomentsPipeline::NoteWork(const Blob& blob) {
  work_.blob = true;
  work_.blob_box = blob.box;
  work_.blob_pixels = cv::countNonZero(blob.mask);
  work_.blob_runs = 0;
  for (int y = 0; y < blob.mask.rows; ++y) {
    const uchar* m = blob.mask.ptr<uchar>(y);
    for (int x = 0; x < blob.mask.cols; ++x) work_.blob_runs += m[x] && (x == 0 || !m[x - 1]);
  }
}

void MomentsPipeline::Keep(const Blob& blob) {
  last_centroid_ = blob.centroid_px;
  last_size_ = blob.box.size();
  last_area_ = blob.area_px;
}

bool MomentsPipeline::BoxChanged(const Blob& blob) const {
  const double a = blob.box.area(), b = mean_shift_box_.area();
  return b <= 0 || a > 1.3 * b || b > 1.3 * a ||
         (Centre(cv::Rect2d(mean_shift_box_)) - blob.centroid_px).norm() >
             0.5 * std::max(mean_shift_box_.width, mean_shift_box_.height);
}

// The hue (or grey) model of the blob's own pixels: the rest of its box
// (sky around a thin airframe, mostly) is painted unsaturated grey, which
// colour histograms leave out, so that mean shift follows the leader's
// colours and not its background's. A grey frame (infrared) keeps every
// pixel. A leader with no usable hue is tracked through H alone.
void MomentsPipeline::StartMeanShift(const cv::Mat& image, const Blob& blob) {
  mean_shift_box_ = blob.box;
  cv::Mat model_image = image;
  if (image.type() == CV_8UC3) {
    model_image = cv::Mat(image.size(), image.type(), cv::Scalar::all(128));
    cv::Mat mask;
    cv::dilate(blob.mask, mask, cv::Mat());
    image(blob.box).copyTo(model_image(blob.box), mask);
  }
  mean_shift_active_ = mean_shift_->Init(model_image, blob.box).ok();
}

void MomentsPipeline::Miss() {
  if (++missed_ > opt_.max_missed_frames) Lose();
}

void MomentsPipeline::Lose() {
  tracking_ = false;
  mean_shift_active_ = false;
  missed_ = 0;
}

}  // namespace internal

std::shared_ptr<const LeaderKernels> FloatLeaderKernels() {
  static const auto kernels = std::make_shared<const internal::FloatKernels>();
  return kernels;
}

StatusOr<std::unique_ptr<LeaderMomentsPipeline>> CreateLeaderMomentsPipeline(
    const LeaderMomentsOptions& options, const LeaderMomentsResources& resources) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const LeaderKernels& kernels = resources.kernels ? *resources.kernels : *FloatLeaderKernels();
  if (!kernels.Subtractor(options)) {
    return Status::Error(std::string("leader_moments: the ") + kernels.name() +
                         " kernels have no background subtraction '" +
                         BgsubMethodName(options.bgsub) + "'");
  }
  if (resources.pose_table && !(resources.pose_table->options().reference_range_m > 0)) {
    return Status::Error(
        "leader_moments: the pose table has no reference range (range from "
        "scale needs the range its masks were rendered at)");
  }
  for (const auto& [table, what] : {std::pair{resources.identify_table.get(), "identification"},
                                    std::pair{resources.pose_table.get(), "pose"}}) {
    if (table == nullptr) continue;
    const auto& entries = table->entries();
    if (std::none_of(entries.begin(), entries.end(),
                     [&](const PoseEntry& e) { return e.object_index == options.leader_object; })) {
      return Status::Error(std::string("leader_moments: the ") + what +
                           " table has no entry of object " +
                           std::to_string(options.leader_object));
    }
  }
  return std::unique_ptr<LeaderMomentsPipeline>(
      std::make_unique<internal::MomentsPipeline>(options, resources));
}

}  // namespace uavtb::perception
