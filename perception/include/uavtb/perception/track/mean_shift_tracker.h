// Mean shift tracking of the identified leader between re-detections, as in
// Mandava, Regentova & Selvaraj ("Real-time on-board object tracking for
// cooperative flight control"): the target is modelled by a histogram of its
// box, each frame is back-projected through it (every pixel takes its bin's
// model value, the probability image of Bradski 1998, "Computer vision face
// tracking for use in a perceptual user interface", CAMSHIFT), and
// cv::meanShift moves the box to the centroid of that image under it until it
// settles (Comaniciu & Meer 2002, "Mean shift: a robust approach toward
// feature space analysis", PAMI 24). The box keeps the size Init gave it and
// stays inside the frame.
//
// Feature: hue, OpenCV's 0..180 H of HSV, for CV_8UC3 (BGR) frames, counting
// only pixels saturated and bright enough for their hue to mean something;
// grey level for CV_8UC1 frames (infrared), every pixel counted.
//
// Similarity: after the shift, the histogram of the box is compared with the
// model by the Bhattacharyya coefficient rho = sum_u sqrt(p_u q_u), both
// histograms normalised to sum 1 (Comaniciu, Ramesh & Meer 2003,
// "Kernel-based object tracking", PAMI 25): 1 for identical
// distributions, 0 for disjoint ones. Below `lost_similarity` the tracker is
// lost: the box no longer holds the target and the leader must be found
// again (identification), after which Init starts a new track. A lost
// tracker stays lost, whatever later frames show, until Init.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct MeanShiftTrackerOptions {
  // Bins of the hue (0..180) or grey (0..256) histogram. 16 hue bins, as
  // Bradski's CAMSHIFT and OpenCV's camshiftdemo, are 11 degrees of hue
  // each; grey frames use the same count over 256 levels.
  int bins = 16;
  // Pixels of a colour frame below these S and V (0..255), or above max_value,
  // have no reliable hue and are left out of histograms and back-projection
  // (camshiftdemo's smin 30, vmin 10, vmax 256).
  int min_saturation = 30;
  int min_value = 10;
  int max_value = 255;
  // cv::meanShift stops after max_iterations or when the box moves less than
  // epsilon_px (camshiftdemo: 10 iterations, 1 px).
  int max_iterations = 10;
  double epsilon_px = 1.0;
  // rho below this is lost. The coefficient of a box on its target stays
  // near 1 (0.87 and above on the tests' noisy two-colour blob, whose box
  // takes in saturated clutter of another hue on the way) and falls to about
  // 0 on background of another colour or of no usable hue; this library puts
  // the default, 0.5, between the two.
  double lost_similarity = 0.5;
  Status Validate() const;
};

enum class MeanShiftState {
  kIdle,      // no model yet: call Init
  kTracking,  // the box follows the target
  kLost,      // rho fell below lost_similarity: re-detect, then Init
};

struct MeanShiftResult {
  cv::Rect box;           // the target's box in this frame (pixels)
  double similarity = 0;  // rho of the box against the model
  int iterations = 0;     // mean shift iterations this frame
  MeanShiftState state = MeanShiftState::kIdle;
  bool redetect_needed() const { return state != MeanShiftState::kTracking; }
};

class MeanShiftTracker {
 public:
  virtual ~MeanShiftTracker() = default;
  // Builds the model from `box` in `frame` (CV_8UC1 or CV_8UC3) and starts
  // tracking, from any state. Errors: another frame type, a box that does not
  // overlap the frame, or a box with no usable pixel (all of low saturation).
  // The box is clipped to the frame, and that is its size from then on.
  virtual Status Init(const cv::Mat& frame, const cv::Rect& box) = 0;
  // One frame: shift the box, measure rho, update the state. Idle or lost:
  // nothing is searched and the last result comes back with iterations 0. A
  // frame that is empty (a dropped frame) or of another type or size than
  // Init's is skipped the same way, the state unchanged.
  virtual MeanShiftResult Update(const cv::Mat& frame) = 0;
  virtual MeanShiftState state() const = 0;
};

// The tracked feature of a frame: its grey levels (CV_8UC1; `mask` empty,
// every pixel counts) or, for a colour frame, OpenCV's 8-bit hue 0..180
// with `mask` 255 where the hue is reliable (saturation >= min_saturation,
// value in [min_value, max_value]). The DM642 tracker reads the same.
struct MeanShiftFeatures {
  cv::Mat feature;
  cv::Mat mask;
};
MeanShiftFeatures ComputeMeanShiftFeatures(const cv::Mat& frame,
                                           const MeanShiftTrackerOptions& options);

// The region a window `box` can reach in max_iterations mean shift steps
// (each moves it by at most half its size), clipped to the frame: the
// features outside it are never read.
cv::Rect MeanShiftReach(const cv::Rect& box, int max_iterations, cv::Size frame);

// Errors: options that fail Validate().
StatusOr<std::unique_ptr<MeanShiftTracker>> CreateMeanShiftTracker(
    const MeanShiftTrackerOptions& options);

}  // namespace uavtb::perception
