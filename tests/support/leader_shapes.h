// Synthetic silhouettes and images for the leader identification, tracking
// and pose tests: plan views drawn with OpenCV, rotated and scaled with
// cv::warpAffine, a small 3D airframe projected at (pitch, yaw, roll), and
// seeded textures.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/rng.h"
#include "uavtb/perception/pose/pose_table.h"

namespace uavtb::perception::test {

// The plan-view shapes the identification tests tell apart, each about
// `span_px` across, centred in a `size` x `size` CV_8UC1 mask (255 on).
// kFighter, long and narrow (span 0.6 of its length), has a clear major
// axis along the fuselage; it is not among kAllShapes.
enum class Shape { kAirliner, kDelta, kQuadrotor, kEllipse, kFighter };
inline constexpr Shape kAllShapes[] = {Shape::kAirliner, Shape::kDelta, Shape::kQuadrotor,
                                       Shape::kEllipse};
cv::Mat DrawShape(Shape shape, int size, double span_px);

// `mask` rotated by `angle_deg` counter-clockwise as seen and scaled by
// `scale` about its centre (cv::getRotationMatrix2D + cv::warpAffine,
// bilinear), thresholded back to 0 / 255 at half level.
cv::Mat RotateScale(const cv::Mat& mask, double angle_deg, double scale);

// Flips each pixel within `band_px` of the outline (the mask's morphological
// gradient) with probability `p`: segmentation noise on the silhouette's edge.
cv::Mat EdgeNoise(const cv::Mat& mask, int band_px, double p, Rng& rng);

// Orthographic silhouette of a small airframe (fuselage, swept wing,
// tailplane and fin as flat plates, nose along body x, fin up along -z) at
// `angles` (Z-Y-X: yaw, then pitch, then roll), seen from above: image x =
// body x at zero attitude, image y = body y; `px_per_unit` pixels per body
// unit (span 1.0), centred in a size x size mask.
cv::Mat ProjectAirframe(const PoseAngles& angles, int size, double px_per_unit);

// A grey texture of random filled circles, rectangles and lines (seeded),
// rich in corners and blobs for SIFT.
cv::Mat Texture(int size, uint64_t seed);

}  // namespace uavtb::perception::test
