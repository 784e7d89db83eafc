// Linear motion blur with the kernel of MATLAB fspecial('motion', LEN, THETA),
// applied like imfilter(I, h, 'replicate'), the call the leader-tracking
// paper's blur used: correlation, border pixels replicated (so a blurred frame
// does not darken at its edges), computed in float and rounded back to 8 bit.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "uavtb/core/status.h"
#include "uavtb/render/inject/injector.h"

namespace uavtb::render {

// Records "length" and "angle_deg".
struct MotionBlurOptions {
  int length = 9;        // LEN, pixels the camera moves during the exposure
  double angle_deg = 0;  // THETA, counter-clockwise from the image's +x axis
  Status Validate() const;
};
std::unique_ptr<Injector> CreateMotionBlur(const MotionBlurOptions& options);

// fspecial('motion', length, angle_deg) as a CV_64F matrix: odd-sized, sums to
// 1 (less eps * length^2, as in MATLAB), anti-aliased weights at the line ends.
cv::Mat MotionKernel(int length, double angle_deg);

}  // namespace uavtb::render
