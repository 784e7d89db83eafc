#include "uavtb/perception/track/mean_shift_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <string>

namespace uavtb::perception {
namespace {

constexpr const char* kName = "mean_shift_tracker";

Status CheckRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    return Status::Error(std::string(kName) + ": " + name + " must be in [" + FormatNumber(lo) +
                         ", " + FormatNumber(hi) + "], got " + FormatNumber(value));
  }
  return Status::Ok();
}

using FeatureImage = MeanShiftFeatures;

class HistogramMeanShift final : public MeanShiftTracker {
 public:
  explicit HistogramMeanShift(const MeanShiftTrackerOptions& options) : opt_(options) {}

  Status Init(const cv::Mat& frame, const cv::Rect& box) override {
    if (frame.empty() || (frame.type() != CV_8UC1 && frame.type() != CV_8UC3)) {
      return Status::Error(std::string(kName) + ": Init needs a CV_8UC1 or CV_8UC3 frame");
    }
    const cv::Rect clipped = box & cv::Rect(0, 0, frame.cols, frame.rows);
    if (clipped.empty()) {
      return Status::Error(std::string(kName) + ": the box does not overlap the frame");
    }
    type_ = frame.type();
    size_ = frame.size();
    range_[1] = type_ == CV_8UC1 ? 256 : 180;
    // The histogram needs the box's pixels only.
    const FeatureImage image = Features(frame(clipped));
    cv::Mat model = Histogram(image, cv::Rect(0, 0, clipped.width, clipped.height));
    const double total = cv::sum(model)[0];
    if (total <= 0) {
      return Status::Error(std::string(kName) +
                           ": no pixel in the box has a usable hue (saturation or value too low)");
    }
    model_ = model / total;
    // Back-projection weights: the model scaled to 0..255, as the 8-bit
    // probability image of CAMSHIFT.
    double max_bin = 0;
    cv::minMaxLoc(model_, nullptr, &max_bin);
    back_projection_model_ = model_ * (255.0 / max_bin);
    last_ = {clipped, 1.0, 0, MeanShiftState::kTracking};
    return Status::Ok();
  }

  MeanShiftResult Update(const cv::Mat& frame) override {
    last_.iterations = 0;
    if (last_.state != MeanShiftState::kTracking || frame.type() != type_ ||
        frame.size() != size_) {
      return last_;
    }
    // Every iteration moves the window to the centroid of the pixels inside
    // it, so by at most half its size: the window never leaves the box grown
    // by max_iterations such steps, and the features outside that region are
    // never read (the result is the whole frame's, at a fraction of the cost).
    const cv::Rect& box = last_.box;
    const cv::Rect region = MeanShiftReach(box, opt_.max_iterations, frame.size());
    const FeatureImage image = Features(frame(region));
    cv::Mat probability;
    const int channel = 0;
    const float* ranges[] = {range_};
    cv::calcBackProject(&image.feature, 1, &channel, back_projection_model_, probability, ranges);
    if (!image.mask.empty()) probability &= image.mask;
    cv::Rect window = box - region.tl();
    const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                    opt_.max_iterations, opt_.epsilon_px);
    last_.iterations = cv::meanShift(probability, window, criteria);
    last_.similarity = Bhattacharyya(Histogram(image, window));
    last_.box = window + region.tl();
    if (last_.similarity < opt_.lost_similarity) last_.state = MeanShiftState::kLost;
    return last_;
  }

  MeanShiftState state() const override { return last_.state; }

 private:
  FeatureImage Features(const cv::Mat& frame) const { return ComputeMeanShiftFeatures(frame, opt_); }

  cv::Mat Histogram(const FeatureImage& image, const cv::Rect& box) const {
    const cv::Mat feature = image.feature(box);
    const cv::Mat mask = image.mask.empty() ? cv::Mat() : image.mask(box);
    const int channel = 0;
    const int bins = opt_.bins;
    const float* ranges[] = {range_};
    cv::Mat hist;
    cv::calcHist(&feature, 1, &channel, mask, hist, 1, &bins, ranges);
    return hist;
  }

  // rho = sum sqrt(p_u q_u) of the normalised candidate p and model q; 0 when
  // the box holds no usable pixel.
  double Bhattacharyya(const cv::Mat& candidate) const {
    const double total = cv::sum(candidate)[0];
    if (total <= 0) return 0;
    double rho = 0;
    for (int u = 0; u < opt_.bins; ++u) {
      rho += std::sqrt(candidate.at<float>(u) / total * model_.at<float>(u));
    }
    return std::min(rho, 1.0);
  }

  MeanShiftTrackerOptions opt_;
  int type_ = -1;
  cv::Size size_;
  float range_[2] = {0, 180};      // hue 0..180 or grey 0..256
  cv::Mat model_;                  // q, CV_32F, sums to 1
  cv::Mat back_projection_model_;  // q scaled so its largest bin is 255
  MeanShiftResult last_;
};

}  // namespace

Status MeanShiftTrackerOptions::Validate() const {
  if (Status s = CheckRange("bins", bins, 2, 256); !s.ok()) return s;
  if (Status s = CheckRange("min_saturation", min_saturation, 0, 255); !s.ok()) return s;
  if (Status s = CheckRange("min_value", min_value, 0, 255); !s.ok()) return s;
  if (Status s = CheckRange("max_value", max_value, min_value, 255); !s.ok()) return s;
  if (Status s = CheckRange("max_iterations", max_iterations, 1, 1000); !s.ok()) return s;
  if (Status s = CheckRange("epsilon_px", epsilon_px, 0, 100); !s.ok()) return s;
  return CheckRange("lost_similarity", lost_similarity, 0, 1);
}

MeanShiftFeatures ComputeMeanShiftFeatures(const cv::Mat& frame,
                                           const MeanShiftTrackerOptions& o) {
  MeanShiftFeatures image;
  if (frame.type() == CV_8UC1) {
    image.feature = frame;
    return image;
  }
  cv::Mat hsv;
  cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, o.min_saturation, o.min_value), cv::Scalar(180, 255, o.max_value),
              image.mask);
  cv::extractChannel(hsv, image.feature, 0);
  return image;
}

cv::Rect MeanShiftReach(const cv::Rect& box, int max_iterations, cv::Size frame) {
  const int grow_x = max_iterations * (box.width / 2 + 1);
  const int grow_y = max_iterations * (box.height / 2 + 1);
  return cv::Rect(box.x - grow_x, box.y - grow_y, box.width + 2 * grow_x,
                  box.height + 2 * grow_y) &
         cv::Rect(0, 0, frame.width, frame.height);
}

StatusOr<std::unique_ptr<MeanShiftTracker>> CreateMeanShiftTracker(
    const MeanShiftTrackerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  return std::unique_ptr<MeanShiftTracker>(std::make_unique<HistogramMeanShift>(options));
}

}  // namespace uavtb::perception
