// Normalised DLT and Levenberg-Marquardt refinement of a homography
// (stabilize/homography.h).
#include "uavtb/perception/stabilize/homography.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>

namespace uavtb::perception {
namespace {

// Hartley's normalisation: centroid to the origin, mean distance sqrt(2).
// Nullopt when every point coincides.
std::optional<cv::Matx33d> Normalization(const std::vector<cv::Point2d>& p) {
  double cx = 0, cy = 0;
  for (const cv::Point2d& q : p) {
    cx += q.x;
    cy += q.y;
  }
  cx /= static_cast<double>(p.size());
  cy /= static_cast<double>(p.size());
  double mean_dist = 0;
  for (const cv::Point2d& q : p) mean_dist += std::hypot(q.x - cx, q.y - cy);
  mean_dist /= static_cast<double>(p.size());
  if (!(mean_dist > 1e-12)) return std::nullopt;
  const double s = std::sqrt(2.0) / mean_dist;
  return cv::Matx33d(s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1);
}

cv::Vec2d Apply(const cv::Matx33d& T, const cv::Point2d& p) {
  const cv::Vec3d q = T * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

// H scaled to H(2, 2) = 1, or nullopt when that entry vanishes or an entry
// is not finite.
std::optional<cv::Matx33d> Normalised(const cv::Matx33d& H) {
  if (!(std::abs(H(2, 2)) > 1e-12)) return std::nullopt;
  cv::Matx33d out = H * (1.0 / H(2, 2));
  for (double v : out.val) {
    if (!std::isfinite(v)) return std::nullopt;
  }
  return out;
}

bool MapsFinite(const cv::Matx33d& H, const std::vector<cv::Point2d>& src) {
  for (const cv::Point2d& p : src) {
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
    if (!(std::abs(q[2]) > 1e-12)) return false;
  }
  return true;
}

}  // namespace

std::optional<cv::Matx33d> NormalizedDlt(const std::vector<cv::Point2d>& src,
                                         const std::vector<cv::Point2d>& dst) {
  if (src.size() < 4 || src.size() != dst.size()) return std::nullopt;
  const std::optional<cv::Matx33d> T = Normalization(src), Tp = Normalization(dst);
  if (!T || !Tp) return std::nullopt;
  const int n = static_cast<int>(src.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 9);
  for (int i = 0; i < n; ++i) {
    const cv::Vec2d x = Apply(*T, src[i]), xp = Apply(*Tp, dst[i]);
    // Hartley & Zisserman eq. (4.3) with w = w' = 1: the rows
    // [0^T, -x^T, y' x^T] and [x^T, 0^T, -x' x^T].
    const double X[3] = {x[0], x[1], 1.0};
    for (int k = 0; k < 3; ++k) {
      A(2 * i, 3 + k) = -X[k];
      A(2 * i, 6 + k) = xp[1] * X[k];
      A(2 * i + 1, k) = X[k];
      A(2 * i + 1, 6 + k) = -xp[0] * X[k];
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  // Four points in general position leave a one-dimensional null space;
  // more null directions (three collinear of four, all collinear) do not
  // determine H.
  if (sv.size() >= 8 && !(sv(7) > 1e-9 * sv(0))) return std::nullopt;
  const Eigen::VectorXd h = svd.matrixV().col(8);
  const cv::Matx33d Hn(h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8));
  const std::optional<cv::Matx33d> H = Normalised(Tp->inv() * Hn * *T);
  if (!H || !MapsFinite(*H, src)) return std::nullopt;
  return H;
}

double TransferRmsPx(const cv::Matx33d& H, const std::vector<cv::Point2d>& src,
                     const std::vector<cv::Point2d>& dst) {
  if (src.empty() || src.size() != dst.size()) return 0.0;
  double sum = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const cv::Vec2d q = Apply(H, src[i]);
    sum += (q[0] - dst[i].x) * (q[0] - dst[i].x) + (q[1] - dst[i].y) * (q[1] - dst[i].y);
  }
  return std::sqrt(sum / static_cast<double>(src.size()));
}

std::optional<cv::Matx33d> RefineHomographyLm(const cv::Matx33d& H0,
                                              const std::vector<cv::Point2d>& src,
                                              const std::vector<cv::Point2d>& dst,
                                              const HomographyLmOptions& options) {
  if (src.size() < 4 || src.size() != dst.size()) return std::nullopt;
  std::optional<cv::Matx33d> start = Normalised(H0);
  if (!start || !MapsFinite(*start, src)) return std::nullopt;
  using Vec8 = Eigen::Matrix<double, 8, 1>;
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  const auto to_h = [](const Vec8& p) {
    return cv::Matx33d(p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7), 1.0);
  };
  Vec8 p;
  for (int k = 0; k < 8; ++k) p(k) = start->val[k];
  double cost = std::pow(TransferRmsPx(*start, src, dst), 2);
  double lambda = 1e-3;
  for (int it = 0; it < options.max_iterations; ++it) {
    // Normal equations of the residuals r = pi(H x) - x' with Jacobian
    // d(u, v)/d(h00..h21) for u = a / w, v = b / w.
    Mat8 JtJ = Mat8::Zero();
    Vec8 Jtr = Vec8::Zero();
    const cv::Matx33d H = to_h(p);
    for (std::size_t i = 0; i < src.size(); ++i) {
      const double x = src[i].x, y = src[i].y;
      const double a = H(0, 0) * x + H(0, 1) * y + H(0, 2);
      const double b = H(1, 0) * x + H(1, 1) * y + H(1, 2);
      const double w = H(2, 0) * x + H(2, 1) * y + 1.0;
      const double u = a / w, v = b / w;
      Eigen::Matrix<double, 2, 8> J;
      J << x / w, y / w, 1 / w, 0, 0, 0, -u * x / w, -u * y / w,  //
          0, 0, 0, x / w, y / w, 1 / w, -v * x / w, -v * y / w;
      const Eigen::Vector2d r(u - dst[i].x, v - dst[i].y);
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Mat8 damped = JtJ;
      damped.diagonal() *= 1.0 + lambda;
      const Vec8 step = damped.ldlt().solve(-Jtr);
      const Vec8 candidate = p + step;
      const cv::Matx33d Hc = to_h(candidate);
      if (!MapsFinite(Hc, src)) {
        lambda *= 10;
        continue;
      }
      const double c = std::pow(TransferRmsPx(Hc, src, dst), 2);
      if (std::isfinite(c) && c <= cost) {
        const double change = cost - c;
        p = candidate;
        improved = true;
        lambda = std::max(lambda / 10, 1e-12);
        if (change <= options.relative_tolerance * std::max(cost, 1e-300)) {
          cost = c;
          return Normalised(to_h(p));
        }
        cost = c;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return Normalised(to_h(p));
}

}  // namespace uavtb::perception
