#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/synthetic_scene.h"
#include "uavtb/core/frames.h"
#include "uavtb/perception/detect/detector.h"

namespace uavtb::perception {
namespace {

constexpr int kWidth = 640, kHeight = 480, kHorizon = 250;

render::Frame MakeFrame(cv::Mat image) {
  render::Frame f;
  f.stamp = 1000;
  f.image = std::move(image);
  f.camera_model = render::CameraModel::FromFovy(60, kWidth, kHeight);
  return f;
}

cv::Mat Scene() {
  cv::Mat img = testing::SkyGroundImage(kWidth, kHeight, kHorizon);
  testing::AddStructures(img, kHorizon);
  return img;
}

TEST(ColorBlobDetectorTest, FindsDiscAtItsPlaceAndSize) {
  cv::Mat img = Scene();
  const Vec2 centre(301.3, 182.6);
  testing::PaintDisc(img, centre, 14.0);
  auto detector = CreateColorBlobDetector({});
  const Detections dets = detector->Detect(MakeFrame(img));
  ASSERT_EQ(dets.size(), 1u);
  const Detection& d = dets[0];
  const Vec2 box_centre(d.box.x + 0.5 * d.box.width, d.box.y + 0.5 * d.box.height);
  EXPECT_NEAR(box_centre.x(), centre.x(), 0.25);  // sub-pixel edges
  EXPECT_NEAR(box_centre.y(), centre.y(), 0.6);   // integer rows
  EXPECT_NEAR(d.centroid_px.x(), centre.x(), 0.3);
  EXPECT_NEAR(d.centroid_px.y(), centre.y(), 0.3);
  EXPECT_NEAR(d.box.width, 14.0, 0.5);
  EXPECT_NEAR(d.box.height, 14.0, 1.0);
  const double disc_area = kPi * 7.0 * 7.0;
  EXPECT_NEAR(d.area_px, disc_area, 0.12 * disc_area);
  EXPECT_GT(d.score, 0.5);
  EXPECT_LE(d.score, 1.0);
}

TEST(ColorBlobDetectorTest, FindsLeaderAgainstGround) {
  cv::Mat img = Scene();
  testing::PaintQuadFromBehind(img, Vec2(500.4, 330.0), 12.0);
  const Detections dets = CreateColorBlobDetector({})->Detect(MakeFrame(img));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_NEAR(dets[0].box.x + 0.5 * dets[0].box.width, 500.4, 0.25);
  EXPECT_NEAR(dets[0].box.width, 12.0, 0.6);
}

TEST(ColorBlobDetectorTest, IgnoresNonOrangeClutter) {
  cv::Mat img = Scene();
  // Extra clutter in the livery's hue band but not saturated orange: a pale
  // peach wall, a dark brown shed, a grey road, plus a saturated red and a
  // yellow sign outside the hue band.
  cv::rectangle(img, cv::Rect(250, 300, 40, 30), cv::Scalar(150, 180, 230), cv::FILLED);
  cv::rectangle(img, cv::Rect(300, 300, 40, 30), cv::Scalar(25, 40, 70), cv::FILLED);
  cv::rectangle(img, cv::Rect(0, 420, 640, 20), cv::Scalar(90, 90, 95), cv::FILLED);
  cv::rectangle(img, cv::Rect(350, 300, 20, 20), cv::Scalar(10, 10, 220), cv::FILLED);
  cv::rectangle(img, cv::Rect(380, 300, 20, 20), cv::Scalar(0, 220, 230), cv::FILLED);
  EXPECT_TRUE(CreateColorBlobDetector({})->Detect(MakeFrame(img)).empty());
}

TEST(ColorBlobDetectorTest, MergesSplitRotorBlobs) {
  cv::Mat img = Scene();
  // Two rotor discs 4 px apart and a third speck: one vehicle at range.
  testing::PaintDisc(img, Vec2(200, 120), 4.0);
  testing::PaintDisc(img, Vec2(208, 120), 4.0);
  testing::PaintDisc(img, Vec2(204, 123), 2.0);
  // A second vehicle far away in the image stays separate.
  testing::PaintDisc(img, Vec2(400, 100), 6.0);
  ColorBlobOptions opt;
  const Detections merged = CreateColorBlobDetector(opt)->Detect(MakeFrame(img));
  ASSERT_EQ(merged.size(), 2u);
  const Detection& near = merged[0].box.x < 300 ? merged[0] : merged[1];
  EXPECT_NEAR(near.box.x, 198, 0.6);
  EXPECT_NEAR(near.box.width, 12, 1.0);

  opt.merge_gap_px = 0;
  const Detections split = CreateColorBlobDetector(opt)->Detect(MakeFrame(img));
  EXPECT_GE(split.size(), 3u);
}

TEST(ColorBlobDetectorTest, DropsBlobsBelowMinArea) {
  cv::Mat img = Scene();
  cv::rectangle(img, cv::Rect(100, 100, 1, 2), cv::Scalar(0, 89, 255), cv::FILLED);
  ColorBlobOptions opt;
  opt.min_area_px = 3;
  EXPECT_TRUE(CreateColorBlobDetector(opt)->Detect(MakeFrame(img)).empty());
  opt.min_area_px = 2;
  EXPECT_EQ(CreateColorBlobDetector(opt)->Detect(MakeFrame(img)).size(), 1u);
}

TEST(ColorBlobDetectorTest, BlackOrInvalidFrameHasNoDetections) {
  auto detector = CreateColorBlobDetector({});
  EXPECT_TRUE(detector->Detect(MakeFrame(cv::Mat::zeros(kHeight, kWidth, CV_8UC3))).empty());
  cv::Mat img = Scene();
  testing::PaintDisc(img, Vec2(320, 200), 12.0);
  render::Frame dropped = MakeFrame(img);
  dropped.valid = false;
  EXPECT_TRUE(detector->Detect(dropped).empty());
  EXPECT_TRUE(detector->Detect(MakeFrame(cv::Mat())).empty());
}

TEST(ColorBlobDetectorTest, LargestFirst) {
  cv::Mat img = Scene();
  testing::PaintDisc(img, Vec2(100, 100), 6.0);
  testing::PaintDisc(img, Vec2(500, 100), 16.0);
  const Detections dets = CreateColorBlobDetector({})->Detect(MakeFrame(img));
  ASSERT_EQ(dets.size(), 2u);
  EXPECT_GT(dets[0].area_px, dets[1].area_px);
  EXPECT_GT(dets[0].box.x, 400);
}

TEST(ColorBlobDetectorTest, ValidateNamesTheBadKey) {
  EXPECT_TRUE(ColorBlobOptions{}.Validate().ok());
  ColorBlobOptions o;
  o.h_min = 30;
  o.h_max = 20;
  Status s = o.Validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("h_min"), std::string::npos);
  o = {};
  o.s_max = 300;
  EXPECT_NE(o.Validate().message().find("s_max"), std::string::npos);
  o = {};
  o.min_area_px = 0;
  EXPECT_NE(o.Validate().message().find("min_area_px"), std::string::npos);
  o = {};
  o.morph_kernel_px = -1;
  EXPECT_NE(o.Validate().message().find("morph_kernel_px"), std::string::npos);
  o = {};
  o.merge_gap_px = -2;
  EXPECT_NE(o.Validate().message().find("merge_gap_px"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception
