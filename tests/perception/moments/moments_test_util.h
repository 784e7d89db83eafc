// Shared pieces of the image-moment tests: a polygon rasteriser and the test
// silhouette, ellipses and disks, a multi-blob scene, and error measures.
//
// The rotation and scale tests draw one asymmetric, non-convex polygon (~300
// px across) analytically: each pixel's value is its covered area, exact
// along each of 8 sub-rows per pixel, quantised to 0..255 (kGrey). On a
// binary mask of the same polygon the outline moves by up to half a pixel
// with the rotation, which shifts the weakest Zernike magnitudes by ~2 %
// (measured 1.9e-2) and Hu's h5..h7 by ~7 %; area sampling brings that down
// to the 8-bit quantisation and the midpoint rule's error on boundary pixels,
// 2.6e-4 at worst, so the 1e-3 requirement can hold for every magnitude.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/core/frames.h"
#include "uavtb/core/types.h"

namespace uavtb::perception {

// Scanline rasteriser for a polygon in pixel coordinates (pixel (c, r) is the
// point (c, r)). sub_rows = 0: binary, a pixel is on when its centre is inside
// (even-odd rule). sub_rows > 0: grey, 255 x the covered area, exact in x and
// sampled on sub_rows rows per pixel.
inline cv::Mat Rasterise(const std::vector<Vec2>& poly, cv::Size size, int sub_rows) {
  cv::Mat coverage = cv::Mat::zeros(size, CV_64F);
  cv::Mat binary = cv::Mat::zeros(size, CV_8UC1);
  const int rows_per_px = std::max(sub_rows, 1);
  std::vector<double> xs;
  for (int r = 0; r < size.height; ++r) {
    for (int k = 0; k < rows_per_px; ++k) {
      const double y = sub_rows == 0 ? r : r - 0.5 + (k + 0.5) / sub_rows;
      xs.clear();
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2& p = poly[i];
        const Vec2& q = poly[(i + 1) % poly.size()];
        if ((p.y() <= y) != (q.y() <= y)) {
          xs.push_back(p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
        }
      }
      std::sort(xs.begin(), xs.end());
      for (size_t i = 0; i + 1 < xs.size(); i += 2) {
        const double x0 = std::clamp(xs[i], -0.5, size.width - 0.5);
        const double x1 = std::clamp(xs[i + 1], -0.5, size.width - 0.5);
        if (sub_rows == 0) {
          for (int c = static_cast<int>(std::ceil(x0)); c < std::ceil(x1); ++c) {
            binary.at<uint8_t>(r, c) = 255;
          }
          continue;
        }
        for (int c = static_cast<int>(std::floor(x0 + 0.5));
             c <= std::floor(x1 + 0.5) && c < size.width; ++c) {
          const double covered = std::min(x1, c + 0.5) - std::max(x0, c - 0.5);
          if (covered > 0) coverage.at<double>(r, c) += covered / sub_rows;
        }
      }
    }
  }
  if (sub_rows == 0) return binary;
  cv::Mat grey;
  coverage.convertTo(grey, CV_8UC1, 255.0);
  return grey;
}

// The test silhouette, ~290 x 260 px, in a frame with v up; no symmetry.
inline std::vector<Vec2> Silhouette() {
  return {{-150, 10}, {-60, 30}, {-20, 110}, {10, 120},   {15, 35},   {120, 40},  {140, 5},
          {110, -30}, {20, -40}, {0, -140},  {-25, -135}, {-40, -35}, {-140, -15}};
}

// The silhouette scaled, rotated by alpha counter-clockwise as seen in the
// image, and centred at (cx, cy).
inline std::vector<Vec2> Place(const std::vector<Vec2>& shape, double alpha_deg, double scale,
                               double cx, double cy) {
  const double c = std::cos(DegToRad(alpha_deg)), s = std::sin(DegToRad(alpha_deg));
  std::vector<Vec2> out;
  for (const Vec2& p : shape) {
    const Vec2 q = scale * p;
    out.emplace_back(cx + c * q.x() - s * q.y(), cy - (s * q.x() + c * q.y()));
  }
  return out;
}

inline constexpr int kSubRows = 8;
inline const cv::Size kCanvas(480, 480);

inline cv::Mat SilhouetteImage(double alpha_deg, double scale = 1.0, int sub_rows = kSubRows) {
  return Rasterise(Place(Silhouette(), alpha_deg, scale, 240.3, 239.7), kCanvas, sub_rows);
}

// Angles that land the outline on different pixel phases.
inline const std::vector<double> kAngles = {7, 17, 45, 103, 200, 311};

// A filled ellipse (pixel centres inside), major semi-axis a along alpha
// (counter-clockwise as seen in the image), minor semi-axis b.
inline cv::Mat Ellipse(cv::Size size, Vec2 centre, double a, double b, double alpha_deg) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  const double c = std::cos(DegToRad(alpha_deg)), s = std::sin(DegToRad(alpha_deg));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double dx = x - centre.x(), dv = centre.y() - y;  // v up
      const double along = c * dx + s * dv, across = -s * dx + c * dv;
      if ((along / a) * (along / a) + (across / b) * (across / b) <= 1) mask.at<uint8_t>(y, x) = 1;
    }
  }
  return mask;
}

inline cv::Mat Disk(cv::Size size, Vec2 centre, double radius) {
  return Ellipse(size, centre, radius, radius, 0);
}

// |a - b| <= tol * |b|, with the relative error in the failure message.
inline ::testing::AssertionResult RelNear(double a, double b, double tol) {
  const double rel = std::abs(a - b) / std::abs(b);
  if (rel <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a << " vs " << b << ": relative error " << rel << " > " << tol;
}

inline double MaxRelativeChange(const std::vector<double>& v, const std::vector<double>& ref,
                                const std::vector<size_t>& skip = {}) {
  double worst = 0;
  for (size_t j = 0; j < v.size(); ++j) {
    if (std::find(skip.begin(), skip.end(), j) != skip.end()) continue;
    worst = std::max(worst, std::abs(v[j] - ref[j]) / std::abs(ref[j]));
  }
  return worst;
}

// A mask with several blobs of different "on" values, width not a multiple of
// 8 (the scan's tail), objects touching the borders.
inline cv::Mat Scene(bool grey) {
  cv::Mat img = cv::Mat::zeros(479, 637, CV_8UC1);
  cv::ellipse(img, cv::Point(200, 150), cv::Size(90, 40), 25, 0, 360, cv::Scalar(grey ? 180 : 255),
              cv::FILLED);
  const std::vector<cv::Point> tri = {{400, 300}, {636, 420}, {450, 478}};
  cv::fillConvexPoly(img, tri, cv::Scalar(grey ? 77 : 1));
  cv::rectangle(img, cv::Rect(0, 0, 13, 7), cv::Scalar(grey ? 3 : 9), cv::FILLED);
  cv::circle(img, cv::Point(500, 60), 30, cv::Scalar(grey ? 255 : 200), cv::FILLED);
  return img;
}

}  // namespace uavtb::perception
