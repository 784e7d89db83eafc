// Occlusion: the occluded fraction measured on the target's pixels for every
// shape, on the whole frame without a target, and a target not in view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <set>
#include <string>

#include "inject_sensor_test_util.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/occlusion.h"

namespace uavtb::render {
namespace {

// The rectangles of a record, painted into a mask.
cv::Mat RectMask(const Harness& h, cv::Size size) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  for (int k = 0;; ++k) {
    const std::string key = "rect" + std::to_string(k);
    const auto& params = h.record()[0].params;
    const bool present = std::any_of(params.begin(), params.end(),
                                     [&](const InjectedParam& p) { return p.name == key + "_x"; });
    if (!present) return mask;
    const cv::Rect r(static_cast<int>(h.Param(key + "_x")), static_cast<int>(h.Param(key + "_y")),
                     static_cast<int>(h.Param(key + "_w")), static_cast<int>(h.Param(key + "_h")));
    EXPECT_EQ(r & cv::Rect({}, size), r);
    mask(r).setTo(255);
  }
}

// Pixels that changed stay inside the rectangles, which are all the occluder.
void ExpectOnlyRectsPainted(const Harness& h, const Frame& in, const Frame& out) {
  const cv::Mat rects = RectMask(h, in.image.size());
  cv::Mat diff, changed;
  cv::absdiff(out.image, in.image, diff);
  cv::reduce(diff.reshape(1, static_cast<int>(in.image.total())), changed, 1, cv::REDUCE_MAX);
  EXPECT_EQ(cv::countNonZero(changed.reshape(1, in.image.rows) & ~rects), 0);
  EXPECT_EQ(cv::countNonZero(AllChannels(out.image, 0) & rects), cv::countNonZero(rects));
}

TEST(OcclusionTest, CoversTheDrawnFractionOfTheTargetForEveryShape) {
  for (int shape = 0; shape < 5; ++shape) {
    SCOPED_TRACE(::testing::Message() << "shape " << shape);
    const GroundTruth truth = Truth(Shape(shape));
    const Frame in = Scene(truth.object_id);
    const cv::Mat object = truth.object_id == 1, unpainted = ~AllChannels(in.image, 0);
    const double visible = cv::countNonZero(object);
    Harness occlusion(CreateOcclusion({.target = "leader"}), 10 + shape);
    std::set<double> sides;
    for (int draw = 0; draw < 200; ++draw) {
      const Frame out = occlusion.Apply(in, &truth);
      const double f = occlusion.Param("fraction");
      ASSERT_EQ(occlusion.Param("applied"), 1);
      EXPECT_GE(f, 0.05);
      EXPECT_LT(f, 0.5);
      const int hidden = cv::countNonZero(object & unpainted & AllChannels(out.image, 0));
      const double measured = hidden / visible;
      EXPECT_NEAR(measured, f, 0.02);
      EXPECT_EQ(hidden, std::llround(f * visible));  // exactly, as documented
      EXPECT_NEAR(occlusion.Param("occluded_fraction"), measured, 1e-12);
      EXPECT_EQ(occlusion.Param("visible_px"), visible);
      sides.insert(occlusion.Param("side"));
      ExpectOnlyRectsPainted(occlusion, in, out);
    }
    EXPECT_EQ(sides, (std::set<double>{0, 1, 2, 3}));
  }
}

TEST(OcclusionTest, WithoutATargetCoversTheFractionOfTheFrame) {
  const Frame in = Scene(Shape(0));
  Harness occlusion(CreateOcclusion({.fraction_min = 0, .fraction_max = 1, .value = 7}));
  EXPECT_FALSE(occlusion.injector().needs().segmentation);
  for (int draw = 0; draw < 100; ++draw) {
    const Frame out = occlusion.Apply(in);
    const double covered =
        cv::countNonZero(AllChannels(out.image, 7)) / static_cast<double>(in.image.total());
    EXPECT_NEAR(covered, occlusion.Param("fraction"), 0.02);
    EXPECT_EQ(cv::countNonZero(AllChannels(out.image, 7)),
              std::llround(occlusion.Param("fraction") * static_cast<double>(in.image.total())));
    EXPECT_NEAR(occlusion.Param("occluded_fraction"), covered, 1e-12);
    const cv::Mat rects = RectMask(occlusion, in.image.size());
    EXPECT_EQ(cv::countNonZero(AllChannels(out.image, 7) & rects), cv::countNonZero(rects));
    cv::Mat outside = out.image.clone(), outside_in = in.image.clone();
    outside.setTo(cv::Scalar::all(0), rects);
    outside_in.setTo(cv::Scalar::all(0), rects);
    EXPECT_TRUE(SameImage(outside, outside_in));
  }
}

TEST(OcclusionTest, TargetNotInViewChangesNothingAndKeepsTheStreamAligned) {
  const GroundTruth visible = Truth(Shape(0));
  GroundTruth absent = Truth(cv::Mat(visible.object_id.size(), CV_16UC1, cv::Scalar(0)));
  GroundTruth unlabelled = visible;
  unlabelled.labels.pop_back();
  const Frame in = Scene(visible.object_id);
  for (const GroundTruth* hidden : {&absent, &unlabelled, static_cast<GroundTruth*>(nullptr)}) {
    Harness skipped(CreateOcclusion({.target = "leader"}), 3);
    Harness seen(CreateOcclusion({.target = "leader"}), 3);
    EXPECT_TRUE(skipped.injector().needs().segmentation);
    EXPECT_TRUE(SameImage(skipped.Apply(in, hidden).image, in.image));
    EXPECT_EQ(skipped.Param("applied"), 0);
    seen.Apply(in, &visible);
    EXPECT_EQ(skipped.Param("fraction"), seen.Param("fraction"));
    EXPECT_EQ(skipped.record()[0].params.size(), 6u);  // no rectangles
    skipped.Apply(in, &visible);
    seen.Apply(in, &visible);
    EXPECT_EQ(skipped.record(), seen.record());
  }
}

}  // namespace
}  // namespace uavtb::render
