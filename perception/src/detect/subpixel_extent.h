// Sub-pixel horizontal extent of a colour blob (private to the detector).
#pragma once

#include <opencv2/core.hpp>
#include <optional>

#include "uavtb/core/types.h"

namespace uavtb::perception::detail {

// Left and right edge (u, CameraModel pixel coordinates: pixel i covers
// [i - 0.5, i + 0.5]) of the blob whose integer bounds are `box`.
//
// Anti-aliasing makes an edge pixel a mix p = a * fg + (1 - a) * bg of the
// target and background colours, so its coverage is a = (p - bg).(fg - bg) /
// |fg - bg|^2 (linear unmixing). bg is the median colour of a ring two pixels
// outside the box (pixels not in `mask`), fg the mean of the thresholded
// pixels farthest from bg. Only pixels touching `support` (the closed mask)
// count, and coverage below a small floor is dropped (background texture).
// Summing a down each column gives the column profile (the target's chord
// length in that column, in pixels); each edge is where the profile first
// rises to `level` times its maximum over the fifth of the box next to that
// edge, interpolated linearly between column centres.
//
// Why not a threshold: an HSV threshold keeps an edge pixel only above a
// background-dependent coverage (~0.65 on blue sky), and per-pixel coverage
// cuts lose the pointed ends of a rotor disc seen edge-on (about 1 px tall at
// 20 m), together ~1 px of a 12 px leader. The column profile of an ellipse
// (or disc) relative to its peak, sqrt(1 - (x/A)^2), does not depend on its
// height, so a relative level cuts each tip by the same fraction of the
// semi-axis A, 1 - sqrt(1 - level^2) (2 % at level 0.21), at any range and on
// any locally uniform background.
//
// nullopt when the ring leaves the frame or the target does not stand out
// from its background; callers then keep the integer box.
std::optional<Vec2> SubpixelExtentX(const cv::Mat& bgr, const cv::Mat& mask, const cv::Mat& support,
                                    const cv::Rect& box, double level);

}  // namespace uavtb::perception::detail
