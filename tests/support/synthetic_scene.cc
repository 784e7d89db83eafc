#include "support/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace uavtb::perception::testing {

cv::Mat SkyGroundImage(int width, int height, int horizon_row) {
  cv::Mat img(height, width, CV_8UC3);
  const cv::Vec3d sky_top(225, 170, 120), sky_horizon(215, 210, 205);  // BGR
  const cv::Vec3b ground[4] = {{60, 125, 70}, {70, 90, 120}, {110, 110, 110}, {80, 140, 95}};
  for (int r = 0; r < height; ++r) {
    auto* row = img.ptr<cv::Vec3b>(r);
    for (int c = 0; c < width; ++c) {
      if (r < horizon_row) {
        const double t = static_cast<double>(r) / std::max(horizon_row, 1);
        const cv::Vec3d px = sky_top * (1 - t) + sky_horizon * t;
        row[c] = cv::Vec3b(cv::saturate_cast<uchar>(px[0]), cv::saturate_cast<uchar>(px[1]),
                           cv::saturate_cast<uchar>(px[2]));
      } else {
        // Checker squares shrink towards the horizon like a receding ground.
        const int size = 4 + (r - horizon_row) / 4;
        const int k = ((c / size) + ((r - horizon_row) / std::max(size / 2, 1))) % 4;
        row[c] = ground[k];
      }
    }
  }
  return img;
}

void AddStructures(cv::Mat& bgr, int horizon_row) {
  const int h = horizon_row;
  cv::rectangle(bgr, cv::Rect(40, h - 60, 50, 80), cv::Scalar(150, 150, 150), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(120, h - 35, 70, 55), cv::Scalar(240, 240, 240), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(420, h - 45, 60, 65), cv::Scalar(85, 110, 150), cv::FILLED);
  // A roof in a dull reddish brown: hue in the livery's band, low saturation.
  const cv::Point roof[3] = {{415, h - 45}, {450, h - 70}, {485, h - 45}};
  cv::fillConvexPoly(bgr, roof, 3, cv::Scalar(85, 100, 150), cv::LINE_AA);
  cv::rectangle(bgr, cv::Rect(540, h - 20, 30, 40), cv::Scalar(55, 70, 95), cv::FILLED);
}

void PaintAreaSampled(cv::Mat& bgr, const cv::Rect2d& bounds,
                      const std::function<bool(double, double)>& inside, const cv::Vec3b& colour,
                      int n) {
  const int c0 = std::max(0, static_cast<int>(std::floor(bounds.x + 0.5)));
  const int r0 = std::max(0, static_cast<int>(std::floor(bounds.y + 0.5)));
  const int c1 = std::min(bgr.cols - 1, static_cast<int>(std::ceil(bounds.br().x - 0.5)));
  const int r1 = std::min(bgr.rows - 1, static_cast<int>(std::ceil(bounds.br().y - 0.5)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      int hits = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          hits += inside(c - 0.5 + (j + 0.5) / n, r - 0.5 + (i + 0.5) / n) ? 1 : 0;
        }
      }
      if (hits == 0) continue;
      const double a = static_cast<double>(hits) / (n * n);
      cv::Vec3b& px = bgr.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uchar>(a * colour[k] + (1 - a) * px[k]);
    }
  }
}

void PaintDisc(cv::Mat& bgr, const Vec2& centre_px, double diameter_px, const cv::Vec3b& colour) {
  const double r = 0.5 * diameter_px;
  const cv::Rect2d bounds(centre_px.x() - r, centre_px.y() - r, 2 * r, 2 * r);
  PaintAreaSampled(
      bgr, bounds,
      [&](double u, double v) {
        const double du = u - centre_px.x(), dv = v - centre_px.y();
        return du * du + dv * dv <= r * r;
      },
      colour, 16);
}

void PaintQuadFromBehind(cv::Mat& bgr, const Vec2& centre_px, double span_px,
                         const cv::Vec3b& colour) {
  // Proportions of the testbed quadrotor: rotor radius 0.127 m, span 0.572 m;
  // seen ~15° from above a disc is an ellipse with a 0.26 vertical ratio.
  const double rotor_r = span_px * 0.127 / 0.572;
  const double rotor_ry = std::max(0.26 * rotor_r, 0.6);
  const double axis_u = 0.5 * span_px - rotor_r;  // lateral offset of the rotor axes
  const double arm_h = std::max(0.035 * span_px, 0.5);
  const double body_w = 0.2 * span_px, body_h = 0.12 * span_px;
  const double u0 = centre_px.x(), v0 = centre_px.y();
  auto inside = [&](double u, double v) {
    for (double side : {-1.0, 1.0}) {
      const double du = (u - (u0 + side * axis_u)) / rotor_r, dv = (v - v0) / rotor_ry;
      if (du * du + dv * dv <= 1.0) return true;
    }
    if (std::abs(u - u0) <= axis_u && std::abs(v - (v0 + rotor_ry)) <= arm_h) return true;
    return std::abs(u - u0) <= 0.5 * body_w && v >= v0 && v <= v0 + rotor_ry + body_h;
  };
  const cv::Rect2d bounds(u0 - 0.5 * span_px, v0 - rotor_ry, span_px, 2 * rotor_ry + body_h + 1);
  PaintAreaSampled(bgr, bounds, inside, colour, 16);
}

}  // namespace uavtb::perception::testing
