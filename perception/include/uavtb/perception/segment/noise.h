// The camera noise in a frame, for front ends that adapt to it (thresholds
// set from the noise level, pre-filtering, docs/pipelines.md): Donoho's
// estimator on horizontal neighbour differences. For white noise of
// deviation sigma, |g(x+1) - g(x)| has median 0.6745 sqrt(2) sigma; a clean
// render, whose sky, fields and shading are flat over most of the frame,
// gives about 0. Robust to the structure of the scene (edges are a minority
// of the pairs), not to noise that is not white (JPEG's blocks, blur).
#pragma once

#include <opencv2/core.hpp>

namespace uavtb::perception {

// Sigma in grey levels of a CV_8UC1 or CV_8UC3 image (the channels' pairs
// pooled), over every `row_step`-th row; within `mask` (pairs of neighbours
// both set) when one is given. 0 for an empty image.
double EstimateNoiseSigma(const cv::Mat& image, int row_step = 1, const cv::Mat& mask = cv::Mat());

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

}  // namespace uavtb::perception
