// Scene-based non-uniformity correction of a thermal camera's fixed-pattern
// offsets, the first step of the landing-spot pipeline's IR path
// (Eendebak, van Eekeren and den Hollander, SPIE 8741, who cite Schutte et
// al., "Signal conditioning algorithms for enhanced tactical sensor
// imagery", SPIE 5076, without giving its equations). Ours is the
// registration-based least-mean-squares form: with the corrected frame
// Ĩ_t = I_t - o and the previous corrected frame registered into this one
// by the stabiliser's homography,
//
//   e_t = Ĩ_t - w_t(Ĩ_{t-1}),    o <- o + mu e_t   where |e_t| <= g,
//
// per pixel. A scene point seen by two pixels in turn should read the same
// in both; what differs is their offsets, and each step moves a pixel's
// offset towards agreeing with its neighbour along the motion. The gate g
// skips pixels where the registered frames truly differ (movers, parallax,
// the edge of a warp), which would otherwise burn their outline into o.
// Pixels the warp uncovers are not updated. The mean offset is kept at zero
// (the pattern has no DC the scene could reveal).
#pragma once

#include <opencv2/core.hpp>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct SceneNucOptions {
  double mu = 0.05;    // LMS step per frame (chosen)
  double gate = 20.0;  // g, grey levels (chosen)
  Status Validate() const;
};

class SceneNuc {
 public:
  explicit SceneNuc(const SceneNucOptions& options);
  // I_t - o (CV_32FC1) for a CV_8UC1 or CV_32FC1 frame, before this frame's
  // update; the offsets are not changed.
  cv::Mat Correct(const cv::Mat& raw) const;
  // Updates o from this frame's corrected image (Correct's result) and the
  // motion from the previous one (null: not registered; the frame is only
  // kept). A frame of another size restarts o at zero.
  void Update(const cv::Mat& corrected, const cv::Matx33d* H_curr_prev);
  void Reset();
  const cv::Mat& offsets() const { return offsets_; }  // o, CV_32FC1

 private:
  SceneNucOptions opt_;
  cv::Mat offsets_, previous_, warped_, uncovered_;
};

}  // namespace uavtb::perception
