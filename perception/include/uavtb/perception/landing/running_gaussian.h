// The running-Gaussian background of the landing-spot pipeline (Eendebak,
// van Eekeren and den Hollander, "Landing spot selection for UAV emergency
// landing", Proc. SPIE 8741, 2013): per pixel a mean B and a variance
// Sigma^2, carried into each new frame by the stabiliser's homography w_t
// and blended with it:
//
//   D_t       = I_t - w_t(B_{t-1})                          (the difference)
//   B_t       = (1 - alpha) w_t(B_{t-1})       + alpha I_t
//   Sigma^2_t = (1 - alpha) w_t(Sigma^2_{t-1}) + alpha (B_t - I_t)^2
//
// with alpha = 0.1 (the paper's), B_0 = the first frame, Sigma^2_0 =
// Sigma^2_max, and B = I_t, Sigma^2 = Sigma^2_max (no difference) where the
// warp uncovers pixels the model never saw. Ground that the homography
// registers leaves a small D; movers and 3-D structure (parallax the plane
// homography cannot remove) leave a large one, and a large variance marks
// where the model is unsure (new, or recently disturbed).
//
// w_t is the tiled bilinear warp of bgsub/ (an affine fit per 64 x 48 tile
// where it is within 1/32 px of H), applied to one two-channel float model
// (B, Sigma^2), so both move in one pass. H_curr_prev follows the
// stabiliser's convention (stabilize/stabilizer.h); null means a static
// camera, and a non-finite or singular H restarts the model.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct RunningGaussianOptions {
  double alpha = 0.1;  // the paper's learning rate, per frame
  // Sigma^2_max, grey levels squared: the variance of a pixel without
  // history. Chosen: 30^2, the spread of grey levels in an aerial view's
  // texture, so that a new pixel's evidence is damped (landing/evidence)
  // until a few frames have settled it.
  double variance_max = 900.0;
  Status Validate() const;
};

class RunningGaussianBackground {
 public:
  explicit RunningGaussianBackground(const RunningGaussianOptions& options);

  // Classifies nothing: warps the model into this frame (CV_8UC1 or
  // CV_32FC1 grey), sets difference() = I_t - w_t(B_{t-1}) and updates
  // B and Sigma^2. The first frame (after creation, Reset or a size change)
  // initialises B from itself, Sigma^2 to the maximum and the difference to
  // zero. Returns false (and changes nothing) for an empty frame or one of
  // another type.
  bool Apply(const cv::Mat& grey, const cv::Matx33d* H_curr_prev);
  void Reset();

  // CV_32FC1, registered to the last frame Apply took; empty before it.
  cv::Mat background() const;                                // B_t (a copy)
  const cv::Mat& variance() const { return variance_; }      // Sigma^2_t
  const cv::Mat& difference() const { return difference_; }  // D_t
  // 255 where the last warp uncovered the pixel (no history), else 0.
  const cv::Mat& uncovered() const { return uncovered_; }

 private:
  RunningGaussianOptions opt_;
  cv::Mat model_;     // CV_32FC2: (B, Sigma^2)
  cv::Mat variance_;  // the model's second channel, written in the same pass
  cv::Mat frame_, warped_, difference_, uncovered_;
};

}  // namespace uavtb::perception
