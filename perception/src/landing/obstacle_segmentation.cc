// Obstacle evidence and its graph-cut segmentation
// (landing/obstacle_segmentation.h).
#include "uavtb/perception/landing/obstacle_segmentation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/detail/gcgraph.hpp>
#include <string>

namespace uavtb::perception {

Status ObstacleEvidenceOptions::Validate() const {
  if (!(sigma0 > 0) || !std::isfinite(sigma0)) {
    return Status::Error("evidence: sigma0 must be > 0, got " + FormatNumber(sigma0));
  }
  if (box_px < 1 || box_px > 15 || box_px % 2 == 0) {
    return Status::Error("evidence: box_px must be odd in [1, 15], got " + std::to_string(box_px));
  }
  return Status::Ok();
}

Status ObstacleCutOptions::Validate() const {
  if (scale < 1 || scale > 16) {
    return Status::Error("obstacle_cut: scale must be in [1, 16], got " + std::to_string(scale));
  }
  if (!(tau >= 0) || !std::isfinite(tau)) {
    return Status::Error("obstacle_cut: tau must be >= 0, got " + FormatNumber(tau));
  }
  if (!(lambda >= 0) || !std::isfinite(lambda)) {
    return Status::Error("obstacle_cut: lambda must be >= 0, got " + FormatNumber(lambda));
  }
  return Status::Ok();
}

cv::Mat ObstacleEvidence(const cv::Mat& difference, const cv::Mat& variance,
                         const ObstacleEvidenceOptions& o) {
  CV_Assert(difference.type() == CV_32FC1 && variance.type() == CV_32FC1 &&
            difference.size() == variance.size());
  cv::Mat x = cv::abs(difference);
  if (o.weight_by_variance) {
    cv::Mat sigma;
    cv::sqrt(variance, sigma);
    if (o.box_px > 1) cv::blur(sigma, sigma, cv::Size(o.box_px, o.box_px));
    const float s0 = static_cast<float>(o.sigma0 * o.sigma0);
    for (int y = 0; y < x.rows; ++y) {
      float* px = x.ptr<float>(y);
      const float* ps = sigma.ptr<float>(y);
      for (int c = 0; c < x.cols; ++c) px[c] *= s0 / (s0 + ps[c] * ps[c]);
    }
  }
  if (o.box_px > 1) cv::blur(x, x, cv::Size(o.box_px, o.box_px));
  return x;
}

cv::Mat MinCutLabels(const cv::Mat& grid, double tau, double lambda) {
  CV_Assert(grid.type() == CV_32FC1);
  const int rows = grid.rows, cols = grid.cols, n = rows * cols;
  cv::Mat labels(grid.size(), CV_8UC1, cv::Scalar(0));
  if (n == 0) return labels;
  if (!(lambda > 0)) {
    // No pairwise term: each pixel takes its cheaper label.
    cv::compare(grid, tau, labels, cv::CMP_GT);
    return labels;
  }
  // The source side is "obstacle": a node there has its edge to the sink
  // cut and pays that weight, U(obstacle); a node on the sink side pays
  // its source edge, U(free).
  cv::detail::GCGraph<double> graph(static_cast<unsigned>(n),
                                    static_cast<unsigned>(2 * (2 * n - rows - cols)));
  for (int i = 0; i < n; ++i) graph.addVtx();
  for (int y = 0; y < rows; ++y) {
    const float* g = grid.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const int i = y * cols + x;
      const double v = g[x];
      graph.addTermWeights(i, std::max(0.0, v - tau), std::max(0.0, tau - v));
      if (x + 1 < cols) graph.addEdges(i, i + 1, lambda, lambda);
      if (y + 1 < rows) graph.addEdges(i, i + cols, lambda, lambda);
    }
  }
  graph.maxFlow();
  for (int y = 0; y < rows; ++y) {
    uchar* l = labels.ptr<uchar>(y);
    for (int x = 0; x < cols; ++x) l[x] = graph.inSourceSegment(y * cols + x) ? 255 : 0;
  }
  return labels;
}

cv::Mat SegmentObstacles(const cv::Mat& evidence, const ObstacleCutOptions& o) {
  CV_Assert(evidence.type() == CV_32FC1);
  cv::Mat grid = evidence;
  if (o.scale > 1) {
    cv::resize(evidence, grid, cv::Size(evidence.cols / o.scale, evidence.rows / o.scale), 0, 0,
               cv::INTER_AREA);
  }
  return MinCutLabels(grid, o.tau, o.lambda);
}

double PottsEnergy(const cv::Mat& grid, const cv::Mat& labels, double tau, double lambda) {
  CV_Assert(grid.type() == CV_32FC1 && labels.type() == CV_8UC1 && grid.size() == labels.size());
  double e = 0;
  for (int y = 0; y < grid.rows; ++y) {
    for (int x = 0; x < grid.cols; ++x) {
      const double v = grid.at<float>(y, x);
      const bool obstacle = labels.at<uchar>(y, x) != 0;
      e += obstacle ? std::max(0.0, tau - v) : std::max(0.0, v - tau);
      if (x + 1 < grid.cols && obstacle != (labels.at<uchar>(y, x + 1) != 0)) e += lambda;
      if (y + 1 < grid.rows && obstacle != (labels.at<uchar>(y + 1, x) != 0)) e += lambda;
    }
  }
  return e;
}

}  // namespace uavtb::perception
