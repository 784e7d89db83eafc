#include "uavtb/perception/identify/feature_identifier.h"

#include <algorithm>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

namespace uavtb::perception {
namespace {

constexpr const char* kName = "feature_identifier";

Status CheckRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    return Status::Error(std::string(kName) + ": " + name + " must be in [" + FormatNumber(lo) +
                         ", " + FormatNumber(hi) + "], got " + FormatNumber(value));
  }
  return Status::Ok();
}

// Grey view of a CV_8UC1 or CV_8UC3 (BGR) image; empty for anything else.
cv::Mat Grey(const cv::Mat& image) {
  if (image.empty()) return {};
  if (image.type() == CV_8UC1) return image;
  if (image.type() != CV_8UC3) return {};
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

struct Entry {
  int object_index = 0;
  cv::Mat descriptors;  // CV_32F, one row per keypoint
};

class LoweRatioIdentifier final : public FeatureIdentifier {
 public:
  LoweRatioIdentifier(const FeatureIdentifierOptions& options, cv::Ptr<cv::Feature2D> features)
      : ratio_(options.ratio), features_(std::move(features)) {}

  Status Add(int object_index, const cv::Mat& image) override {
    if (object_index < 0) {
      return Status::Error(std::string(kName) + ": object_index must be >= 0, got " +
                           std::to_string(object_index));
    }
    const cv::Mat grey = Grey(image);
    if (grey.empty()) {
      return Status::Error(std::string(kName) + ": the image of object " +
                           std::to_string(object_index) + " is empty or not CV_8UC1/CV_8UC3");
    }
    cv::Mat descriptors = Describe(grey);
    if (descriptors.empty()) {
      return Status::Error(std::string(kName) + ": no feature found in the image of object " +
                           std::to_string(object_index));
    }
    entries_.push_back({object_index, std::move(descriptors)});
    return Status::Ok();
  }

  FeatureMatch Identify(const cv::Mat& image) const override {
    FeatureMatch result;
    result.matches_per_entry.assign(entries_.size(), 0);
    const cv::Mat grey = Grey(image);
    if (entries_.empty() || grey.empty()) return result;
    const cv::Mat query = Describe(grey);
    if (query.empty()) return result;
    for (size_t i = 0; i < entries_.size(); ++i) {
      const int kept = CountKeptMatches(query, entries_[i].descriptors);
      result.matches_per_entry[i] = kept;
      if (kept > result.matches) {
        result.object_index = entries_[i].object_index;
        result.entry = i;
        result.matches = kept;
      }
    }
    if (result.found()) {
      for (size_t i = 0; i < entries_.size(); ++i) {
        if (entries_[i].object_index != result.object_index) {
          result.other_matches = std::max(result.other_matches, result.matches_per_entry[i]);
        }
      }
    }
    return result;
  }

  size_t size() const override { return entries_.size(); }

  int FeatureCount(size_t entry) const override {
    return entry < entries_.size() ? entries_[entry].descriptors.rows : 0;
  }

 private:
  cv::Mat Describe(const cv::Mat& grey) const {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    features_->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
    return descriptors;
  }

  // Lowe's ratio test over the two nearest database descriptors of each
  // query descriptor. A database image with a single descriptor offers no
  // second nearest, so nothing matches it.
  int CountKeptMatches(const cv::Mat& query, const cv::Mat& train) const {
    cv::BFMatcher matcher(cv::NORM_L2, false);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(query, train, knn, 2);
    return static_cast<int>(
        std::count_if(knn.begin(), knn.end(), [this](const std::vector<cv::DMatch>& pair) {
          return pair.size() == 2 && pair[0].distance < ratio_ * pair[1].distance;
        }));
  }

  double ratio_;
  cv::Ptr<cv::Feature2D> features_;
  std::vector<Entry> entries_;
};

}  // namespace

Status FeatureIdentifierOptions::Validate() const {
  if (kind != FeatureKind::kSift && kind != FeatureKind::kAsift) {
    return Status::Error(std::string(kName) + ": kind must be kSift or kAsift");
  }
  if (!(ratio > 0 && ratio <= 1)) {
    return Status::Error(std::string(kName) + ": ratio must be in (0, 1], got " +
                         FormatNumber(ratio));
  }
  if (Status s = CheckRange("max_features", max_features, 0, 1e6); !s.ok()) return s;
  if (Status s = CheckRange("octave_layers", octave_layers, 1, 10); !s.ok()) return s;
  if (Status s = CheckRange("contrast_threshold", contrast_threshold, 0, 1); !s.ok()) return s;
  if (Status s = CheckRange("edge_threshold", edge_threshold, 1, 1e3); !s.ok()) return s;
  if (Status s = CheckRange("sigma", sigma, 0.1, 10); !s.ok()) return s;
  if (kind == FeatureKind::kAsift) {
    if (Status s = CheckRange("min_tilt", min_tilt, 0, 10); !s.ok()) return s;
    if (Status s = CheckRange("max_tilt", max_tilt, min_tilt, 10); !s.ok()) return s;
    if (Status s = CheckRange("tilt_step", tilt_step, 1.01, 4); !s.ok()) return s;
    if (Status s = CheckRange("rotate_step_base", rotate_step_base, 1, 360); !s.ok()) return s;
  }
  return Status::Ok();
}

StatusOr<std::unique_ptr<FeatureIdentifier>> CreateFeatureIdentifier(
    const FeatureIdentifierOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  cv::Ptr<cv::Feature2D> features =
      cv::SIFT::create(options.max_features, options.octave_layers, options.contrast_threshold,
                       options.edge_threshold, options.sigma);
  if (options.kind == FeatureKind::kAsift) {
    features = cv::AffineFeature::create(features, options.max_tilt, options.min_tilt,
                                         static_cast<float>(options.tilt_step),
                                         static_cast<float>(options.rotate_step_base));
  }
  return std::unique_ptr<FeatureIdentifier>(
      std::make_unique<LoweRatioIdentifier>(options, std::move(features)));
}

}  // namespace uavtb::perception
