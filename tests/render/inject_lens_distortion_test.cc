// Lens distortion: spots land where the distorted camera model projects them,
// the camera model and ground truth through the lens, identity and fold-over.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "inject_photometric_test_util.h"
#include "uavtb/core/rng.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/lens_distortion.h"

namespace uavtb::render {
namespace {

// Adds a Gaussian spot (peak 250, sigma 1.2 px) centred on uv to channel 0.
void DrawSpot(cv::Mat& image, const Vec2& uv) {
  constexpr double kSigma = 1.2;
  const int u0 = static_cast<int>(std::round(uv.x())), v0 = static_cast<int>(std::round(uv.y()));
  for (int v = v0 - 6; v <= v0 + 6; ++v) {
    for (int u = u0 - 6; u <= u0 + 6; ++u) {
      const double d2 = (u - uv.x()) * (u - uv.x()) + (v - uv.y()) * (v - uv.y());
      image.ptr<uchar>(v)[u * image.channels()] =
          cv::saturate_cast<uchar>(250 * std::exp(-d2 / (2 * kSigma * kSigma)));
    }
  }
}

// Intensity-weighted centroid of channel 0 in the 17 x 17 window around uv.
Vec2 Centroid(const cv::Mat& image, const Vec2& uv) {
  const int u0 = static_cast<int>(std::round(uv.x())), v0 = static_cast<int>(std::round(uv.y()));
  double sum = 0, su = 0, sv = 0;
  for (int v = v0 - 8; v <= v0 + 8; ++v) {
    for (int u = u0 - 8; u <= u0 + 8; ++u) {
      const double w = image.ptr<uchar>(v)[u * image.channels()];
      sum += w;
      su += w * u;
      sv += w * v;
    }
  }
  return sum > 0 ? Vec2(su / sum, sv / sum) : Vec2(-1, -1);
}

TEST(LensDistortionTest, SpotAppearsWhereTheDistortedModelProjectsIt) {
  const LensDistortionOptions lenses[] = {
      {},  // the default barrel
      {.k1 = 0.06, .k2 = -0.01, .p1 = 0.002, .p2 = -0.0015},
      {.k1 = -0.25, .k2 = 0.04, .p1 = -0.001, .p2 = 0.001},
  };
  // Where the points are in the pinhole image: the centre, mid-field and
  // near each corner.
  const Vec2 pinhole_uv[] = {{319.8, 239.7}, {100.3, 380.7}, {500.6, 90.2}, {40.4, 30.8},
                             {600.2, 450.6}, {35.5, 445.1},  {605.9, 28.3}};
  const CameraModel pinhole = CameraModel::FromFovy(60, kWidth, kHeight);
  for (const LensDistortionOptions& lens : lenses) {
    SCOPED_TRACE(::testing::Message() << "k1 " << lens.k1 << ", k2 " << lens.k2);
    ASSERT_TRUE(lens.ValidateFor(pinhole).ok());
    CameraModel distorted = pinhole;
    distorted.SetDistortion(lens.distortion());
    const auto injector = CreateLensDistortion(lens);
    for (const int type : {CV_8UC3, CV_8UC1}) {
      for (const Vec2& uv : pinhole_uv) {
        const Vec3 p_cam = pinhole.Unproject(uv, 12.0);
        const std::optional<Vec2> expected = distorted.Project(p_cam);
        ASSERT_TRUE(expected.has_value());
        ASSERT_TRUE(expected->x() > 10 && expected->x() < kWidth - 11 && expected->y() > 10 &&
                    expected->y() < kHeight - 11)
            << expected->transpose();
        Frame in = FlatFrame(0, type);
        DrawSpot(in.image, *pinhole.Project(p_cam));
        const Frame out = ApplyTo(*injector, in);
        EXPECT_LT((Centroid(out.image, *expected) - *expected).norm(), 0.25)
            << "pinhole " << uv.transpose() << ", distorted " << expected->transpose();
      }
    }
  }
}

TEST(LensDistortionTest, SetsTheCameraModelAndRecordsTheCoefficients) {
  const LensDistortionOptions lens{.k1 = -0.12, .k2 = 0.01, .p1 = 0.001, .p2 = -0.002};
  const auto injector = CreateLensDistortion(lens);
  std::vector<InjectionRecord> record;
  const Frame in = FlatFrame(200);
  const Frame out = ApplyTo(*injector, in, &record);
  EXPECT_EQ(out.camera_model.distortion(), lens.distortion());
  EXPECT_EQ(out.camera_model.fx(), in.camera_model.fx());
  EXPECT_EQ(out.camera_model.cx(), in.camera_model.cx());
  const std::vector<InjectionRecord> expected = {
      {"lens_distortion", {{"k1", -0.12}, {"k2", 0.01}, {"p1", 0.001}, {"p2", -0.002}}}};
  EXPECT_EQ(record, expected);
  // Barrel: the border sees beyond the rendered field and is black, corners
  // and edge midpoints alike; the centre still sees the image.
  EXPECT_EQ(out.image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.image.at<cv::Vec3b>(kHeight - 1, kWidth - 1), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.image.at<cv::Vec3b>(kHeight / 2, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.image.at<cv::Vec3b>(kHeight / 2, kWidth / 2), cv::Vec3b(200, 200, 200));
  // Pincushion: every output pixel sees inside the rendered field.
  const auto pincushion = CreateLensDistortion({.k1 = 0.1});
  EXPECT_TRUE(SameImage(Apply(*pincushion, in), in.image));
}

// A white square object on black, its ids and depth beside it: after the
// lens, the truth's ids cover exactly the pixels the distorted image shows
// bright, the box is theirs, and the depth moved with them.
TEST(LensDistortionTest, GroundTruthThroughTheLensMatchesTheDistortedImage) {
  const CameraModel pinhole = CameraModel::FromFovy(60, kWidth, kHeight);
  const LensDistortionOptions lens{.k1 = -0.2, .k2 = 0.03};
  CameraModel lensed = pinhole;
  lensed.SetDistortion(lens.distortion());
  Frame in = FlatFrame(0);
  GroundTruth truth;
  truth.object_id = cv::Mat::zeros(kHeight, kWidth, CV_16UC1);
  truth.depth_m = cv::Mat(kHeight, kWidth, CV_32F, cv::Scalar(100.0f));
  const cv::Rect square(470, 330, 120, 100);  // towards a corner: strongly bent
  in.image(square).setTo(cv::Scalar::all(255));
  truth.object_id(square).setTo(7);
  truth.depth_m(square).setTo(20.0f);
  ObjectLabel label;
  label.label_id = 7;
  label.in_view = true;
  label.box = square;
  label.visible_px = square.area();
  label.unoccluded_px = 2 * square.area();
  label.visible_fraction = 0.5;
  label.range_m = 20;
  truth.labels = {label};
  const Frame out = ApplyTo(*CreateLensDistortion(lens), in);
  const GroundTruth bent = DistortGroundTruth(truth, pinhole, out.camera_model);
  ASSERT_EQ(bent.labels.size(), 1u);
  const ObjectLabel& b = bent.labels[0];
  cv::Mat grey;
  cv::extractChannel(out.image, grey, 0);
  const cv::Mat bright = grey > 127;
  const cv::Mat ids = bent.object_id == 7;
  // Nearest and bilinear sampling differ by at most the boundary pixels.
  cv::Mat differ;
  cv::bitwise_xor(bright, ids, differ);
  EXPECT_LT(cv::countNonZero(differ), 0.03 * cv::countNonZero(ids));
  EXPECT_NEAR(b.box.x, cv::boundingRect(bright).x, 1);
  EXPECT_NEAR(b.box.y, cv::boundingRect(bright).y, 1);
  EXPECT_NEAR(b.box.br().x, cv::boundingRect(bright).br().x, 1);
  EXPECT_NEAR(b.box.br().y, cv::boundingRect(bright).br().y, 1);
  EXPECT_NE(b.box, square) << "barrel distortion pulls the square towards the centre";
  EXPECT_EQ(b.visible_px, cv::countNonZero(ids));
  EXPECT_LT(b.visible_px, square.area());  // barrel: smaller towards the corners
  EXPECT_NEAR(b.unoccluded_px, 2 * b.visible_px, 1);
  EXPECT_EQ(b.visible_fraction, 0.5);
  EXPECT_EQ(b.range_m, 20);
  // Depth went with the ids; the black margin has no depth.
  EXPECT_EQ(cv::countNonZero((bent.depth_m == 20.0f) != ids), 0);
  EXPECT_EQ(bent.depth_m.at<float>(0, 0), 0.0f);
  // No distortion: the truth is unchanged.
  const GroundTruth same = DistortGroundTruth(truth, pinhole, pinhole);
  EXPECT_EQ(same.labels[0].box, square);
  EXPECT_EQ(cv::countNonZero(same.object_id != truth.object_id), 0);
}

TEST(LensDistortionTest, ZeroCoefficientsAreTheIdentity) {
  Frame in = FlatFrame(0);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      in.image.at<cv::Vec3b>(r, c) = cv::Vec3b(c % 256, r % 256, (r * c) % 256);
    }
  }
  const auto injector = CreateLensDistortion({.k1 = 0});
  EXPECT_TRUE(SameImage(Apply(*injector, in), in.image));
}

TEST(LensDistortionTest, FrameWithoutModelGetsTheAssumedOne) {
  Frame in = FlatFrame(200);
  in.camera_model = CameraModel();
  const auto injector = CreateLensDistortion({});
  const Frame out = ApplyTo(*injector, in);
  EXPECT_EQ(out.camera_model.width(), kWidth);
  EXPECT_EQ(out.camera_model.fovy_deg(), 60);
  EXPECT_EQ(out.camera_model.distortion(), LensDistortionOptions{}.distortion());
  EXPECT_TRUE(SameImage(out.image, Apply(*injector, FlatFrame(200))));
}

TEST(LensDistortionTest, FoldOverIsRejected) {
  const CameraModel camera = CameraModel::FromFovy(60, kWidth, kHeight);
  EXPECT_TRUE(LensDistortionOptions{}.ValidateFor(camera).ok());
  // 1 - 1.5 r^2 reaches 0 at r = 0.816, distorted radius 0.544, well inside
  // the corner at 0.962.
  const LensDistortionOptions folding{.k1 = -0.5};
  EXPECT_TRUE(folding.Validate().ok());  // finite; the fold depends on the image
  EXPECT_EQ(folding.ValidateFor(camera).message(),
            "lens_distortion: k1, k2 must keep the radial distortion increasing out to the "
            "corner of the 640x480 image (distorted normalised radius 0.960567), got k1 -0.5, k2 "
            "0, which fold over at 0.544331");
  // The same coefficients fit a narrow camera.
  EXPECT_TRUE(folding.ValidateFor(CameraModel::FromFovy(30, kWidth, kHeight)).ok());
  // Applied anyway, the frame is left alone and the reason reported.
  const auto injector = CreateLensDistortion(folding);
  Frame frame = FlatFrame(200);
  Rng rng(1, "inject.lens_distortion", frame.camera);
  std::vector<InjectionRecord> record;
  Status status;
  InjectContext ctx{rng, nullptr, &record, nullptr, &status};
  injector->Apply(frame, ctx);
  EXPECT_FALSE(status.ok());
  EXPECT_TRUE(record.empty());
  EXPECT_TRUE(frame.camera_model.distortion().IsZero());
  EXPECT_TRUE(SameImage(frame.image, FlatFrame(200).image));
}

}  // namespace
}  // namespace uavtb::render
