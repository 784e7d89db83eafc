// Landing-spot selection, step 6 of the landing-spot pipeline (Eendebak,
// van Eekeren and den Hollander, SPIE 8741, 2013): the centre of the largest
// disc of free ground, steadied over frames.
//
// Per frame the distance map of the free space is computed
// (cv::distanceTransform, L2, DIST_MASK_PRECISE; the image border counts as
// an obstacle, so a disc never leaves the view), and the maps of the last
// `history` frames (the paper: 10), each carried into the current frame by
// the homographies composed since, are averaged: D-bar. A pixel that some
// older map does not cover is averaged over the maps that do. The spot is
//
//   p* = argmax_p  S(p) = D-bar(p) - lambda_c |p - c|,
//
// c the image centre (or the nadir, given), which prefers spots below the
// vehicle among nearly equal ones. Distances are in the pixels of the
// obstacle mask's grid (a mask shrunk by 4 has pixels 4 frame pixels wide);
// `scale` turns them into frame pixels.
#pragma once

#include <deque>
#include <opencv2/core.hpp>
#include <optional>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct SpotSelectionOptions {
  int history = 10;        // maps averaged (the paper's 10)
  double lambda_c = 0.05;  // frame px of clearance per frame px from c (chosen)
  Status Validate() const;
};

// Euclidean distance of each free pixel (mask 0) to the nearest obstacle
// (mask nonzero) or to the outside of the image, CV_32FC1, in mask pixels.
cv::Mat FreeSpaceDistance(const cv::Mat& obstacle_mask);

struct SpotChoice {
  bool found = false;       // false when nothing is free
  cv::Point2d spot_px;      // frame pixels
  double clearance_px = 0;  // D-bar at the spot, frame pixels
  double score = 0;
};

class SpotSelector {
 public:
  explicit SpotSelector(const SpotSelectionOptions& options);

  // Adds this frame's obstacle mask (CV_8UC1 on a grid `scale` times
  // smaller than the frame) and chooses the spot. H_curr_prev carries the
  // earlier maps into this frame (frame pixels, the stabiliser's
  // convention); null: the camera did not move; an unusable H (or a mask of
  // a new size) forgets the history. `centre_px` is c in frame pixels (the
  // frame's centre when unset).
  SpotChoice Update(const cv::Mat& obstacle_mask, int scale, const cv::Matx33d* H_curr_prev,
                    std::optional<cv::Point2d> centre_px = std::nullopt);
  void Reset();

  // D-bar of the last Update, in mask pixels (CV_32FC1).
  const cv::Mat& mean_distance() const { return mean_; }

 private:
  struct Map {
    cv::Mat distance;   // CV_32FC1, mask pixels, registered to its own frame
    cv::Matx33d H_now;  // its frame to the current one, mask-grid pixels
  };
  SpotSelectionOptions opt_;
  std::deque<Map> maps_;
  cv::Mat sum_, count_, mean_, warped_, outside_;
};

}  // namespace uavtb::perception
