// Shared pieces of the sensor, occlusion and timing injector tests: flat
// frames, a harness that feeds one injector from its own stream, exact image
// comparison, and synthetic segmentations with their ground truth and scene.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/images.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/inject/injector.h"

namespace uavtb::render {

inline const std::string kCamera = "follower/nose";

inline Frame Flat(int value, cv::Size size = {512, 512}, int type = CV_8UC3) {
  Frame f;
  f.camera = kCamera;
  f.image = cv::Mat(size, type, cv::Scalar::all(value));
  return f;
}

// One injector outside a chain, fed frame after frame from its own stream.
class Harness {
 public:
  explicit Harness(std::unique_ptr<Injector> injector, std::uint64_t seed = 1)
      : injector_(std::move(injector)), rng_(seed, "inject." + injector_->name(), kCamera) {}
  // Applies to a deep copy of `in` (Frame copies share pixels).
  Frame Apply(const Frame& in, const GroundTruth* truth = nullptr) {
    Frame f = in;
    f.image = in.image.clone();
    record_.clear();
    InjectContext ctx{rng_, truth, &record_};
    injector_->Apply(f, ctx);
    return f;
  }
  const std::vector<InjectionRecord>& record() const { return record_; }
  double Param(const std::string& key) const {
    if (record_.size() != 1) {
      ADD_FAILURE() << "expected one record, got " << record_.size();
      return NAN;
    }
    for (const InjectedParam& p : record_[0].params) {
      if (p.name == key) return p.value;
    }
    ADD_FAILURE() << "no param " << key;
    return NAN;
  }
  Injector& injector() { return *injector_; }

 private:
  std::unique_ptr<Injector> injector_;
  Rng rng_;
  std::vector<InjectionRecord> record_;
};

using uavtb::testing::SameImage;

// CV_8UC1 mask of the pixels whose every channel equals `value`.
inline cv::Mat AllChannels(const cv::Mat& image, int value) {
  cv::Mat eq;
  cv::compare(image.reshape(1, image.rows * image.cols), value, eq, cv::CMP_EQ);
  cv::reduce(eq, eq, 1, cv::REDUCE_MIN);
  return eq.reshape(1, image.rows);
}

// Synthetic segmentations: label 1 is the target, label 2 a neighbour that
// must never count as the target.
inline cv::Mat Shape(int which) {
  cv::Mat id(360, 480, CV_16UC1, cv::Scalar(0));
  cv::rectangle(id, cv::Rect(330, 200, 40, 40), cv::Scalar(2), cv::FILLED);
  switch (which) {
    case 0:
      cv::circle(id, {300, 240}, 40, cv::Scalar(1), cv::FILLED);
      break;
    case 1:
      cv::circle(id, {300, 240}, 60, cv::Scalar(1), 10);
      break;
    case 2:
      cv::line(id, {100, 100}, {400, 350}, cv::Scalar(1), 3);
      break;
    case 3:
      cv::rectangle(id, cv::Rect(300, 230, 12, 12), cv::Scalar(1), cv::FILLED);
      break;
    default:
      cv::rectangle(id, cv::Rect(250, 150, 20, 100), cv::Scalar(1), cv::FILLED);
      cv::rectangle(id, cv::Rect(250, 230, 80, 20), cv::Scalar(1), cv::FILLED);
  }
  return id;
}

inline GroundTruth Truth(const cv::Mat& object_id) {
  GroundTruth t;
  t.object_id = object_id;
  ObjectLabel other, leader;
  other.label_id = 2;
  other.name = "other";
  other.in_view = true;
  leader.label_id = 1;
  leader.name = "leader";
  const cv::Mat mask = object_id == 1;
  leader.visible_px = cv::countNonZero(mask);
  leader.in_view = leader.visible_px > 0;
  if (leader.in_view) leader.box = cv::boundingRect(mask);
  t.labels = {other, leader};
  return t;
}

// Object pixels 200, the neighbour 90, background 120: none is the occluder's 0.
inline Frame Scene(const cv::Mat& object_id, int type = CV_8UC3) {
  Frame f = Flat(120, object_id.size(), type);
  f.image.setTo(cv::Scalar::all(200), object_id == 1);
  f.image.setTo(cv::Scalar::all(90), object_id == 2);
  return f;
}

}  // namespace uavtb::render
