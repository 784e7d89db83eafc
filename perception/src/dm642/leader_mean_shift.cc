// The DM642 mean shift tracker of the leader pipeline (dm642/leader_kernels.h):
// the float tracker's features on dm642_mean_shift_*_masked.
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>

#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/mean_shift.h"
#include "uavtb/perception/dm642/moments.h"

namespace uavtb::perception {
namespace {

// The features are the float tracker's (ComputeMeanShiftFeatures, OpenCV's
// integer 8-bit HSV for colour frames), with the hue scaled to 0..255 by
// h 256 / 180 so that 256 >> bin_shift bins are the float tracker's bins
// over 0..180, and its mask as the 0x00 / 0xFF plane of usable pixels.
using Features = MeanShiftFeatures;

class Dm642MeanShift final : public MeanShiftTracker {
 public:
  Dm642MeanShift(const MeanShiftTrackerOptions& o, int bin_shift) : opt_(o), bin_shift_(bin_shift) {
    for (int h = 0; h < 256; ++h) hue_lut_.at<uchar>(h) = static_cast<uchar>(std::min(h, 179) * 256 / 180);
  }

  Status Init(const cv::Mat& frame, const cv::Rect& box) override {
    if (frame.empty() || (frame.type() != CV_8UC1 && frame.type() != CV_8UC3)) {
      return Status::Error("dm642 mean shift: Init needs a CV_8UC1 or CV_8UC3 frame");
    }
    const cv::Rect clipped = box & cv::Rect(0, 0, frame.cols, frame.rows);
    if (clipped.empty()) return Status::Error("dm642 mean shift: the box does not overlap the frame");
    const Features f = Compute(frame(clipped));
    const int32_t r = dm642_mean_shift_init_masked(
        f.feature.data, f.mask.empty() ? nullptr : f.mask.data,
        static_cast<int32_t>(f.feature.step), clipped.width, clipped.height,
        {0, 0, clipped.width, clipped.height}, bin_shift_, &model_);
    if (r == DM642_ERR_EMPTY) {
      return Status::Error(
          "dm642 mean shift: no pixel in the box has a usable hue (saturation or value too low)");
    }
    if (r != 0) return Status::Error("dm642 mean shift: the box has more than 65536 pixels");
    type_ = frame.type();
    size_ = frame.size();
    last_ = {clipped, 1.0, 0, MeanShiftState::kTracking};
    return Status::Ok();
  }

  MeanShiftResult Update(const cv::Mat& frame) override {
    last_.iterations = 0;
    if (last_.state != MeanShiftState::kTracking || frame.type() != type_ ||
        frame.size() != size_) {
      return last_;
    }
    // As the float tracker: the features of the region the window can reach.
    const cv::Rect& box = last_.box;
    const cv::Rect region = MeanShiftReach(box, opt_.max_iterations, frame.size());
    const Features f = Compute(frame(region));
    const cv::Rect local = box - region.tl();
    dm642_rect window{local.x, local.y, local.width, local.height};
    int32_t rho_q15 = 0;
    const int32_t it = dm642_mean_shift_track_masked(
        f.feature.data, f.mask.empty() ? nullptr : f.mask.data,
        static_cast<int32_t>(f.feature.step), region.width, region.height, &model_,
        opt_.max_iterations, &window, &rho_q15);
    last_.iterations = it;
    last_.box = cv::Rect(window.x, window.y, window.width, window.height) + region.tl();
    last_.similarity = rho_q15 / 32768.0;
    if (last_.similarity < opt_.lost_similarity) last_.state = MeanShiftState::kLost;
    return last_;
  }

  MeanShiftState state() const override { return last_.state; }

 private:
  // The float tracker's features as continuous planes (one stride for
  // both), the hue scaled to 0..255.
  Features Compute(const cv::Mat& image) const {
    Features f = ComputeMeanShiftFeatures(image, opt_);
    if (f.mask.empty()) {
      f.feature = f.feature.clone();
    } else {
      cv::LUT(f.feature, hue_lut_, f.feature);
    }
    return f;
  }

  MeanShiftTrackerOptions opt_;
  int bin_shift_;
  cv::Mat hue_lut_ = cv::Mat(1, 256, CV_8UC1);
  dm642_mean_shift_model model_{};
  int type_ = -1;
  cv::Size size_;
  MeanShiftResult last_;
};

}  // namespace

StatusOr<std::unique_ptr<MeanShiftTracker>> CreateDm642MeanShiftTracker(
    const MeanShiftTrackerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  int shift = 0;
  while (shift <= 8 && (256 >> shift) != options.bins) ++shift;
  if (shift > 8 || (256 >> shift) << shift != 256) {
    return Status::Error("dm642 mean shift: bins must be a power of two in [2, 256], got " +
                         std::to_string(options.bins));
  }
  return std::unique_ptr<MeanShiftTracker>(std::make_unique<Dm642MeanShift>(options, shift));
}


}  // namespace uavtb::perception
