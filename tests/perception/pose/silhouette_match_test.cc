// Pose from the visible part of a silhouette: each view finds itself whole,
// at another magnification, and with 10-45 % of it cut away from any side,
// where the whole-silhouette score of the right view falls; bad input.
#include "uavtb/perception/pose/silhouette_match.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/leader_shapes.h"

namespace uavtb::perception {
namespace {

constexpr int kSize = 240;
constexpr double kPxPerUnit = 150;

std::vector<PoseAngles> Views() {
  std::vector<PoseAngles> v;
  for (double pitch : {0.0, 20.0, 40.0}) {
    for (double yaw : {0.0, 20.0, 40.0}) {
      for (double roll : {0.0, 20.0, 40.0}) v.push_back({pitch, yaw, roll});
    }
  }
  return v;
}

std::unique_ptr<SilhouetteMatcher> Matcher() {
  auto m = std::move(SilhouetteMatcher::Create({})).value();
  for (const PoseAngles& a : Views()) {
    EXPECT_TRUE(m->Add(0, a, test::ProjectAirframe(a, kSize, kPxPerUnit)).ok());
  }
  return m;
}

// The mask with `fraction` of its pixels removed by whole lines entering
// from `side` (as the occlusion injector does).
cv::Mat Cut(const cv::Mat& mask, CutSide side, double fraction) {
  cv::Mat out = mask.clone();
  const int target = static_cast<int>(fraction * cv::countNonZero(mask));
  int removed = 0;
  const bool columns = side == CutSide::kLeft || side == CutSide::kRight;
  const int lines = columns ? mask.cols : mask.rows;
  for (int k = 0; k < lines && removed < target; ++k) {
    const int line = (side == CutSide::kLeft || side == CutSide::kTop) ? k : lines - 1 - k;
    cv::Mat strip = columns ? out.col(line) : out.row(line);
    removed += cv::countNonZero(strip);
    strip.setTo(0);
  }
  return out;
}

TEST(SilhouetteMatch, EveryViewFindsItselfWhole) {
  const auto m = Matcher();
  const std::vector<PoseAngles> views = Views();
  ASSERT_EQ(m->size(), views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    const cv::Mat mask = test::ProjectAirframe(views[i], kSize, kPxPerUnit);
    const SilhouetteMatch r = m->Match(mask, 0, 1.0);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.entry, i);
    EXPECT_GT(r.iou, 0.99) << i;
    EXPECT_GT(m->ScoreWhole(i, mask, 1.0), 0.99) << i;
    // Seen 1.5 times as large (a closer leader), at that magnification: the
    // same view, though less exactly (plates seen edge on are drawn one
    // pixel thick at any size), and far better than at the wrong one.
    const cv::Mat near = test::ProjectAirframe(views[i], kSize * 3 / 2, kPxPerUnit * 1.5);
    const SilhouetteMatch n = m->Match(near, 0, 1.5);
    EXPECT_EQ(n.entry, i) << i;
    EXPECT_GT(n.iou, 0.85) << i;
    EXPECT_GT(n.iou, m->Match(near, 0, 1.0).iou + 0.2) << i;
  }
}

TEST(SilhouetteMatch, TheVisiblePartFindsTheViewAndTheSideItWasCutFrom) {
  const auto m = Matcher();
  const std::vector<PoseAngles> views = Views();
  int right = 0, side_right = 0, n = 0;
  double whole_sum = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const cv::Mat mask = test::ProjectAirframe(views[i], kSize, kPxPerUnit);
    for (int s = 1; s <= 4; ++s) {
      for (double fraction : {0.1, 0.25, 0.45}) {
        const CutSide side = static_cast<CutSide>(s);
        const cv::Mat cut = Cut(mask, side, fraction);
        const SilhouetteMatch r = m->Match(cut, 0, 1.0);
        ASSERT_TRUE(r.found);
        ++n;
        right += r.entry == i;
        side_right += r.side == side;
        whole_sum += m->ScoreWhole(i, cut, 1.0);
        if (r.entry == i) {
          EXPECT_NEAR(r.visible, 1 - fraction, 0.08) << i << " " << s;
        }
      }
    }
  }
  EXPECT_GE(right, n * 95 / 100) << right << " of " << n;
  EXPECT_GE(side_right, n * 90 / 100) << side_right << " of " << n;
  // Seen whole, the right view explains a cut mask far less well.
  EXPECT_LT(whole_sum / n, 0.85);
}

TEST(SilhouetteMatch, OnlyTheAskedObjectsViewsAnswer) {
  auto m = std::move(SilhouetteMatcher::Create({})).value();
  const cv::Mat delta = test::DrawShape(test::Shape::kDelta, kSize, 150);
  const cv::Mat quad = test::DrawShape(test::Shape::kQuadrotor, kSize, 150);
  ASSERT_TRUE(m->Add(0, {}, delta).ok());
  ASSERT_TRUE(m->Add(1, {}, quad).ok());
  EXPECT_EQ(m->Match(quad, kAnyObject, 1.0).object_index, 1);
  const SilhouetteMatch r = m->Match(quad, 0, 1.0);
  EXPECT_EQ(r.object_index, 0);
  EXPECT_LT(r.iou, 0.9);
  EXPECT_FALSE(m->Match(quad, 2, 1.0).found);
}

TEST(SilhouetteMatch, BadInput) {
  SilhouetteMatchOptions o;
  o.cell_px = 0;
  EXPECT_FALSE(SilhouetteMatcher::Create(o).ok());
  o = {};
  o.refine = 0;
  EXPECT_FALSE(SilhouetteMatcher::Create(o).ok());
  auto m = std::move(SilhouetteMatcher::Create({})).value();
  const cv::Mat delta = test::DrawShape(test::Shape::kDelta, kSize, 150);
  EXPECT_FALSE(m->Add(-1, {}, delta).ok());
  EXPECT_FALSE(m->Add(0, {}, cv::Mat::zeros(10, 10, CV_8UC1)).ok());
  cv::Mat colour;
  cv::cvtColor(delta, colour, cv::COLOR_GRAY2BGR);
  EXPECT_FALSE(m->Add(0, {}, colour).ok());
  EXPECT_FALSE(m->Match(delta, kAnyObject, 1.0).found);  // nothing added
  ASSERT_TRUE(m->Add(0, {}, delta).ok());
  EXPECT_FALSE(m->Match(cv::Mat::zeros(10, 10, CV_8UC1), kAnyObject, 1.0).found);
  EXPECT_FALSE(m->Match(delta, kAnyObject, 0.0).found);
  EXPECT_EQ(m->ScoreWhole(5, delta, 1.0), 0.0);
  EXPECT_STREQ(CutSideName(CutSide::kBottom), "bottom");
}

}  // namespace
}  // namespace uavtb::perception
