// Synthetic images for perception tests: a sky/ground backdrop with
// structures, and an area-sampled (anti-aliased) leader silhouette whose true
// extent is known to a small fraction of a pixel.
//
// Coordinates are CameraModel pixel coordinates: (0, 0) is the centre of the
// top-left pixel, so pixel (i, j) covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5].
#pragma once

#include <functional>
#include <opencv2/core.hpp>

#include "uavtb/core/types.h"

namespace uavtb::perception::testing {

// The scenario's livery, rgb (1.0, 0.35, 0.0), in OpenCV's BGR order.
inline const cv::Vec3b kLiveryBgr(0, 89, 255);

// Sky gradient (blue at the top to pale grey at the horizon) above
// `horizon_row`, a green/brown/grey checker below it.
cv::Mat SkyGroundImage(int width, int height, int horizon_row);

// Grey, white and brown buildings and a reddish-brown roof on the ground,
// none of them saturated orange.
void AddStructures(cv::Mat& bgr, int horizon_row);

// Blends `colour` into every pixel in proportion to the fraction of its area
// where inside(u, v) holds, estimated with n x n samples per pixel; only the
// pixels overlapping `bounds` are visited.
void PaintAreaSampled(cv::Mat& bgr, const cv::Rect2d& bounds,
                      const std::function<bool(double, double)>& inside, const cv::Vec3b& colour,
                      int n = 8);

// A filled circle of diameter diameter_px centred at centre_px.
void PaintDisc(cv::Mat& bgr, const Vec2& centre_px, double diameter_px,
               const cv::Vec3b& colour = kLiveryBgr);

// An X quadrotor seen from behind, slightly from above: two rotor-disc
// ellipses per side (front and rear overlap), arms and a body block. The
// silhouette spans exactly span_px horizontally, centred at centre_px.
void PaintQuadFromBehind(cv::Mat& bgr, const Vec2& centre_px, double span_px,
                         const cv::Vec3b& colour = kLiveryBgr);

}  // namespace uavtb::perception::testing
