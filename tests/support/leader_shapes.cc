#include "support/leader_shapes.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace uavtb::perception::test {
namespace {

constexpr int kShiftBits = 4;  // sub-pixel vertices for cv::fillPoly
constexpr double kSubpixel = 1 << kShiftBits;

// Fills a polygon given in units of `unit_px` about `centre`.
void FillUnits(cv::Mat& mask, const std::vector<cv::Point2d>& poly, cv::Point2d centre,
               double unit_px) {
  std::vector<cv::Point> pts;
  for (const cv::Point2d& p : poly) {
    pts.emplace_back(static_cast<int>(std::lround((centre.x + p.x * unit_px) * kSubpixel)),
                     static_cast<int>(std::lround((centre.y + p.y * unit_px) * kSubpixel)));
  }
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255), cv::LINE_8,
               kShiftBits);
}

// A half outline (x >= 0, listed from the nose at the top to the tail)
// closed by its mirror image about x = 0.
std::vector<cv::Point2d> Mirrored(const std::vector<cv::Point2d>& half) {
  std::vector<cv::Point2d> poly(half);
  for (auto it = half.rbegin(); it != half.rend(); ++it) poly.emplace_back(-it->x, it->y);
  return poly;
}

cv::Matx33d Rotation(const PoseAngles& a) {
  const double y = a.yaw_deg * std::numbers::pi / 180, p = a.pitch_deg * std::numbers::pi / 180,
               r = a.roll_deg * std::numbers::pi / 180;
  const cv::Matx33d rz(std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1);
  const cv::Matx33d ry(std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p));
  const cv::Matx33d rx(1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r));
  return rz * ry * rx;
}

}  // namespace

cv::Mat DrawShape(Shape shape, int size, double span_px) {
  cv::Mat mask = cv::Mat::zeros(size, size, CV_8UC1);
  const cv::Point2d c(size / 2.0, size / 2.0);
  const double u = span_px;  // the shapes are drawn in units of their span
  switch (shape) {
    case Shape::kAirliner:  // plan view, nose up: fuselage, swept wing, tailplane
      FillUnits(mask,
                Mirrored({{0.02, -0.5},
                          {0.04, -0.42},
                          {0.04, -0.1},
                          {0.5, 0.12},
                          {0.5, 0.16},
                          {0.04, 0.08},
                          {0.04, 0.3},
                          {0.18, 0.4},
                          {0.18, 0.44},
                          {0.0, 0.42}}),
                c, u);
      break;
    case Shape::kDelta:  // delta wing with a short nose
      FillUnits(mask, Mirrored({{0.0, -0.5}, {0.05, -0.3}, {0.5, 0.3}, {0.45, 0.36}, {0.0, 0.3}}),
                c, u);
      break;
    case Shape::kQuadrotor:  // X frame: hub, two arms, four rotor discs
      for (const double sx : {-1.0, 1.0}) {
        FillUnits(mask,
                  {{-0.35 * sx, -0.38}, {-0.31 * sx, -0.38}, {0.35 * sx, 0.38}, {0.31 * sx, 0.38}},
                  c, u);
        for (const double sy : {-1.0, 1.0}) {
          cv::circle(mask, c + cv::Point2d(0.33 * sx, 0.36 * sy) * u, static_cast<int>(0.14 * u),
                     cv::Scalar(255), cv::FILLED, cv::LINE_8);
        }
      }
      cv::rectangle(mask, cv::Rect2d(c.x - 0.1 * u, c.y - 0.08 * u, 0.2 * u, 0.22 * u),
                    cv::Scalar(255), cv::FILLED);
      break;
    case Shape::kFighter:  // long fuselage, small swept wings and tailplane
      FillUnits(mask,
                Mirrored({{0.0, -0.5},
                          {0.04, -0.36},
                          {0.05, -0.05},
                          {0.3, 0.18},
                          {0.3, 0.24},
                          {0.05, 0.2},
                          {0.05, 0.36},
                          {0.14, 0.46},
                          {0.14, 0.5},
                          {0.0, 0.48}}),
                c, u);
      break;
    case Shape::kEllipse:
      cv::ellipse(mask, cv::Point(c),
                  cv::Size(static_cast<int>(0.5 * u), static_cast<int>(0.2 * u)), 20, 0, 360,
                  cv::Scalar(255), cv::FILLED);
      break;
  }
  return mask;
}

cv::Mat RotateScale(const cv::Mat& mask, double angle_deg, double scale) {
  const cv::Point2f centre((mask.cols - 1) / 2.0f, (mask.rows - 1) / 2.0f);
  const cv::Mat m = cv::getRotationMatrix2D(centre, angle_deg, scale);
  cv::Mat warped;
  cv::warpAffine(mask, warped, m, mask.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::threshold(warped, warped, 127, 255, cv::THRESH_BINARY);
  return warped;
}

cv::Mat EdgeNoise(const cv::Mat& mask, int band_px, double p, Rng& rng) {
  cv::Mat band;
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * band_px + 1, 2 * band_px + 1));
  cv::morphologyEx(mask, band, cv::MORPH_GRADIENT, kernel);
  cv::Mat noisy = mask.clone();
  for (int r = 0; r < mask.rows; ++r) {
    for (int c = 0; c < mask.cols; ++c) {
      if (band.at<uint8_t>(r, c) && rng.Bernoulli(p)) {
        noisy.at<uint8_t>(r, c) = noisy.at<uint8_t>(r, c) ? 0 : 255;
      }
    }
  }
  return noisy;
}

cv::Mat ProjectAirframe(const PoseAngles& angles, int size, double px_per_unit) {
  // Plates in body coordinates (x nose, y right wing, z down).
  const std::vector<std::vector<cv::Vec3d>> plates = {
      {{0.5, -0.04, 0}, {0.5, 0.04, 0}, {-0.5, 0.04, 0}, {-0.5, -0.04, 0}},  // fuselage top
      {{0.5, 0, -0.04}, {0.5, 0, 0.05}, {-0.5, 0, 0.03}, {-0.5, 0, -0.03}},  // fuselage side
      {{0.12, 0, 0},
       {-0.1, 0.5, 0},
       {-0.22, 0.5, 0},
       {-0.1, 0, 0},  // wing
       {-0.22, -0.5, 0},
       {-0.1, -0.5, 0}},
      {{-0.36, 0, 0},
       {-0.46, 0.18, 0},
       {-0.52, 0.18, 0},
       {-0.5, 0, 0},  // tailplane
       {-0.52, -0.18, 0},
       {-0.46, -0.18, 0}},
      {{-0.34, 0, 0}, {-0.5, 0, -0.22}, {-0.56, 0, -0.22}, {-0.5, 0, 0}},  // fin
  };
  const cv::Matx33d R = Rotation(angles);
  cv::Mat mask = cv::Mat::zeros(size, size, CV_8UC1);
  const cv::Point2d c(size / 2.0, size / 2.0);
  for (const std::vector<cv::Vec3d>& plate : plates) {
    std::vector<cv::Point2d> projected;
    for (const cv::Vec3d& p : plate) {
      const cv::Vec3d w = R * p;
      projected.emplace_back(w[0], w[1]);
    }
    FillUnits(mask, projected, c, px_per_unit);
  }
  return mask;
}

cv::Mat Texture(int size, uint64_t seed) {
  Rng rng(seed, "test.leader", "texture");
  cv::Mat image(size, size, CV_8UC1, cv::Scalar(128));
  for (int k = 0; k < 60; ++k) {
    const cv::Point p(static_cast<int>(rng.UniformInt(0, size - 1)),
                      static_cast<int>(rng.UniformInt(0, size - 1)));
    const cv::Scalar grey(static_cast<double>(rng.UniformInt(0, 255)));
    const int extent = static_cast<int>(rng.UniformInt(4, size / 6));
    switch (rng.UniformInt(0, 2)) {
      case 0:
        cv::circle(image, p, extent, grey, cv::FILLED);
        break;
      case 1:
        cv::rectangle(image, cv::Rect(p.x, p.y, extent, extent * 2 / 3 + 2), grey, cv::FILLED);
        break;
      default:
        cv::line(image, p, p + cv::Point(extent * 2, extent), grey, 3);
        break;
    }
  }
  return image;
}

}  // namespace uavtb::perception::test
