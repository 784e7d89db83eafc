// The camera noise in a frame, for front ends that adapt to it (thresholds
// set from the noise level, pre-filtering, docs/pipelines.md): Donoho's
// estimator on horizontal neighbour differences. For white noise of
// deviation sigma, |g(x+1) - g(x)| has median 0.6745 sqrt(2) sigma; a clean
// render, whose sky, fields and shading are flat over most of the frame,
// gives about 0. Robust to the structure of the scene (edges are a minority
// of the pairs), not to noise that is not white (JPEG's blocks, blur).
#pragma once

#include <opencv2/core.hpp>

#include "uavtb/core/status.h"

namespace uavtb::perception {

// Sigma in grey levels of a CV_8UC1 or CV_8UC3 image (the channels' pairs
// pooled), over every `row_step`-th row; within `mask` (pairs of neighbours
// both set) when one is given. 0 for an empty image.
double EstimateNoiseSigma(const cv::Mat& image, int row_step = 1, const cv::Mat& mask = cv::Mat());
// The row step the pipelines' front ends use: a quarter of the rows, 0.18 ms
// of a 640 x 480 colour frame, within 2 % of every row's estimate.
inline constexpr int kFrontEndNoiseRowStep = 4;

// A noise level followed over frames: the first estimate, then an
// exponential average with weight `alpha` on each new one (the noise of a
// camera changes slowly; one frame's estimate scatters by a few percent).
class NoiseTracker {
 public:
  explicit NoiseTracker(double alpha = 0.3) : alpha_(alpha) {}
  double Update(double sigma) {
    level_ = started_ ? (1 - alpha_) * level_ + alpha_ * sigma : sigma;
    started_ = true;
    return level_;
  }
  double level() const { return level_; }
  void Reset() { started_ = false, level_ = 0; }

 private:
  double alpha_;
  double level_ = 0;
  bool started_ = false;
};

// How a front end adapts to the noise it estimates (both leader
// pipelines; docs/pipelines.md, under camera defects). Above noise_floor
// the frame is smoothed by a Gaussian of sigma / blur_ratio px, within
// [0.8, max_blur_px] (the smoothing ForegroundMask uses, capped for a
// target a few pixels tall), and thresholds on the smoothed frame are at
// least threshold_k deviations of the noise left in it.
struct NoiseAdaptOptions {
  bool enabled = true;
  double noise_floor = 3.0;  // grey levels
  double blur_ratio = 16;
  double max_blur_px = 1.5;
  double threshold_k = 4.0;
  Status Validate() const;
  // The smoothing of a frame of noise `sigma` (0: none, at or below the floor).
  double SmoothingPx(double sigma) const;
  // The noise left after that smoothing: white noise through a Gaussian of
  // s px keeps 1 / (2 sqrt(pi) s) of its deviation.
  double ResidualSigma(double sigma) const;
};

}  // namespace uavtb::perception
