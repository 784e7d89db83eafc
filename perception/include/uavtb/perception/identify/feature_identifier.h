// Leader identification by local features, the alternative Mandava,
// Regentova & Selvaraj ("Real-time on-board object tracking for cooperative
// flight control") compare with moment invariants: SIFT (Lowe 2004,
// "Distinctive image features from scale-invariant keypoints", IJCV 60) or
// ASIFT (Morel & Yu 2009, "ASIFT: A new framework for fully affine invariant
// image comparison", SIAM J. Imaging Sciences 2), OpenCV's cv::SIFT and
// cv::AffineFeature wrapped around it.
//
// The database holds each image's descriptors. A query's descriptors are
// matched against every database image with a brute-force L2 matcher (two
// nearest neighbours each); a match is kept when the nearest is closer than
// `ratio` times the second nearest (Lowe's ratio test), and the database image
// with most kept matches identifies the query; ties go to the image added
// first. The counts do not depend on the order OpenCV's threads find
// keypoints in (SIFT sorts them; ASIFT concatenates its views in order), so a
// run gives the same answer every time.
//
// Images are CV_8UC1 or CV_8UC3 (BGR, converted to grey).
#pragma once

#include <cstddef>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::perception {

enum class FeatureKind { kSift, kAsift };

struct FeatureIdentifierOptions {
  FeatureKind kind = FeatureKind::kSift;
  // Lowe's ratio test (Lowe 2004, sec. 7.1): keep a match when
  // d(nearest) < ratio * d(second nearest). 0.8 removes 90 % of the false
  // matches and under 5 % of the correct ones in Lowe's data.
  double ratio = 0.8;
  // SIFT (cv::SIFT::create, OpenCV's defaults): nfeatures (0 = keep all);
  // s = 3 scales per octave, the edge ratio r = 10 and the base blur
  // sigma = 1.6, all Lowe's; the DoG contrast threshold 0.04, which OpenCV
  // divides by s (0.013 of the grey range), below Lowe's 0.03 (0.09 here):
  // more, weaker keypoints, which small, low-contrast targets need.
  int max_features = 0;
  int octave_layers = 3;
  double contrast_threshold = 0.04;
  double edge_threshold = 10;
  double sigma = 1.6;
  // ASIFT's view sampling (cv::AffineFeature::create, Morel & Yu's
  // defaults): tilts t = tilt_step^k for k = min_tilt..max_tilt (0..5, with
  // tilt_step sqrt(2): t up to 5.7), each tilt t > 1 with rotations in steps
  // of rotate_step_base / t degrees (72 / t).
  int max_tilt = 5;
  int min_tilt = 0;
  double tilt_step = 1.4142135623730951;
  double rotate_step_base = 72;
  Status Validate() const;
};

struct FeatureMatch {
  int object_index = -1;  // -1: no database image shares a kept match
  size_t entry = 0;       // position among the images added
  int matches = 0;        // kept matches with that image
  // Most kept matches with an image of any other object (0 when none): the
  // margin matches / other_matches is the answer's confidence.
  int other_matches = 0;
  // Kept matches with every database image, in the order they were added.
  std::vector<int> matches_per_entry;
  bool found() const { return object_index >= 0; }
};

class FeatureIdentifier {
 public:
  virtual ~FeatureIdentifier() = default;
  // Adds an image of object `object_index`. Errors: a negative index, an
  // image of another type, or one in which no feature is found.
  virtual Status Add(int object_index, const cv::Mat& image) = 0;
  // Not found when the database is empty, the image unusable, or no match
  // passes the ratio test.
  virtual FeatureMatch Identify(const cv::Mat& image) const = 0;
  virtual size_t size() const = 0;
  // Features found in database image `entry` (0 past the end).
  virtual int FeatureCount(size_t entry) const = 0;
};

// Errors: options that fail Validate().
StatusOr<std::unique_ptr<FeatureIdentifier>> CreateFeatureIdentifier(
    const FeatureIdentifierOptions& options);

}  // namespace uavtb::perception
