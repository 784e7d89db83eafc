// The landing-spot pipeline's parts (Eendebak et al., SPIE 8741): the
// running-Gaussian background, the evidence and its Potts min cut, the
// free-space distance map and the spot, and the whole chain on a synthetic
// hovering view with a walker.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "support/ego_scene.h"
#include "uavtb/core/rng.h"
#include "uavtb/perception/landing/landing_spot.h"
#include "uavtb/perception/landing/obstacle_segmentation.h"
#include "uavtb/perception/landing/running_gaussian.h"
#include "uavtb/perception/landing/scene_nuc.h"
#include "uavtb/perception/landing/spot_selection.h"
#include "uavtb/perception/track/camera_pose.h"

namespace uavtb::perception {
namespace {

using testing::AerialTexture;
using testing::FrameThrough;
using testing::kFrameHeight;
using testing::kFrameWidth;
using testing::Translation;

TEST(RunningGaussianTest, ReachesTheStepShareOfAlphaInTenFrames) {
  RunningGaussianBackground bg({});
  const cv::Mat dark(48, 64, CV_8UC1, cv::Scalar(100)), bright(48, 64, CV_8UC1, cv::Scalar(200));
  ASSERT_TRUE(bg.Apply(dark, nullptr));
  EXPECT_DOUBLE_EQ(cv::mean(bg.variance())[0], 900.0);  // Sigma^2_0 = Sigma^2_max
  for (int i = 0; i < 30; ++i) bg.Apply(dark, nullptr);
  for (int i = 0; i < 10; ++i) bg.Apply(bright, nullptr);
  const double expected = 100 + 100 * (1 - std::pow(0.9, 10));  // 165.13
  double lo, hi;
  cv::minMaxLoc(bg.background(), &lo, &hi);
  EXPECT_NEAR(lo, expected, 1.0);
  EXPECT_NEAR(hi, expected, 1.0);
  // D_t = I_t - w(B_{t-1}): the tenth bright frame against B after nine.
  const double before = 100 + 100 * (1 - std::pow(0.9, 9));
  EXPECT_NEAR(cv::mean(bg.difference())[0], 200 - before, 1e-3);
}

TEST(RunningGaussianTest, VarianceFollowsTheSquaredResidual) {
  // A constant scene: Sigma^2 decays from the maximum by (1 - alpha) per
  // frame, the residual being zero.
  RunningGaussianBackground bg({});
  const cv::Mat flat(10, 10, CV_8UC1, cv::Scalar(50));
  bg.Apply(flat, nullptr);
  for (int i = 0; i < 5; ++i) bg.Apply(flat, nullptr);
  EXPECT_NEAR(cv::mean(bg.variance())[0], 900 * std::pow(0.9, 5), 1e-3);
}

TEST(RunningGaussianTest, UncoveredStripHasNoHistory) {
  // The view moves 8 px: the scene shifts right, so the left 8 columns are
  // new; there B = I, Sigma^2 = Sigma^2_max and the difference is zero,
  // elsewhere the model is registered and the difference small.
  const cv::Mat texture = AerialTexture(31);
  RunningGaussianBackground bg({});
  const cv::Mat first = FrameThrough(texture, cv::Matx33d::eye());
  for (int i = 0; i < 20; ++i) bg.Apply(first, nullptr);
  const cv::Matx33d H = Translation(8, 0);
  const cv::Mat second = FrameThrough(texture, H);
  ASSERT_TRUE(bg.Apply(second, &H));
  const cv::Mat variance = bg.variance(), background = bg.background();
  for (int y = 0; y < kFrameHeight; y += 37) {
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(bg.uncovered().at<uchar>(y, x), 255);
      EXPECT_FLOAT_EQ(variance.at<float>(y, x), 900.0f);
      EXPECT_FLOAT_EQ(background.at<float>(y, x), second.at<uchar>(y, x));
      EXPECT_FLOAT_EQ(bg.difference().at<float>(y, x), 0.0f);
    }
    EXPECT_EQ(bg.uncovered().at<uchar>(y, 20), 0);
    EXPECT_LT(variance.at<float>(y, 20), 900.0f * 0.5f);
  }
  const cv::Mat inner =
      cv::abs(bg.difference()(cv::Rect(16, 8, kFrameWidth - 24, kFrameHeight - 16)));
  EXPECT_LT(cv::mean(inner)[0], 1.5);
}

TEST(ObstacleEvidenceTest, WeightsDifferencesByTheModelsConfidence) {
  const cv::Mat d(9, 9, CV_32FC1, cv::Scalar(20));
  cv::Mat v(9, 9, CV_32FC1, cv::Scalar(0));
  ObstacleEvidenceOptions o;
  EXPECT_NEAR(ObstacleEvidence(d, v, o).at<float>(4, 4), 20.0f, 1e-4);  // s(0) = 1
  v.setTo(900);  // Sigma = sigma0: half weight
  EXPECT_NEAR(ObstacleEvidence(d, v, o).at<float>(4, 4), 10.0f, 1e-4);
  o.weight_by_variance = false;
  EXPECT_NEAR(ObstacleEvidence(d, v, o).at<float>(4, 4), 20.0f, 1e-4);
  // The 3 x 3 box: a single pixel spreads over its neighbours.
  cv::Mat spike(9, 9, CV_32FC1, cv::Scalar(0));
  spike.at<float>(4, 4) = -90;
  const cv::Mat x = ObstacleEvidence(spike, cv::Mat::zeros(9, 9, CV_32FC1), {});
  EXPECT_NEAR(x.at<float>(4, 4), 10.0f, 1e-4);
  EXPECT_NEAR(x.at<float>(3, 5), 10.0f, 1e-4);
  EXPECT_NEAR(x.at<float>(2, 4), 0.0f, 1e-6);
}

// Every labelling of a small grid: the graph cut's energy is the minimum.
double BruteForceMinimum(const cv::Mat& grid, double tau, double lambda) {
  const int n = grid.rows * grid.cols;
  double best = 1e300;
  cv::Mat labels(grid.size(), CV_8UC1);
  for (int code = 0; code < (1 << n); ++code) {
    for (int i = 0; i < n; ++i)
      labels.at<uchar>(i / grid.cols, i % grid.cols) = (code >> i) & 1 ? 255 : 0;
    best = std::min(best, PottsEnergy(grid, labels, tau, lambda));
  }
  return best;
}

TEST(ObstacleCutTest, MinCutEnergyEqualsBruteForceOnSmallGrids) {
  Rng rng(5, "test.landing.cut");
  for (int trial = 0; trial < 40; ++trial) {
    cv::Mat grid(3, 4, CV_32FC1);
    for (int i = 0; i < 12; ++i)
      grid.at<float>(i / 4, i % 4) = static_cast<float>(rng.Uniform(0, 30));
    const double tau = 12, lambda = rng.Uniform(0, 10);
    const cv::Mat labels = MinCutLabels(grid, tau, lambda);
    EXPECT_NEAR(PottsEnergy(grid, labels, tau, lambda), BruteForceMinimum(grid, tau, lambda), 1e-6)
        << "trial " << trial << ", lambda " << lambda;
  }
}

TEST(ObstacleCutTest, ZeroLambdaIsThresholding) {
  Rng rng(6, "test.landing.cut");
  cv::Mat grid(30, 40, CV_32FC1);
  for (auto it = grid.begin<float>(); it != grid.end<float>(); ++it)
    *it = static_cast<float>(rng.Uniform(0, 30));
  const cv::Mat labels = MinCutLabels(grid, 12, 0);
  const cv::Mat thresholded = grid > 12;
  EXPECT_EQ(cv::countNonZero(labels != thresholded), 0);
  // A tiny lambda changes nothing where every pixel is far from tau.
  EXPECT_EQ(cv::countNonZero(MinCutLabels(grid, 12, 1e-9) != thresholded), 0);
}

TEST(ObstacleCutTest, PottsWeightFillsHolesAndDropsSpecks) {
  cv::Mat grid(40, 40, CV_32FC1, cv::Scalar(0));
  grid(cv::Rect(10, 10, 12, 12)).setTo(40);  // an obstacle
  grid.at<float>(15, 15) = 0;                // with a hole
  grid.at<float>(33, 33) = 20;               // a speck of noise
  const cv::Mat labels = MinCutLabels(grid, 12, 4);
  EXPECT_EQ(labels.at<uchar>(15, 15), 255);
  EXPECT_EQ(labels.at<uchar>(33, 33), 0);
  EXPECT_EQ(cv::countNonZero(labels), 144);
  ObstacleCutOptions o;
  cv::Mat full;
  cv::resize(grid, full, cv::Size(160, 160), 0, 0, cv::INTER_NEAREST);
  EXPECT_EQ(SegmentObstacles(full, o).size(), cv::Size(40, 40));
}

TEST(FreeSpaceDistanceTest, OnePixelObstacleGivesEuclideanDistance) {
  cv::Mat mask(61, 81, CV_8UC1, cv::Scalar(0));
  mask.at<uchar>(30, 40) = 255;
  const cv::Mat d = FreeSpaceDistance(mask);
  double worst = 0;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      const double to_obstacle = std::hypot(x - 40, y - 30);
      const double to_border = std::min({x + 1, mask.cols - x, y + 1, mask.rows - y});
      worst =
          std::max(worst, std::abs(d.at<float>(y, x) - std::min(to_obstacle, double(to_border))));
    }
  }
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(d.at<float>(30, 40), 0.0f);
}

TEST(SpotSelectorTest, ChoosesTheCentreOfTheLargestFreeDisc) {
  // Obstacles everywhere but a disc of radius 20 cells around (100, 40) and
  // a smaller one of radius 10 nearer the centre.
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(255));
  cv::circle(mask, {100, 40}, 20, 0, cv::FILLED);
  cv::circle(mask, {70, 70}, 10, 0, cv::FILLED);
  SpotSelector selector({});
  const SpotChoice c = selector.Update(mask, 4, nullptr);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.spot_px.x, 4 * 100.5 - 0.5, 4.0);
  EXPECT_NEAR(c.spot_px.y, 4 * 40.5 - 0.5, 4.0);
  EXPECT_NEAR(c.clearance_px, 4 * 21.0, 4.0);
  // Nothing free: nothing found.
  EXPECT_FALSE(
      SpotSelector({}).Update(cv::Mat(120, 160, CV_8UC1, cv::Scalar(255)), 4, nullptr).found);
}

TEST(SpotSelectorTest, AveragesMapsCarriedIntoTheCurrentFrame) {
  // The same ground disc seen while the view slides 8 frame px per frame
  // (2 cells): registered through H, the ten maps agree and the average is
  // the single map's; unregistered (no H), they smear and the clearance
  // drops.
  SpotSelectionOptions o;
  SpotSelector registered(o), unregistered(o);
  SpotChoice a, b;
  for (int k = 0; k < 10; ++k) {
    cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(255));
    cv::circle(mask, {60 + 2 * k, 60}, 25, 0, cv::FILLED);
    const cv::Matx33d H = Translation(8, 0);
    a = registered.Update(mask, 4, k > 0 ? &H : nullptr);
    b = unregistered.Update(mask, 4, nullptr);
  }
  const double single = 4 * 26.0;
  EXPECT_NEAR(a.clearance_px, single, 4.0);
  EXPECT_NEAR(a.spot_px.x, 4 * (60 + 18 + 0.5) - 0.5, 4.0);
  EXPECT_LT(b.clearance_px, single - 8.0);
}

TEST(SpotSelectorTest, PrefersSpotsNearTheCentre) {
  // Two equal free discs: lambda_c picks the one nearer c.
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(255));
  cv::circle(mask, {30, 60}, 15, 0, cv::FILLED);
  cv::circle(mask, {110, 60}, 15, 0, cv::FILLED);
  const SpotChoice left = SpotSelector({}).Update(mask, 4, nullptr, cv::Point2d(100, 240));
  const SpotChoice right = SpotSelector({}).Update(mask, 4, nullptr, cv::Point2d(540, 240));
  EXPECT_LT(left.spot_px.x, 320);
  EXPECT_GT(right.spot_px.x, 320);
}

// A frame of a 60 degree camera looking straight down, the image's top
// towards the nose (camera x right, y down, z along the optical axis, in
// body axes x forward, y left, z up).
render::Frame DownwardFrame() {
  render::Frame frame;
  frame.camera_model = render::CameraModel::FromFovy(60.0, kFrameWidth, kFrameHeight);
  Mat3 R_body_cam;
  R_body_cam << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  frame.camera_model.SetMount(Vec3::Zero(), R_body_cam);
  return frame;
}

VehicleState HoverAt30m() {
  VehicleState nav;
  nav.p_world = Vec3(0, 0, 30);
  return nav;
}

TEST(LandingSpotFinderTest, AvoidsAWalkerOnDriftingGround) {
  // The hovering camera's view drifts over textured ground; a walker (a
  // patch of far-off grey) crosses the left half. The obstacle mask holds
  // the walker, not the registered ground, and the spot keeps away from it.
  const cv::Mat texture = AerialTexture(41);
  LandingSpotFinder finder({});
  render::Frame frame = DownwardFrame();
  const VehicleState nav = HoverAt30m();
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  LandingSpot spot;
  cv::Rect walker;
  for (int k = 0; k < 30; ++k) {
    H_frame_ref = Translation(0.7, 0.3) * H_frame_ref;
    cv::Mat image = FrameThrough(texture, H_frame_ref);
    walker = cv::Rect(120 + 3 * k, 200, 14, 30);
    testing::PaintObject(image(walker));
    frame.image = image;
    frame.stamp = k * 100000;
    spot = finder.Process(frame, nav);
  }
  ASSERT_TRUE(spot.motion.valid);
  ASSERT_TRUE(spot.found);
  // The walker's cells are obstacle; almost all of the ground is free.
  const cv::Rect cells(walker.x / 4, walker.y / 4, walker.width / 4, walker.height / 4);
  EXPECT_GT(cv::countNonZero(spot.obstacle_mask(cells)), cells.area() / 2);
  EXPECT_LT(cv::countNonZero(spot.obstacle_mask), 4 * cells.area());
  const cv::Point2d w(walker.x + 0.5 * walker.width, walker.y + 0.5 * walker.height);
  EXPECT_GT(std::hypot(spot.spot_px.x - w.x, spot.spot_px.y - w.y), 100);
  EXPECT_GT(spot.clearance_m, 3.0);
  EXPECT_TRUE(spot.accepted);
  ASSERT_TRUE(spot.ground_world.has_value());
  EXPECT_NEAR(spot.ground_world->z(), 0.0, 1e-9);
  // The spot's ground point projects back onto the spot.
  const CameraPose pose = CameraPoseOf(frame.camera_model, nav);
  const std::optional<Vec2> back = frame.camera_model.Project(pose.ToCamera(*spot.ground_world));
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->x(), spot.spot_px.x, 1e-6);
  EXPECT_NEAR(back->y(), spot.spot_px.y, 1e-6);
  EXPECT_LT(spot.target_clearance_m, 0);  // no target given

  // The controller's committed spot: clear at the chosen spot (the next
  // frame), blocked on the walker (the one after, the walker 3 px on).
  const auto next_frame = [&](int k) {
    H_frame_ref = Translation(0.7, 0.3) * H_frame_ref;
    cv::Mat image = FrameThrough(texture, H_frame_ref);
    walker = cv::Rect(120 + 3 * k, 200, 14, 30);
    testing::PaintObject(image(walker));
    frame.image = image;
  };
  next_frame(30);
  const LandingSpot at_spot = finder.Process(frame, nav, spot.ground_world);
  next_frame(31);
  const Vec3 ray = pose.R_world_cam *
                   frame.camera_model.Unproject(
                       Vec2(walker.x + 0.5 * walker.width, walker.y + 0.5 * walker.height), 1.0);
  const Vec3 on_walker = pose.p_world_cam + (-pose.p_world_cam.z() / ray.z()) * ray;
  const LandingSpot at_walker = finder.Process(frame, nav, on_walker);
  EXPECT_GT(at_spot.target_clearance_m, 3.0);
  EXPECT_LT(at_walker.target_clearance_m, 1.0);
  EXPECT_GE(at_walker.target_clearance_m, 0.0);
  const LandingSpotEstimate message = ToMessage(at_spot, frame.valid);
  EXPECT_TRUE(message.valid && message.found && message.accepted);
  EXPECT_EQ(message.spot_world, *at_spot.ground_world);
  EXPECT_EQ(message.target_clearance_m, at_spot.target_clearance_m);
}

// The scene drifts under a camera whose pixels carry fixed offsets (sigma
// 8 grey levels); registration by the true motion. After 300 frames the
// estimated offsets match the pattern: residual within 30 % RMS, correlation
// at least 0.9 (interior, where the motion has shown each pixel's
// neighbours).
TEST(SceneNucTest, LearnsTheFixedPatternFromTheMovingScene) {
  const cv::Mat texture = AerialTexture(51);
  Rng rng(8, "test.landing.fpn");
  cv::Mat pattern(kFrameHeight, kFrameWidth, CV_32FC1);
  for (auto it = pattern.begin<float>(); it != pattern.end<float>(); ++it) {
    *it = static_cast<float>(rng.Normal(0, 8));
  }
  pattern -= cv::mean(pattern)[0];
  SceneNuc nuc({});
  cv::Point2d at(0, 0);
  for (int k = 0; k < 300; ++k) {
    // A Lissajous wander of up to 25 px, 0.5 to 3 px per frame.
    const cv::Point2d next(25 * std::sin(0.05 * k), 25 * std::sin(0.083 * k + 1));
    const cv::Matx33d H = Translation(next.x - at.x, next.y - at.y);
    at = next;
    cv::Mat clean = FrameThrough(texture, Translation(at.x, at.y)), raw;
    clean.convertTo(raw, CV_32F);
    raw += pattern;
    const cv::Mat corrected = nuc.Correct(raw);
    nuc.Update(corrected, k > 0 ? &H : nullptr);
  }
  const cv::Rect inner(40, 40, kFrameWidth - 80, kFrameHeight - 80);
  const cv::Mat o = nuc.offsets()(inner), f = pattern(inner);
  const cv::Mat residual = o - f;
  const double rms_f = std::sqrt(cv::mean(f.mul(f))[0]);
  const double rms_r = std::sqrt(cv::mean(residual.mul(residual))[0]);
  EXPECT_LE(rms_r, 0.3 * rms_f) << rms_r << " of " << rms_f;
  cv::Scalar mo, so, mf, sf;
  cv::meanStdDev(o, mo, so);
  cv::meanStdDev(f, mf, sf);
  const double corr = cv::mean((o - mo[0]).mul(f - mf[0]))[0] / (so[0] * sf[0]);
  EXPECT_GE(corr, 0.9) << corr;
  EXPECT_NEAR(cv::mean(nuc.offsets())[0], 0.0, 1e-3);
}

TEST(SceneNucTest, GateKeepsAMoverOutOfTheOffsets) {
  // A static camera with no pattern and a bright block moving across: with
  // the gate, the block leaves no trace in the offsets.
  SceneNuc nuc({});
  const cv::Matx33d still = cv::Matx33d::eye();
  for (int k = 0; k < 60; ++k) {
    cv::Mat raw(120, 160, CV_32FC1, cv::Scalar(100));
    raw(cv::Rect(10 + 2 * k, 50, 12, 12)).setTo(180);
    nuc.Update(nuc.Correct(raw), k > 0 ? &still : nullptr);
  }
  double lo, hi;
  cv::minMaxLoc(nuc.offsets(), &lo, &hi);
  EXPECT_LT(std::max(-lo, hi), 1e-3);
}

TEST(LandingSpotFinderTest, ThermalPathCorrectsThePatternAndFindsTheWalker) {
  // The same hover through a thermal camera with fixed-pattern offsets
  // (sigma 6): the non-uniformity correction and grid-based motion keep the
  // ground registered, the walker is an obstacle and the ground mostly not.
  const cv::Mat texture = AerialTexture(43);
  Rng rng(9, "test.landing.ir");
  cv::Mat pattern(kFrameHeight, kFrameWidth, CV_16SC1);
  for (auto it = pattern.begin<short>(); it != pattern.end<short>(); ++it) {
    *it = static_cast<short>(std::lround(rng.Normal(0, 6)));
  }
  LandingSpotOptions o;
  o.nuc = true;
  o.stabilizer.grid_step_px = 32;
  ASSERT_TRUE(o.Validate().ok());
  LandingSpotFinder finder(o);
  render::Frame frame = DownwardFrame();
  const VehicleState nav = HoverAt30m();
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  LandingSpot spot;
  cv::Rect walker;
  for (int k = 0; k < 60; ++k) {
    H_frame_ref = Translation(0.8 * std::cos(0.1 * k), 0.8 * std::sin(0.1 * k)) * H_frame_ref;
    cv::Mat image = FrameThrough(texture, H_frame_ref);
    walker = cv::Rect(120 + 2 * k, 200, 14, 30);
    testing::PaintObject(image(walker));
    cv::add(image, pattern, image, cv::noArray(), CV_8U);
    frame.image = image;
    frame.stamp = k * 100000;
    spot = finder.Process(frame, nav);
    ASSERT_TRUE(k == 0 || spot.motion.valid)
        << k << ": " << EgoMotionFailureName(spot.motion.failure);
  }
  const cv::Rect cells(walker.x / 4, walker.y / 4, walker.width / 4, walker.height / 4);
  EXPECT_GT(cv::countNonZero(spot.obstacle_mask(cells)), cells.area() / 2);
  EXPECT_LT(cv::countNonZero(spot.obstacle_mask), 4 * cells.area());
  EXPECT_TRUE(spot.found);
  EXPECT_GT(finder.stage_ms()[static_cast<int>(LandingStage::kNuc)], 0.0);
}

TEST(LandingSpotFinderTest, ABlindCameraNeverReportsFreeGround) {
  // Black frames cannot be registered: no spot, ever. Textured ones give a
  // spot from the tenth registered frame on, and a black frame between
  // restarts the count.
  LandingSpotFinder finder({});
  render::Frame frame = DownwardFrame();
  const VehicleState nav = HoverAt30m();
  frame.image = cv::Mat(kFrameHeight, kFrameWidth, CV_8UC1, cv::Scalar(0));
  for (int k = 0; k < 30; ++k) EXPECT_FALSE(finder.Process(frame, nav).found) << k;
  const cv::Mat texture = AerialTexture(47);
  cv::Matx33d H = cv::Matx33d::eye();
  const auto textured = [&] {
    H = Translation(0.5, 0.2) * H;
    frame.image = FrameThrough(texture, H);
    return finder.Process(frame, nav);
  };
  EXPECT_FALSE(textured().found);  // the first: nothing to register against
  for (int k = 1; k < 10; ++k) EXPECT_FALSE(textured().found) << k;
  EXPECT_TRUE(textured().found);
  frame.image = cv::Mat(kFrameHeight, kFrameWidth, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(finder.Process(frame, nav).found);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(textured().found) << k;
}

TEST(LandingSpotOptionsTest, DefaultsAreThePapersAndValid) {
  const LandingSpotOptions o;
  EXPECT_TRUE(o.Validate().ok());
  EXPECT_EQ(o.stabilizer.corner_response, CornerResponse::kHarris);
  EXPECT_EQ(o.stabilizer.max_corners, 150);
  EXPECT_EQ(o.stabilizer.min_distance_px, 40);
  EXPECT_TRUE(o.stabilizer.keep_tracks);
  EXPECT_EQ(o.background.alpha, 0.1);
  EXPECT_EQ(o.selection.history, 10);
  EXPECT_EQ(o.required_radius_m, 3.0);
  LandingSpotOptions bad;
  bad.cut.lambda = -1;
  EXPECT_EQ(bad.Validate().message(), "obstacle_cut: lambda must be >= 0, got -1");
}

}  // namespace
}  // namespace uavtb::perception
