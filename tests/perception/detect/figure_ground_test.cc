#include "uavtb/perception/detect/figure_ground.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "support/synthetic_scene.h"
#include "uavtb/perception/segment/noise.h"

namespace uavtb::perception {
namespace {

constexpr int kWidth = 640, kHeight = 480, kHorizon = 250;

cv::Mat Scene() {
  cv::Mat img = testing::SkyGroundImage(kWidth, kHeight, kHorizon);
  testing::AddStructures(img, kHorizon);
  return img;
}

void AddNoise(cv::Mat& img, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  for (int r = 0; r < img.rows; ++r) {
    uchar* p = img.ptr<uchar>(r);
    for (int c = 0; c < img.cols * 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] + n(rng));
  }
}

render::Frame MakeFrame(cv::Mat image) {
  render::Frame f;
  f.image = std::move(image);
  f.camera_model = render::CameraModel::FromFovy(60, kWidth, kHeight);
  return f;
}

struct Case {
  Vec2 centre;
  double span;
  double noise_sigma;
};

class FigureGroundTest : public ::testing::TestWithParam<Case> {};

// The leader is found where it is and as wide as it is against the sky,
// clean and under noise that breaks the colour box
// (sigma 36: Gaussian variance 0.02), from a prior a few pixels off.
TEST_P(FigureGroundTest, FindsTheLeaderAtItsPlaceAndWidth) {
  const Case& c = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    cv::Mat img = Scene();
    testing::PaintQuadFromBehind(img, c.centre, c.span);
    if (c.noise_sigma > 0) AddNoise(img, c.noise_sigma, seed);
    const render::Frame frame = MakeFrame(img);
    const double sigma = EstimateNoiseSigma(frame.image, 4);
    FigureGroundDetector detector({}, {});
    const DetectionPrior prior{c.centre + Vec2(4.0, -3.0), 1.1 * c.span};
    const Detections d = detector.Detect(frame, prior, sigma);
    ASSERT_FALSE(d.empty()) << "seed " << seed;
    EXPECT_NEAR(d[0].centroid_px.x(), c.centre.x(), 1.0) << "seed " << seed;
    EXPECT_NEAR(d[0].centroid_px.y(), c.centre.y(), 1.5) << "seed " << seed;
    if (c.noise_sigma == 0) {
      EXPECT_NEAR(d[0].box.width, c.span, 1.0) << "seed " << seed;
    } else {
      // Noise does not widen it; it narrows it, by fading the synthetic
      // quad's rotor ends (ellipses 0.6 px tall, a third of the hull's
      // contrast) into the smoothing: 14 px came out 9.4 to 12.2 px. The
      // rendered leader loses less (docs/pipelines.md: range bias under noise).
      EXPECT_LE(d[0].box.width, c.span + 1.0) << "seed " << seed;
      EXPECT_GE(d[0].box.width, 0.6 * c.span) << "seed " << seed;
    }
    EXPECT_TRUE(detector.window().contains(cv::Point(c.centre.x(), c.centre.y())));
  }
}

// (The synthetic ground's checks are nearly isoluminant with the livery,
// which the grey figure-ground does not see; the rendered fields are not.)
INSTANTIATE_TEST_SUITE_P(Sky, FigureGroundTest,
                         ::testing::Values(Case{{301.4, 160.0}, 14.0, 0.0},
                                           Case{{301.4, 160.0}, 14.0, 36.0},
                                           Case{{420.7, 180.0}, 10.0, 0.0},
                                           Case{{420.7, 180.0}, 14.0, 36.0}));

// Noise alone, or a silhouette less orange than its window (bluer than the
// sky), is no leader. (A dark grey one in front of blue sky is more orange
// than the sky, and passes: the test is relative, docs/pipelines.md.)
TEST(FigureGroundDetectorTest, NoDetectionWithoutTheOrangeTarget) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    cv::Mat img = Scene();
    AddNoise(img, 36.0, seed);
    const render::Frame frame = MakeFrame(img);
    FigureGroundDetector detector({}, {});
    EXPECT_TRUE(detector.Detect(frame, {{300, 160}, 14}, EstimateNoiseSigma(frame.image, 4)).empty())
        << "seed " << seed;
  }
  cv::Mat img = Scene();
  testing::PaintQuadFromBehind(img, {300, 160}, 14, cv::Vec3b(120, 60, 30));
  FigureGroundDetector detector({}, {});
  EXPECT_TRUE(detector.Detect(MakeFrame(img), {{300, 160}, 14}, 0.0).empty());
}

TEST(FigureGroundDetectorTest, APriorOffTheFrameSearchesNothing) {
  FigureGroundDetector detector({}, {});
  EXPECT_TRUE(detector.Detect(MakeFrame(Scene()), {{-200, -200}, 14}, 0.0).empty());
  render::Frame invalid = MakeFrame(Scene());
  invalid.valid = false;
  EXPECT_TRUE(detector.Detect(invalid, {{300, 160}, 14}, 0.0).empty());
}

TEST(FigureGroundOptionsTest, ValidateNamesTheField) {
  FigureGroundOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.edge_level = 1.0;
  EXPECT_NE(o.Validate().message().find("edge_level"), std::string::npos);
  o = {};
  o.window_min_px = 4;
  EXPECT_NE(o.Validate().message().find("window_min_px"), std::string::npos);
  o = {};
  o.max_area_fraction = 0.1;
  EXPECT_NE(o.Validate().message().find("max_area_fraction"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception
