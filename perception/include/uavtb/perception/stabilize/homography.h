// Homography fits on point correspondences, for the stabiliser's refinement
// of a RANSAC model on its inliers (stabilize/stabilizer.h) and for anyone
// holding matched points.
//
// NormalizedDlt: the normalised direct linear transform of Hartley,
// "In defense of the eight-point algorithm" (PAMI 19(6), 1997) and Hartley &
// Zisserman, "Multiple View Geometry", 2nd ed., Algorithm 4.2: each point set
// is translated to its centroid and scaled to a mean distance of sqrt(2);
// every correspondence gives the two rows of A h = 0 (eq. 4.3); h is the
// right singular vector of A's smallest singular value; the fit is
// denormalised, H = T'^-1 H~ T. It minimises the algebraic error; on exact
// correspondences it is exact.
//
// RefineHomographyLm: Levenberg-Marquardt on the transfer error
// sum_i |pi(H x_i) - x'_i|^2 (Hartley & Zisserman, eq. 4.6, the one-image
// error) over the eight entries of H with H(2, 2) = 1, from a starting H:
// the gold-standard step after the DLT when the noise is in the second set.
//
// Both return nullopt for fewer than four correspondences, mismatched sizes
// or a degenerate configuration (collinear points, a rank deficiency of more
// than one, a fit mapping a point to infinity).
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace uavtb::perception {

// x_dst ~ H x_src, normalised so that H(2, 2) = 1.
std::optional<cv::Matx33d> NormalizedDlt(const std::vector<cv::Point2d>& src,
                                         const std::vector<cv::Point2d>& dst);

struct HomographyLmOptions {
  int max_iterations = 20;
  // Stops when a step changes the RMS transfer error by less than this
  // fraction of itself.
  double relative_tolerance = 1e-10;
};

std::optional<cv::Matx33d> RefineHomographyLm(const cv::Matx33d& H,
                                              const std::vector<cv::Point2d>& src,
                                              const std::vector<cv::Point2d>& dst,
                                              const HomographyLmOptions& options = {});

// RMS of |pi(H x_i) - x'_i| over the correspondences (0 for none).
double TransferRmsPx(const cv::Matx33d& H, const std::vector<cv::Point2d>& src,
                     const std::vector<cv::Point2d>& dst);

}  // namespace uavtb::perception
