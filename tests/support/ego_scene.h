// Synthetic grey aerial frames seen by a moving camera, for the stabiliser
// and background-subtraction tests: a seeded texture larger than the frame
// (blurred noise at two scales plus flat "buildings"), frames cut from it
// through known homographies, sensor noise and painted objects.
//
// Pixel convention as stabilize/stabilizer.h: (0, 0) is the centre of the
// top-left pixel; a frame at offset o shows texture pixel x + o at pixel x.
#pragma once

#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "uavtb/core/rng.h"

namespace uavtb::perception::testing {

constexpr int kFrameWidth = 640, kFrameHeight = 480;
// The texture extends this far beyond the frame on every side, so warped
// frames have real content at their borders.
constexpr int kTextureMargin = 96;

// Smooth random relief (noise blurred at ~8 px and ~2 px) with a few dozen
// flat rectangles of random grey (roofs, fields): corners everywhere, grey
// levels within [20, 235].
inline cv::Mat AerialTexture(std::uint64_t seed, int width = kFrameWidth + 2 * kTextureMargin,
                             int height = kFrameHeight + 2 * kTextureMargin) {
  Rng rng(seed, "test.ego_scene", "texture");
  cv::Mat coarse(height, width, CV_32F), fine(height, width, CV_32F);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      coarse.at<float>(r, c) = static_cast<float>(rng.Uniform(-1, 1));
      fine.at<float>(r, c) = static_cast<float>(rng.Uniform(-1, 1));
    }
  }
  const auto blurred_to_std = [](cv::Mat& noise, double sigma_px, double std_grey) {
    cv::GaussianBlur(noise, noise, cv::Size(), sigma_px);
    cv::Scalar mean, stddev;
    cv::meanStdDev(noise, mean, stddev);
    noise = (noise - mean[0]) * (std_grey / stddev[0]);
  };
  blurred_to_std(coarse, 8.0, 35.0);
  blurred_to_std(fine, 2.0, 12.0);
  cv::Mat relief = 128.0f + coarse + fine;
  for (int i = 0; i < 40; ++i) {
    const int w = static_cast<int>(rng.UniformInt(12, 60));
    const int h = static_cast<int>(rng.UniformInt(12, 60));
    const cv::Rect box(static_cast<int>(rng.UniformInt(0, width - w)),
                       static_cast<int>(rng.UniformInt(0, height - h)), w, h);
    relief(box).setTo(static_cast<float>(rng.UniformInt(40, 215)));
  }
  cv::Mat texture;
  relief.convertTo(texture, CV_8U);
  cv::GaussianBlur(texture, texture, cv::Size(), 0.7);  // the camera's optics
  cv::max(texture, 20, texture);
  cv::min(texture, 235, texture);
  return texture;
}

inline cv::Matx33d Translation(double dx, double dy) {
  return cv::Matx33d(1, 0, dx, 0, 1, dy, 0, 0, 1);
}

// The frame seen through H_frame_ref: frame pixel x shows what pixel x of the
// reference frame (the texture at offset kTextureMargin) shows at H^-1 x.
// Bilinear, as a renderer's texture sampling.
inline cv::Mat FrameThrough(const cv::Mat& texture, const cv::Matx33d& H_frame_ref,
                            cv::Size size = cv::Size(kFrameWidth, kFrameHeight)) {
  cv::Mat frame;
  const cv::Matx33d H_frame_texture = H_frame_ref * Translation(-kTextureMargin, -kTextureMargin);
  cv::warpPerspective(texture, frame, H_frame_texture, size, cv::INTER_LINEAR,
                      cv::BORDER_REFLECT_101);
  return frame;
}

// A homography about the frame centre: rotation by angle_deg, uniform scale,
// then a translation (pixels) and perspective terms (g, h) in the last row.
inline cv::Matx33d AboutCentre(double angle_deg, double scale, double dx, double dy, double g = 0,
                               double h = 0) {
  const double cx = (kFrameWidth - 1) / 2.0, cy = (kFrameHeight - 1) / 2.0;
  const double a = angle_deg * CV_PI / 180.0;
  const cv::Matx33d similarity(scale * std::cos(a), -scale * std::sin(a), 0, scale * std::sin(a),
                               scale * std::cos(a), 0, 0, 0, 1);
  const cv::Matx33d perspective(1, 0, 0, 0, 1, 0, g, h, 1);
  return Translation(cx + dx, cy + dy) * perspective * similarity * Translation(-cx, -cy);
}

// The frame with seeded Gaussian sensor noise of standard deviation sigma.
inline cv::Mat Noisy(const cv::Mat& clean, double sigma, Rng& rng) {
  cv::Mat out(clean.size(), CV_8UC1);
  for (int r = 0; r < clean.rows; ++r) {
    for (int c = 0; c < clean.cols; ++c) {
      out.at<uchar>(r, c) = cv::saturate_cast<uchar>(clean.at<uchar>(r, c) + rng.Normal(0, sigma));
    }
  }
  return out;
}

// Paints an object over `region`: the texture under it shifted by 90 grey
// levels (up where dark, down where bright), far from the background there.
inline void PaintObject(cv::Mat region) {
  for (auto it = region.begin<uchar>(); it != region.end<uchar>(); ++it) {
    *it = static_cast<uchar>(*it < 128 ? *it + 90 : *it - 90);
  }
}

}  // namespace uavtb::perception::testing
