// Shared pieces of the photometric and lens injector tests: a flat frame from
// a 60 degree, 640 x 480 camera, one injector applied outside a chain, and
// exact image comparison.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "support/images.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"

namespace uavtb::render {

inline constexpr int kWidth = 640, kHeight = 480;

// A flat frame from a 60 degree, 640 x 480 camera.
inline Frame FlatFrame(int value, int type = CV_8UC3) {
  Frame f;
  f.camera = "follower/nose";
  f.image = cv::Mat(kHeight, kWidth, type, cv::Scalar::all(value));
  f.camera_model = CameraModel::FromFovy(60, kWidth, kHeight);
  return f;
}

// Applies one injector, outside a chain, to a deep copy of `frame`; returns
// the frame (camera model included) and appends to *record.
inline Frame ApplyTo(Injector& injector, Frame frame,
                     std::vector<InjectionRecord>* record = nullptr, std::uint64_t seed = 1) {
  frame.image = frame.image.clone();  // Frame copies share pixels
  Rng rng(seed, "inject." + injector.name(), frame.camera);
  InjectContext ctx{rng, nullptr, record};
  injector.Apply(frame, ctx);
  return frame;
}

inline cv::Mat Apply(Injector& injector, const Frame& frame) {
  return ApplyTo(injector, frame).image;
}

using uavtb::testing::SameImage;

}  // namespace uavtb::render
