// Obstacle evidence and its segmentation, steps 4 and 5 of the landing-spot
// pipeline (Eendebak, van Eekeren and den Hollander, SPIE 8741, 2013).
//
// Evidence: X_t = |D_t| s(Sigma_t), D_t the running-Gaussian difference and
// Sigma_t its standard deviation (landing/running_gaussian.h), both smoothed
// by a 3 x 3 box (cv::blur) as the paper does. The paper leaves the
// weighting s open beyond s(0) = 1 and decreasing; ours is
// s = sigma0^2 / (sigma0^2 + Sigma^2): where the model is unsure (new
// pixels, a mover's recent wake, parallax that keeps changing) a difference
// counts for less. sigma0 trades movers against parallax structure; s = 1
// (`weight_by_variance: false`) is the ablation.
//
// Segmentation: a minimum s-t cut (Boykov and Kolmogorov, "An experimental
// comparison of min-cut/max-flow algorithms for energy minimization in
// vision", PAMI 26(9), 2004; cv::detail::GCGraph, built fresh per frame) on
// the 4-connected grid of X shrunk by `scale` (INTER_AREA; 4: 160 x 120 for
// 640 x 480). It minimises
//
//   E(l) = sum_p U_p(l_p) + lambda sum_{p~q} [l_p != l_q],
//   U_p(obstacle) = max(0, tau - X_p),  U_p(free) = max(0, X_p - tau),
//
// a Potts model around the threshold tau: lambda = 0 is thresholding
// X > tau, larger lambda fills holes in an obstacle and drops isolated
// specks smaller than about 4 lambda / (X - tau) pixels.
#pragma once

#include <opencv2/core.hpp>

#include "uavtb/core/status.h"

namespace uavtb::perception {

struct ObstacleEvidenceOptions {
  bool weight_by_variance = true;  // false: s = 1, the ablation
  // sigma0, grey levels: the deviation that halves the weight. Chosen: 30.
  // Sigma_t already holds this frame's residual, alpha (0.9 c)^2 for a
  // mover of contrast c appearing, so sigma0 = 30 keeps 58 % of a 90-grey
  // walker's evidence and 87 % of a 40-grey one's, while a difference that
  // persists (parallax the plane cannot register) weighs 1 / (1 + (D /
  // sigma0)^2) once Sigma^2 has settled at D^2.
  double sigma0 = 30.0;
  int box_px = 3;  // the paper's 3 x 3 box on Sigma and X (1: none)
  Status Validate() const;
};

// X (CV_32FC1) from D and Sigma^2 (CV_32FC1, same size).
cv::Mat ObstacleEvidence(const cv::Mat& difference, const cv::Mat& variance,
                         const ObstacleEvidenceOptions& options);

struct ObstacleCutOptions {
  int scale = 4;        // the grid is X shrunk by this factor (1: full size)
  double tau = 12.0;    // threshold on X, grey levels (chosen)
  double lambda = 4.0;  // Potts weight per neighbour pair, grey levels (chosen)
  Status Validate() const;
};

// The obstacle mask on the shrunk grid (CV_8UC1, 255 = obstacle), from X.
cv::Mat SegmentObstacles(const cv::Mat& evidence, const ObstacleCutOptions& options);

// The same cut on a grid X that is already at its size (no shrinking).
cv::Mat MinCutLabels(const cv::Mat& grid, double tau, double lambda);

// E(l) above for labels (CV_8UC1, nonzero = obstacle) on grid X.
double PottsEnergy(const cv::Mat& grid, const cv::Mat& labels, double tau, double lambda);

}  // namespace uavtb::perception
