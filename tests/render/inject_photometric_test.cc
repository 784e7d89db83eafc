// Photometric and lens injectors through their public factories: disk kernels
// against fspecial('disk'), defocus, lens distortion against the distorted
// camera model, vignetting, gamma/exposure, illumination change statistics,
// JPEG, grey frames and option validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "uavtb/core/rng.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/lens_distortion.h"
#include "uavtb/render/inject/photometric.h"

namespace uavtb::render {
namespace {

// Reference kernels, computed by a throwaway Python script that mirrors
// fspecial.m's 'disk' case line by line in complex arithmetic like MATLAB
// (masks times out-of-domain square roots), independently of DiskKernel().
// One kernel row per line. 0.7 takes the branch for radii just past a
// half-integer.
// clang-format off
// fspecial('disk', 1): 3 x 3
constexpr double kDisk1[] = {
    0.0250785810238, 0.14534394743, 0.0250785810238,
    0.14534394743, 0.318309886184, 0.14534394743,
    0.0250785810238, 0.14534394743, 0.0250785810238,
};
// fspecial('disk', 2): 5 x 5
constexpr double kDisk2[] = {
    0, 0.0170159174816, 0.0381149714439, 0.0170159174816, 0,
    0.0170159174816, 0.0783813541604, 0.0795774715459, 0.0783813541604, 0.0170159174816,
    0.0381149714439, 0.0795774715459, 0.0795774715459, 0.0795774715459, 0.0381149714439,
    0.0170159174816, 0.0783813541604, 0.0795774715459, 0.0783813541604, 0.0170159174816,
    0, 0.0170159174816, 0.0381149714439, 0.0170159174816, 0,
};
// fspecial('disk', 3.5): 7 x 7
constexpr double kDisk3p5[] = {
    0, 0.00913767234949, 0.0218401930181, 0.0256741875236, 0.0218401930181, 0.00913767234949, 0,
    0.00913767234949, 0.0259515590911, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259515590911, 0.00913767234949,
    0.0218401930181, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0218401930181,
    0.0256741875236, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0256741875236,
    0.0218401930181, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0218401930181,
    0.00913767234949, 0.0259515590911, 0.0259844805048, 0.0259844805048, 0.0259844805048, 0.0259515590911, 0.00913767234949,
    0, 0.00913767234949, 0.0218401930181, 0.0256741875236, 0.0218401930181, 0.00913767234949, 0,
};
// fspecial('disk', 0.7): 3 x 3
constexpr double kDisk0p7[] = {
    0, 0.0876299182587, 0,
    0.0876299182587, 0.649480326965, 0.0876299182587,
    0, 0.0876299182587, 0,
};
// clang-format on

constexpr int kWidth = 640, kHeight = 480;

// A flat frame from a 60 degree, 640 x 480 camera.
Frame FlatFrame(int value, int type = CV_8UC3) {
  Frame f;
  f.camera = "follower/nose";
  f.image = cv::Mat(kHeight, kWidth, type, cv::Scalar::all(value));
  f.camera_model = CameraModel::FromFovy(60, kWidth, kHeight);
  return f;
}

// Applies one injector, outside a chain, to a deep copy of `frame`; returns
// the frame (camera model included) and appends to *record.
Frame ApplyTo(Injector& injector, Frame frame, std::vector<InjectionRecord>* record = nullptr,
              std::uint64_t seed = 1) {
  frame.image = frame.image.clone();  // Frame copies share pixels
  Rng rng(seed, "inject." + injector.name(), frame.camera);
  InjectContext ctx{rng, nullptr, record};
  injector.Apply(frame, ctx);
  return frame;
}

cv::Mat Apply(Injector& injector, const Frame& frame) { return ApplyTo(injector, frame).image; }

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// im2uint8 of a [0, 1]-scale value, written out independently of the injectors.
double MatlabU8(double unit) { return std::floor(std::clamp(unit, 0.0, 1.0) * 255 + 0.5); }

struct DiskCase {
  double radius;
  int side;
  const double* values;
};

TEST(DefocusTest, DiskKernelMatchesFspecialDisk) {
  const DiskCase cases[] = {{1, 3, kDisk1}, {2, 5, kDisk2}, {3.5, 7, kDisk3p5}, {0.7, 3, kDisk0p7}};
  for (const DiskCase& k : cases) {
    SCOPED_TRACE(testing::Message() << "radius " << k.radius);
    const cv::Mat h = DiskKernel(k.radius);
    ASSERT_EQ(h.type(), CV_64F);
    ASSERT_EQ(h.size(), cv::Size(k.side, k.side));
    for (int r = 0; r < k.side; ++r) {
      for (int c = 0; c < k.side; ++c) {
        EXPECT_NEAR(h.at<double>(r, c), k.values[r * k.side + c], 1e-6) << r << ", " << c;
      }
    }
    EXPECT_NEAR(cv::sum(h)[0], 1.0, 1e-12);
  }
  for (const double radius : {0.0, 0.3, 0.5}) {
    const cv::Mat h = DiskKernel(radius);
    ASSERT_EQ(h.size(), cv::Size(1, 1)) << radius;
    EXPECT_EQ(h.at<double>(0, 0), 1.0);
  }
  EXPECT_EQ(DiskKernel(5).size(), cv::Size(11, 11));
}

TEST(DefocusTest, FlatImageIsUnchanged) {
  for (const double radius : {2.0, 3.5, 5.0}) {
    const auto injector = CreateDefocus({.radius = radius});
    const Frame in = FlatFrame(200);
    EXPECT_TRUE(SameImage(Apply(*injector, in), in.image)) << radius;
  }
}

TEST(DefocusTest, StepEdgeSpreadsOverTwiceTheRadius) {
  for (const int radius : {2, 5}) {
    SCOPED_TRACE(testing::Message() << "radius " << radius);
    Frame in = FlatFrame(0, CV_8UC1);
    in.image.colRange(kWidth / 2, kWidth).setTo(200);  // dark | bright between 319 and 320
    const auto injector = CreateDefocus({.radius = static_cast<double>(radius)});
    const cv::Mat out = Apply(*injector, in);
    const uchar* row = out.ptr<uchar>(kHeight / 2);
    int partial = 0;
    for (int c = 0; c < kWidth; ++c) {
      if (row[c] > 0 && row[c] < 200) ++partial;
      if (c > 0) {
        EXPECT_GE(row[c], row[c - 1]) << c;
      }
    }
    EXPECT_EQ(partial, 2 * radius);
    EXPECT_EQ(row[kWidth / 2 - radius - 1], 0);
    EXPECT_GT(row[kWidth / 2 - radius], 0);
    EXPECT_LT(row[kWidth / 2 + radius - 1], 200);
    EXPECT_EQ(row[kWidth / 2 + radius], 200);
    // The disc is symmetric: the edge profile is odd about the step.
    for (int k = 0; k < radius; ++k) {
      EXPECT_NEAR(row[kWidth / 2 - 1 - k] + row[kWidth / 2 + k], 200, 1) << k;
    }
    // Borders are replicated, not zero-padded: the bright side stays bright.
    EXPECT_EQ(out.at<uchar>(0, kWidth - 1), 200);
  }
}

TEST(DefocusTest, RadiusZeroIsIdentityAndIsRecorded) {
  Frame in = FlatFrame(0);
  in.image(cv::Rect(100, 100, 3, 3)).setTo(cv::Scalar::all(255));
  std::vector<InjectionRecord> record;
  const auto injector = CreateDefocus({.radius = 0});
  EXPECT_TRUE(SameImage(ApplyTo(*injector, in, &record).image, in.image));
  const auto blur = CreateDefocus({});
  EXPECT_FALSE(SameImage(ApplyTo(*blur, in, &record).image, in.image));
  const std::vector<InjectionRecord> expected = {{"defocus", {{"radius", 0}}},
                                                 {"defocus", {{"radius", 2}}}};
  EXPECT_EQ(record, expected);
}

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
    SCOPED_TRACE(testing::Message() << "k1 " << lens.k1 << ", k2 " << lens.k2);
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

TEST(VignettingTest, CentreKeptCornerDarkenedByStrengthRadiallyMonotonic) {
  for (const double strength : {0.3, 0.8}) {
    SCOPED_TRACE(testing::Message() << "strength " << strength);
    const auto injector = CreateVignetting({.strength = strength});
    const cv::Mat out = Apply(*injector, FlatFrame(200));
    EXPECT_EQ(out.at<cv::Vec3b>(kHeight / 2, kWidth / 2), cv::Vec3b(200, 200, 200));
    const double corner = 200 * (1 - strength);
    for (const cv::Point p : {cv::Point(0, 0), cv::Point(kWidth - 1, 0), cv::Point(0, kHeight - 1),
                              cv::Point(kWidth - 1, kHeight - 1)}) {
      EXPECT_NEAR(out.at<cv::Vec3b>(p)[0], corner, 1) << p;
    }
    // cos^4 at the middle of the left edge, scaled by the corner's falloff.
    const CameraModel camera = CameraModel::FromFovy(60, kWidth, kHeight);
    const auto falloff = [&](double u, double v) {
      const double t2 = (std::pow((u - camera.cx()) / camera.fx(), 2) +
                         std::pow((v - camera.cy()) / camera.fy(), 2));
      return 1 - 1 / ((1 + t2) * (1 + t2));  // 1 - cos^4, with tan^2 theta = t2
    };
    const double edge_gain = 1 - strength * falloff(0, kHeight / 2) / falloff(0, 0);
    EXPECT_NEAR(out.at<cv::Vec3b>(kHeight / 2, 0)[1], 200 * edge_gain, 0.5 + 1e-9);
    // Never brighter further out, along the diagonal and along the middle row.
    for (int k = 1; k <= 240; ++k) {
      const cv::Point inner((kWidth / 2) * (240 - k + 1) / 240,
                            (kHeight / 2) * (240 - k + 1) / 240);
      const cv::Point outer((kWidth / 2) * (240 - k) / 240, (kHeight / 2) * (240 - k) / 240);
      EXPECT_LE(out.at<cv::Vec3b>(outer)[2], out.at<cv::Vec3b>(inner)[2]) << outer;
    }
    for (int c = kWidth / 2; c + 1 < kWidth; ++c) {
      EXPECT_LE(out.at<cv::Vec3b>(kHeight / 2, c + 1)[0], out.at<cv::Vec3b>(kHeight / 2, c)[0]);
    }
  }
}

TEST(VignettingTest, FrameWithoutModelIsASixtyDegreeCamera) {
  const auto injector = CreateVignetting({});
  Frame bare = FlatFrame(200, CV_8UC1);
  bare.camera_model = CameraModel();
  EXPECT_TRUE(SameImage(Apply(*injector, bare), Apply(*injector, FlatFrame(200, CV_8UC1))));
  // The model's field of view is used: cos^4 flattens towards wide angles,
  // so with the same corner darkening a wider camera's edge midpoint is darker.
  Frame wide = FlatFrame(200, CV_8UC1);
  wide.camera_model = CameraModel::FromFovy(90, kWidth, kHeight);
  const cv::Mat narrow_out = Apply(*injector, bare);
  const cv::Mat wide_out = Apply(*injector, wide);
  EXPECT_EQ(wide_out.at<uchar>(0, 0), narrow_out.at<uchar>(0, 0));
  EXPECT_LT(wide_out.at<uchar>(kHeight / 2, 0), narrow_out.at<uchar>(kHeight / 2, 0));
  const auto none = CreateVignetting({.strength = 0});
  EXPECT_TRUE(SameImage(Apply(*none, wide), wide.image));
}

TEST(GammaExposureTest, MatchesTheFormulaOnEveryValue) {
  Frame ramp;
  ramp.image.create(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) ramp.image.at<uchar>(v) = static_cast<uchar>(v);
  Frame ramp3 = ramp;
  cv::merge(std::vector<cv::Mat>{ramp.image, ramp.image, ramp.image}, ramp3.image);
  const GammaExposureOptions settings[] = {
      {}, {.gain = 1.5, .gamma = 0.8}, {.gain = 0.6, .gamma = 2.2}, {.gain = 2, .gamma = 1}};
  for (const GammaExposureOptions& o : settings) {
    SCOPED_TRACE(testing::Message() << "gain " << o.gain << ", gamma " << o.gamma);
    const auto injector = CreateGammaExposure(o);
    const cv::Mat grey = Apply(*injector, ramp);
    const cv::Mat colour = Apply(*injector, ramp3);
    ASSERT_EQ(grey.type(), CV_8UC1);
    for (int v = 0; v < 256; ++v) {
      const double expected = MatlabU8(o.gain * std::pow(v / 255.0, o.gamma));
      EXPECT_EQ(grey.at<uchar>(v), expected) << v;
      EXPECT_EQ(colour.at<cv::Vec3b>(v), cv::Vec3b::all(static_cast<uchar>(expected))) << v;
    }
  }
  std::vector<InjectionRecord> record;
  const auto injector = CreateGammaExposure({.gain = 1.2, .gamma = 0.5});
  ApplyTo(*injector, ramp, &record);
  const std::vector<InjectionRecord> expected = {
      {"gamma_exposure", {{"gain", 1.2}, {"gamma", 0.5}}}};
  EXPECT_EQ(record, expected);
}

struct Illumination {
  std::vector<double> gains;
  std::vector<double> steps;
  std::vector<double> dt_s;  // dt_s[k]: stamp k minus stamp k - 1 (dt_s[0] = 0)
};

// Runs one illumination_change instance over `frames` small grey frames with
// stamps at the given gaps.
Illumination RunIllumination(
    const IlluminationChangeOptions& o, int frames, std::uint64_t seed,
    const std::function<double(int)>& gap_s = [](int) { return 0.04; }) {
  const auto injector = CreateIlluminationChange(o);
  Rng rng(seed, "inject.illumination_change", "follower/nose");
  std::vector<InjectionRecord> record;
  InjectContext ctx{rng, nullptr, &record};
  Illumination out;
  Tick stamp = 0;
  for (int k = 0; k < frames; ++k) {
    const Tick gap = k == 0 ? 0 : FromSeconds(gap_s(k));
    stamp += gap;
    Frame f;
    f.stamp = stamp;
    f.image = cv::Mat(4, 4, CV_8UC1, cv::Scalar(100));
    injector->Apply(f, ctx);
    out.dt_s.push_back(ToSeconds(gap));
    const double gain = record.back().params.at(0).value;
    EXPECT_EQ(f.image.at<uchar>(0, 0), MatlabU8(100 / 255.0 * gain)) << k;
  }
  for (const InjectionRecord& r : record) {
    EXPECT_EQ(r.injector, "illumination_change");
    EXPECT_EQ(r.params.at(0).name, "gain");
    EXPECT_EQ(r.params.at(1).name, "step");
    out.gains.push_back(r.params[0].value);
    out.steps.push_back(r.params[1].value);
  }
  return out;
}

// Standard deviation of xs (population).
double Stddev(const std::vector<double>& xs) {
  double mean = 0;
  for (double x : xs) mean += x / xs.size();
  double var = 0;
  for (double x : xs) var += (x - mean) * (x - mean) / xs.size();
  return std::sqrt(var);
}

TEST(IlluminationChangeTest, SameSeedSameGainsOtherSeedOthers) {
  const IlluminationChangeOptions o{.rate = 0.2, .step_probability = 0.05};
  const Illumination a = RunIllumination(o, 200, 7);
  EXPECT_EQ(a.gains, RunIllumination(o, 200, 7).gains);
  EXPECT_EQ(a.steps, RunIllumination(o, 200, 7).steps);
  EXPECT_NE(a.gains, RunIllumination(o, 200, 8).gains);
}

TEST(IlluminationChangeTest, FirstFrameHasTheInitialGain) {
  EXPECT_EQ(RunIllumination({}, 1, 1).gains.at(0), 1.0);
  EXPECT_NEAR(RunIllumination({.initial_gain = 1.5}, 1, 1).gains.at(0), 1.5, 1e-12);
  EXPECT_EQ(RunIllumination({.step_probability = 1}, 1, 1).steps.at(0), 0);
}

TEST(IlluminationChangeTest, LogGainIncrementsHaveTheRateTimesRootDt) {
  // Alternating 20 ms and 80 ms gaps: each class has std rate sqrt(dt).
  const double rate = 0.05;
  const IlluminationChangeOptions o{.rate = rate, .min_gain = 1e-4, .max_gain = 1e4};
  const Illumination run =
      RunIllumination(o, 6001, 3, [](int k) { return k % 2 == 0 ? 0.02 : 0.08; });
  std::vector<double> short_gaps, long_gaps;
  for (size_t k = 1; k < run.gains.size(); ++k) {
    const double increment = std::log(run.gains[k]) - std::log(run.gains[k - 1]);
    (run.dt_s[k] < 0.05 ? short_gaps : long_gaps).push_back(increment);
  }
  ASSERT_EQ(short_gaps.size(), 3000u);
  EXPECT_NEAR(Stddev(short_gaps), rate * std::sqrt(0.02), 0.1 * rate * std::sqrt(0.02));
  EXPECT_NEAR(Stddev(long_gaps), rate * std::sqrt(0.08), 0.1 * rate * std::sqrt(0.08));
  for (const double step : run.steps) EXPECT_EQ(step, 0);
}

TEST(IlluminationChangeTest, StepsHappenWithTheirProbabilityAndSize) {
  const double p = 0.1, step_max = 0.5;
  const IlluminationChangeOptions o{
      .rate = 0, .step_probability = p, .step_max = step_max, .min_gain = 1e-12, .max_gain = 1e12};
  const int frames = 4001;
  const Illumination run = RunIllumination(o, frames, 11);
  int steps = 0;
  double largest = 0;
  for (int k = 1; k < frames; ++k) {
    const double change = std::log(run.gains[k]) - std::log(run.gains[k - 1]);
    if (run.steps[k] == 1) {
      ++steps;
      EXPECT_LE(std::abs(change), std::log1p(step_max) + 1e-12) << k;
      largest = std::max(largest, std::abs(change));
    } else {
      EXPECT_EQ(run.steps[k], 0);
      EXPECT_EQ(change, 0) << k;  // rate 0: no drift between steps
    }
  }
  // Binomial(4000, 0.1): mean 400, sd 19; 5 sd either side.
  const double n = frames - 1;
  EXPECT_NEAR(steps, n * p, 5 * std::sqrt(n * p * (1 - p)));
  EXPECT_GT(largest, 0.95 * std::log1p(step_max));  // uniform: the range is used
}

TEST(IlluminationChangeTest, GainStaysWithinItsBounds) {
  const IlluminationChangeOptions o{
      .rate = 2, .step_probability = 0.2, .step_max = 1, .min_gain = 0.5, .max_gain = 2};
  const Illumination run = RunIllumination(o, 2000, 5);
  const auto [lo, hi] = std::minmax_element(run.gains.begin(), run.gains.end());
  EXPECT_NEAR(*lo, 0.5, 1e-12);  // both bounds are reached and held
  EXPECT_NEAR(*hi, 2.0, 1e-12);
  EXPECT_GE(*lo, 0.5 * (1 - 1e-12));
  EXPECT_LE(*hi, 2.0 * (1 + 1e-12));
}

TEST(IlluminationChangeTest, DroppedFrameDrawsNothing) {
  const auto injector = CreateIlluminationChange({.rate = 0.3});
  Rng rng(1, "inject.illumination_change", "follower/nose");
  const Rng fresh = rng;
  std::vector<InjectionRecord> record;
  InjectContext ctx{rng, nullptr, &record};
  Frame dropped;
  dropped.valid = false;
  injector->Apply(dropped, ctx);
  EXPECT_TRUE(dropped.image.empty());
  EXPECT_TRUE(record.empty());
  Rng copy = fresh;
  EXPECT_EQ(rng.NextU64(), copy.NextU64());
}

// A smooth colour image: gradients and a slow ripple.
Frame SmoothFrame(int type = CV_8UC3) {
  Frame f = FlatFrame(0, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const double ripple = 40 * std::sin(c / 40.0) * std::cos(r / 30.0);
      f.image.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(c * 200 / kWidth + ripple),
                                              cv::saturate_cast<uchar>(r * 200 / kHeight + 30),
                                              cv::saturate_cast<uchar>(128 + ripple));
    }
  }
  if (type == CV_8UC1) {
    cv::Mat grey;
    cv::extractChannel(f.image, grey, 0);
    f.image = grey;
  }
  return f;
}

double RecordedBytes(const std::vector<InjectionRecord>& record) {
  EXPECT_EQ(record.back().params.at(1).name, "bytes");
  return record.back().params.at(1).value;
}

TEST(JpegTest, CloseToTheInputAndSmallerAtLowerQuality) {
  for (const int type : {CV_8UC3, CV_8UC1}) {
    SCOPED_TRACE(testing::Message() << "channels " << CV_MAT_CN(type));
    const Frame in = SmoothFrame(type);
    std::vector<InjectionRecord> record;
    const auto q90 = CreateJpeg({.quality = 90});
    const cv::Mat out90 = ApplyTo(*q90, in, &record).image;
    ASSERT_EQ(out90.type(), type);
    EXPECT_GT(cv::PSNR(out90, in.image), 30);
    const double bytes90 = RecordedBytes(record);
    const auto q20 = CreateJpeg({.quality = 20});
    const cv::Mat out20 = ApplyTo(*q20, in, &record).image;
    EXPECT_LT(RecordedBytes(record), bytes90);
    EXPECT_GT(bytes90, 1000);
    EXPECT_FALSE(SameImage(out20, in.image));
    EXPECT_LT(cv::PSNR(out20, in.image), cv::PSNR(out90, in.image));
    EXPECT_EQ(record.back().injector, "jpeg");
    EXPECT_EQ(record.back().params.at(0).name, "quality");
    EXPECT_EQ(record.back().params.at(0).value, 20);
  }
}

std::vector<std::unique_ptr<Injector>> AllSix() {
  std::vector<std::unique_ptr<Injector>> v;
  v.push_back(CreateDefocus({}));
  v.push_back(CreateVignetting({}));
  v.push_back(CreateGammaExposure({.gain = 1.3, .gamma = 0.7}));
  v.push_back(CreateIlluminationChange({}));
  v.push_back(CreateJpeg({}));
  v.push_back(CreateLensDistortion({}));
  return v;
}

TEST(PhotometricInjectorsTest, GreyStaysGreyAndEmptyFramesAreLeftAlone) {
  for (const auto& injector : AllSix()) {
    SCOPED_TRACE(injector->name());
    const Frame in = SmoothFrame(CV_8UC1);
    const cv::Mat out = Apply(*injector, in);
    EXPECT_EQ(out.type(), CV_8UC1);
    EXPECT_EQ(out.size(), in.image.size());
    std::vector<InjectionRecord> record;
    Frame dropped;
    dropped.valid = false;
    const Frame after = ApplyTo(*injector, dropped, &record);
    EXPECT_TRUE(after.image.empty());
    EXPECT_TRUE(record.empty());
  }
}

TEST(PhotometricInjectorsTest, ChainRecordsOnePerMemberAndIsReproducible) {
  const auto run = [] {
    InjectorChain chain(AllSix(), 42, "follower/nose");
    Frame f = SmoothFrame();
    std::vector<InjectionRecord> record;
    EXPECT_TRUE(chain.Apply(f, nullptr, &record).ok());
    return std::pair(f.image, record);
  };
  const auto [image, record] = run();
  const auto [image2, record2] = run();
  EXPECT_TRUE(SameImage(image, image2));
  EXPECT_EQ(record, record2);
  std::vector<std::string> names;
  for (const InjectionRecord& r : record) names.push_back(r.injector);
  EXPECT_EQ(names, (std::vector<std::string>{"defocus", "vignetting", "gamma_exposure",
                                             "illumination_change", "jpeg", "lens_distortion"}));
}

TEST(PhotometricOptionsTest, ValidateNamesTheOption) {
  EXPECT_TRUE(DefocusOptions{}.Validate().ok());
  EXPECT_TRUE(VignettingOptions{}.Validate().ok());
  EXPECT_TRUE(GammaExposureOptions{}.Validate().ok());
  EXPECT_TRUE(IlluminationChangeOptions{}.Validate().ok());
  EXPECT_TRUE(JpegOptions{}.Validate().ok());
  EXPECT_TRUE(LensDistortionOptions{}.Validate().ok());
  EXPECT_TRUE(VignettingOptions{.strength = 1}.Validate().ok());
  EXPECT_TRUE(JpegOptions{.quality = 100}.Validate().ok());
  EXPECT_TRUE(JpegOptions{.quality = 1}.Validate().ok());

  EXPECT_EQ(DefocusOptions{.radius = -1}.Validate().message(),
            "defocus: radius must be in [0, 255], got -1");
  EXPECT_EQ(DefocusOptions{.radius = NAN}.Validate().message(),
            "defocus: radius must be finite, got nan");
  EXPECT_EQ(VignettingOptions{.strength = 1.5}.Validate().message(),
            "vignetting: strength must be in [0, 1], got 1.5");
  EXPECT_EQ(VignettingOptions{.strength = NAN}.Validate().message(),
            "vignetting: strength must be in [0, 1], got nan");
  EXPECT_EQ(GammaExposureOptions{.gamma = 0}.Validate().message(),
            "gamma_exposure: gamma must be > 0, got 0");
  EXPECT_EQ(GammaExposureOptions{.gain = -0.5}.Validate().message(),
            "gamma_exposure: gain must be > 0, got -0.5");
  EXPECT_EQ(GammaExposureOptions{.gamma = INFINITY}.Validate().message(),
            "gamma_exposure: gamma must be finite, got inf");
  EXPECT_EQ(JpegOptions{.quality = 0}.Validate().message(),
            "jpeg: quality must be in [1, 100], got 0");
  EXPECT_EQ(JpegOptions{.quality = 101}.Validate().message(),
            "jpeg: quality must be in [1, 100], got 101");
  EXPECT_EQ(IlluminationChangeOptions{.rate = -0.1}.Validate().message(),
            "illumination_change: rate must be >= 0, got -0.1");
  EXPECT_EQ(IlluminationChangeOptions{.step_probability = 1.2}.Validate().message(),
            "illumination_change: step_probability must be in [0, 1], got 1.2");
  EXPECT_EQ(IlluminationChangeOptions{.step_max = NAN}.Validate().message(),
            "illumination_change: step_max must be finite, got nan");
  EXPECT_EQ(IlluminationChangeOptions{.min_gain = 0}.Validate().message(),
            "illumination_change: min_gain must be > 0, got 0");
  EXPECT_EQ((IlluminationChangeOptions{.min_gain = 2, .max_gain = 1}.Validate().message()),
            "illumination_change: max_gain must be >= min_gain, got 1");
  EXPECT_EQ(IlluminationChangeOptions{.initial_gain = 5}.Validate().message(),
            "illumination_change: initial_gain must be in [min_gain, max_gain], got 5");
  EXPECT_EQ(LensDistortionOptions{.k2 = NAN}.Validate().message(),
            "lens_distortion: k2 must be finite, got nan");
  EXPECT_EQ(LensDistortionOptions{.p1 = -INFINITY}
                .ValidateFor(CameraModel::FromFovy(60, kWidth, kHeight))
                .message(),
            "lens_distortion: p1 must be finite, got -inf");
}

}  // namespace
}  // namespace uavtb::render
