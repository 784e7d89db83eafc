// Synthetic colour frames for the leader_moments pipeline tests: a sky
// gradient over an aerial texture (the ground, below a horizon row), cut
// from a larger canvas so the camera can pan, and a leader silhouette drawn
// with exact area coverage (8 x 8 supersampling) where the test puts it.
// The leader stays wherever the test draws it: a follower in formation sees
// its leader still while the background moves.
#pragma once

#include <opencv2/imgproc.hpp>

#include "support/ego_scene.h"
#include "uavtb/core/frames.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/frame.h"

namespace uavtb::perception::testing {

// A stylised multirotor seen from behind: arms, a body and two legs; at
// scale 1 it is 40 px wide and 15 px high.
inline void DrawHexaMask(cv::Mat& canvas, const cv::Point2d& centre, double scale, int ss) {
  const auto P = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((centre.x + scale * x) * ss)),
                     static_cast<int>(std::lround((centre.y + scale * y) * ss)));
  };
  cv::rectangle(canvas, P(-20, -1.5), P(20, 1.5), cv::Scalar(255), cv::FILLED);
  cv::rectangle(canvas, P(-20, -4), P(-12, -1.5), cv::Scalar(255), cv::FILLED);
  cv::rectangle(canvas, P(12, -4), P(20, -1.5), cv::Scalar(255), cv::FILLED);
  cv::circle(canvas, P(0, 1), static_cast<int>(5 * scale * ss), cv::Scalar(255), cv::FILLED);
  cv::rectangle(canvas, P(-7, 4), P(-5, 11), cv::Scalar(255), cv::FILLED);
  cv::rectangle(canvas, P(5, 4), P(7, 11), cv::Scalar(255), cv::FILLED);
}

// Another shape of about the same size (a wide T), for identification.
inline void DrawTeeMask(cv::Mat& canvas, const cv::Point2d& centre, double scale, int ss) {
  const auto P = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((centre.x + scale * x) * ss)),
                     static_cast<int>(std::lround((centre.y + scale * y) * ss)));
  };
  cv::rectangle(canvas, P(-18, -8), P(18, -2), cv::Scalar(255), cv::FILLED);
  cv::rectangle(canvas, P(-3, -2), P(3, 9), cv::Scalar(255), cv::FILLED);
}

enum class Shape { kHexa, kTee };

class LeaderScene {
 public:
  static constexpr int kHorizonRow = 300;
  explicit LeaderScene(std::uint64_t seed = 3) {
    const cv::Mat ground = AerialTexture(seed);
    canvas_.create(ground.size(), CV_8UC3);
    for (int r = 0; r < canvas_.rows; ++r) {
      const double sky_t = static_cast<double>(r) / canvas_.rows;
      for (int c = 0; c < canvas_.cols; ++c) {
        cv::Vec3b& px = canvas_.at<cv::Vec3b>(r, c);
        if (r < kHorizonRow + kTextureMargin) {
          px = cv::Vec3b(static_cast<uchar>(235 - 20 * sky_t), static_cast<uchar>(205 - 10 * sky_t),
                         static_cast<uchar>(160 + 20 * sky_t));  // BGR: light blue, paler down
        } else {
          const uchar g = ground.at<uchar>(r, c);
          px = cv::Vec3b(static_cast<uchar>(0.6 * g), g, static_cast<uchar>(0.8 * g));
        }
      }
    }
  }

  // The frame with the camera panned by `offset` pixels (the background
  // moves by -offset) and the leader at `centre`, scale `scale` (none when
  // scale <= 0), in BGR `colour`.
  cv::Mat Frame(const cv::Point& offset, const cv::Point2d& centre, double scale,
                Shape shape = Shape::kHexa, cv::Vec3b colour = cv::Vec3b(0, 90, 255)) const {
    cv::Mat frame = canvas_(cv::Rect(kTextureMargin + offset.x, kTextureMargin + offset.y,
                                     kFrameWidth, kFrameHeight))
                        .clone();
    if (scale <= 0) return frame;
    constexpr int kSs = 8;
    cv::Mat big = cv::Mat::zeros(kFrameHeight * kSs, kFrameWidth * kSs, CV_8UC1);
    // Pixel (i, j) covers [i - 0.5, i + 0.5]: shift by half a pixel.
    const cv::Point2d at(centre.x + 0.5, centre.y + 0.5);
    if (shape == Shape::kHexa) DrawHexaMask(big, at, scale, kSs);
    if (shape == Shape::kTee) DrawTeeMask(big, at, scale, kSs);
    cv::Mat coverage;
    cv::resize(big, coverage, frame.size(), 0, 0, cv::INTER_AREA);
    for (int r = 0; r < frame.rows; ++r) {
      for (int c = 0; c < frame.cols; ++c) {
        const double a = coverage.at<uchar>(r, c) / 255.0;
        if (a <= 0) continue;
        cv::Vec3b& px = frame.at<cv::Vec3b>(r, c);
        for (int k = 0; k < 3; ++k)
          px[k] = cv::saturate_cast<uchar>(a * colour[k] + (1 - a) * px[k]);
      }
    }
    return frame;
  }

  // The exact coverage area of the leader at `scale` (drawn alone).
  static double Area(double scale, Shape shape = Shape::kHexa) {
    constexpr int kSs = 8;
    cv::Mat big = cv::Mat::zeros(kFrameHeight * kSs, kFrameWidth * kSs, CV_8UC1);
    if (shape == Shape::kHexa) DrawHexaMask(big, {320, 240}, scale, kSs);
    if (shape == Shape::kTee) DrawTeeMask(big, {320, 240}, scale, kSs);
    return cv::countNonZero(big) / static_cast<double>(kSs * kSs);
  }

 private:
  cv::Mat canvas_;
};

inline render::CameraModel TestCamera() {
  return render::CameraModel::FromFovy(60, kFrameWidth, kFrameHeight);
}

inline render::Frame MakeFrame(cv::Mat image, Tick stamp) {
  render::Frame f;
  f.image = std::move(image);
  f.stamp = stamp;
  f.camera = "follower/nose";
  f.camera_model = TestCamera().SetMount(Vec3::Zero(), render::MountRotation(Vec3::Zero()));
  return f;
}

// The follower at the origin, level, facing +x: the camera's optical axis
// is world +x, so a point (d, 0, 0) projects to the principal point.
inline VehicleState Ego() {
  VehicleState s;
  s.q_world_body = Quat::Identity();
  return s;
}

}  // namespace uavtb::perception::testing
