#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "support/ego_scene.h"
#include "uavtb/core/rng.h"
#include "uavtb/perception/stabilize/stabilizer.h"

namespace uavtb::perception {
namespace {

using testing::AboutCentre;
using testing::AerialTexture;
using testing::FrameThrough;
using testing::kFrameHeight;
using testing::kFrameWidth;
using testing::Translation;

cv::Point2d Map(const cv::Matx33d& H, double x, double y) {
  const cv::Vec3d p = H * cv::Vec3d(x, y, 1);
  return {p[0] / p[2], p[1] / p[2]};
}

// 0, step, 2 step, ... and the last index.
std::vector<int> GridCoords(int n, int step) {
  std::vector<int> v;
  for (int i = 0; i < n - 1; i += step) v.push_back(i);
  v.push_back(n - 1);
  return v;
}

// Largest distance between where the two homographies send the points of a
// 32 px grid over the frame, its corners included.
double MaxTransferGapPx(const cv::Matx33d& a, const cv::Matx33d& b) {
  double gap = 0;
  for (int y : GridCoords(kFrameHeight, 32)) {
    for (int x : GridCoords(kFrameWidth, 32)) {
      const cv::Point2d d = Map(a, x, y) - Map(b, x, y);
      gap = std::max(gap, std::hypot(d.x, d.y));
    }
  }
  return gap;
}

struct KnownMotion {
  const char* name;
  cv::Matx33d H_curr_prev;
};

void PrintTo(const KnownMotion& m, std::ostream* os) { *os << m.name; }

// The scene moves in the image by H between the frames; the frame before is
// itself slightly off the reference so that both go through interpolation.
const KnownMotion kMotions[] = {
    {"translation", Translation(3.4, -2.7)},
    {"rotation", AboutCentre(1.5, 1.0, 0.8, 0.3)},
    {"scale", AboutCentre(0.0, 1.02, -0.6, 1.1)},
    {"perspective", AboutCentre(0.4, 1.005, 2.0, -1.0, 2e-5, -1.5e-5)},
};

class KnownMotionTest : public ::testing::TestWithParam<KnownMotion> {};

TEST_P(KnownMotionTest, EstimateMapsPointsWithinAThirdOfAPixel) {
  const cv::Mat texture = AerialTexture(7);
  const cv::Matx33d H_prev_ref = Translation(0.25, -0.4);
  const cv::Mat prev = FrameThrough(texture, H_prev_ref);
  const cv::Mat curr = FrameThrough(texture, GetParam().H_curr_prev * H_prev_ref);
  for (int downscale : {2, 1}) {
    for (HomographyFit fit : {HomographyFit::kOpenCv, HomographyFit::kDlt, HomographyFit::kDltLm}) {
      StabilizerOptions opt;
      opt.downscale = downscale;
      opt.fit = fit;
      ASSERT_TRUE(opt.Validate().ok());
      const EgoMotion m = CreateStabilizer(opt)->Estimate(prev, curr);
      ASSERT_TRUE(m.valid) << GetParam().name << ": " << EgoMotionFailureName(m.failure);
      EXPECT_EQ(m.failure, EgoMotionFailure::kNone);
      EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, GetParam().H_curr_prev), 0.3)
          << GetParam().name << ", downscale " << downscale << ", fit " << HomographyFitName(fit);
      EXPECT_NEAR(m.H_curr_prev(2, 2), 1.0, 1e-12);
      EXPECT_GE(m.inliers, opt.min_inliers);
      EXPECT_LE(m.inliers, m.tracks);
      EXPECT_LE(m.tracks, m.corners);
      EXPECT_LT(m.rms_px, 0.5);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Motions, KnownMotionTest, ::testing::ValuesIn(kMotions),
                         [](const ::testing::TestParamInfo<KnownMotion>& info) {
                           return std::string(info.param.name);
                         });

TEST(StabilizerTest, TranslationSignFollowsTheScene) {
  // The scene moves 5 px right in the image: x_curr = x_prev + 5.
  const cv::Mat texture = AerialTexture(3);
  const cv::Mat prev = FrameThrough(texture, cv::Matx33d::eye());
  const cv::Mat curr = FrameThrough(texture, Translation(5, 0));
  const EgoMotion m = CreateStabilizer({})->Estimate(prev, curr);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.H_curr_prev(0, 2), 5.0, 0.1);
  EXPECT_NEAR(m.H_curr_prev(1, 2), 0.0, 0.1);
}

TEST(StabilizerTest, MovingObjectIsAnOutlier) {
  const cv::Mat texture = AerialTexture(11);
  const cv::Matx33d H = AboutCentre(0.5, 1.01, 2.5, 1.5);
  const cv::Mat prev = FrameThrough(texture, cv::Matx33d::eye());
  cv::Mat curr = FrameThrough(texture, H);
  // A large vehicle (6 % of the frame) that moved against the scene, pasted
  // with the texture it carries, so its corners move the wrong way.
  const cv::Rect from(230, 190, 160, 120), to(270, 175, 160, 120);
  prev(from).copyTo(curr(to));
  const EgoMotion m = CreateStabilizer({})->Estimate(prev, curr);
  ASSERT_TRUE(m.valid);
  EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, H), 0.3);
  EXPECT_LT(m.inliers, m.tracks);
}

TEST(StabilizerTest, UpdateTracksAFrameSequence) {
  const cv::Mat texture = AerialTexture(5);
  auto stabilizer = CreateStabilizer({});
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  const EgoMotion first = stabilizer->Update(FrameThrough(texture, H_frame_ref));
  EXPECT_FALSE(first.valid);
  EXPECT_EQ(first.failure, EgoMotionFailure::kNoPreviousFrame);
  for (int i = 0; i < 5; ++i) {
    const cv::Matx33d step = AboutCentre(0.2 * i, 1.0 + 0.003 * i, 1.7, -0.9 + 0.5 * i);
    H_frame_ref = step * H_frame_ref;
    const EgoMotion m = stabilizer->Update(FrameThrough(texture, H_frame_ref));
    ASSERT_TRUE(m.valid) << "frame " << i + 1 << ": " << EgoMotionFailureName(m.failure);
    EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, step), 0.3) << "frame " << i + 1;
  }
}

// The landing paper's tracking (Eendebak et al., SPIE 8741): Harris corners,
// the 150 strongest at least 40 px apart, tracks kept and re-detected below
// 100 good ones or every 20 frames, the inliers refitted by the DLT. "The
// strongest" has no relative floor: quality_level only drops the flat.
StabilizerOptions LandingTracking() {
  StabilizerOptions opt;
  opt.quality_level = 1e-4;
  opt.corner_response = CornerResponse::kHarris;
  opt.harris_k = 0.04;
  opt.max_corners = 150;
  opt.min_distance_px = 40;
  opt.keep_tracks = true;
  opt.redetect_below_tracks = 100;
  opt.redetect_every_frames = 20;
  opt.fit = HomographyFit::kDlt;
  return opt;
}

TEST(StabilizerTest, HarrisCornersAreAtMost150AndAtLeast40PxApart) {
  const StabilizerOptions opt = LandingTracking();
  ASSERT_TRUE(opt.Validate().ok());
  for (int downscale : {1, 2}) {
    StabilizerOptions o = opt;
    o.downscale = downscale;
    auto stabilizer = CreateStabilizer(o);
    stabilizer->Update(FrameThrough(AerialTexture(13), cv::Matx33d::eye()));
    const std::vector<cv::Point2f> points = stabilizer->Points();
    EXPECT_LE(points.size(), 150u);
    EXPECT_GT(points.size(), 100u) << "a textured frame holds more than the re-detection count";
    double closest = 1e9;
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        closest = std::min<double>(closest, cv::norm(points[i] - points[j]));
      }
    }
    EXPECT_GE(closest, 40.0 - 1e-3) << "downscale " << downscale;
  }
}

TEST(StabilizerTest, KeptTracksAreRedetectedEveryTwentyFrames) {
  // A slow drift keeps every track good: the corners are re-detected at
  // frames 20 and 40 and nowhere else, and the kept tracks follow the scene.
  const cv::Mat texture = AerialTexture(17);
  auto stabilizer = CreateStabilizer(LandingTracking());
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  EXPECT_TRUE(stabilizer->Update(FrameThrough(texture, H_frame_ref)).redetected);
  for (int frame = 1; frame <= 45; ++frame) {
    const cv::Matx33d step = Translation(0.6, -0.3);
    H_frame_ref = step * H_frame_ref;
    const std::vector<cv::Point2f> before = stabilizer->Points();
    const EgoMotion m = stabilizer->Update(FrameThrough(texture, H_frame_ref));
    ASSERT_TRUE(m.valid) << frame << ": " << EgoMotionFailureName(m.failure);
    EXPECT_GE(m.good_tracks, 100) << frame;
    EXPECT_EQ(m.redetected, frame % 20 == 0) << frame;
    EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, step), 0.3) << frame;
    if (!m.redetected) {
      // The points carried on are the ones before, moved with the scene.
      const std::vector<cv::Point2f> after = stabilizer->Points();
      ASSERT_LE(after.size(), before.size());
      EXPECT_EQ(static_cast<int>(after.size()), m.good_tracks);
    }
  }
}

TEST(StabilizerTest, KeptTracksAreRedetectedWhenFewerThan100Survive) {
  // From frame 3 on a growing band of the frame goes flat (the view slides
  // onto a textureless roof): tracks there are lost, and the corners are
  // re-detected exactly at the frames where fewer than 100 survive (or 20
  // frames after the last detection).
  const cv::Mat texture = AerialTexture(19);
  auto stabilizer = CreateStabilizer(LandingTracking());
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  stabilizer->Update(FrameThrough(texture, H_frame_ref));
  int since_detection = 0, by_count = 0;
  for (int frame = 1; frame <= 30; ++frame) {
    H_frame_ref = Translation(0.5, 0.4) * H_frame_ref;
    cv::Mat image = FrameThrough(texture, H_frame_ref);
    if (frame >= 3) {
      const int band = std::min(kFrameWidth - 200, 90 * (frame - 2));
      image(cv::Rect(0, 0, band, kFrameHeight)).setTo(128);
    }
    const EgoMotion m = stabilizer->Update(image);
    ++since_detection;
    const bool expected = m.good_tracks < 100 || since_detection == 20;
    EXPECT_EQ(m.redetected, expected)
        << "frame " << frame << ", " << m.good_tracks << " good tracks";
    if (m.redetected) {
      by_count += since_detection < 20;
      since_detection = 0;
    }
  }
  EXPECT_GE(by_count, 2) << "the band must force re-detections by count";
}

TEST(StabilizerTest, AGridOfPointsTracksAViewWithFixedPatternNoise) {
  // Thermal frames: the fixed pattern stays put while the scene moves, and
  // would make false corners; a fixed grid of points needs no corners.
  const cv::Mat texture = AerialTexture(23);
  Rng rng(4, "test.stabilize.fpn");
  cv::Mat pattern(kFrameHeight, kFrameWidth, CV_16SC1);
  for (auto it = pattern.begin<short>(); it != pattern.end<short>(); ++it) {
    *it = static_cast<short>(std::lround(rng.Normal(0, 6)));
  }
  const auto with_pattern = [&](const cv::Mat& clean) {
    cv::Mat out;
    cv::add(clean, pattern, out, cv::noArray(), CV_8U);
    return out;
  };
  StabilizerOptions opt;
  opt.grid_step_px = 32;
  ASSERT_TRUE(opt.Validate().ok());
  const cv::Matx33d H = AboutCentre(0.3, 1.003, 2.2, -1.4);
  auto stabilizer = CreateStabilizer(opt);
  stabilizer->Update(with_pattern(FrameThrough(texture, cv::Matx33d::eye())));
  EXPECT_EQ(stabilizer->Points().size(), 20u * 15u);
  const EgoMotion m = stabilizer->Update(with_pattern(FrameThrough(texture, H)));
  ASSERT_TRUE(m.valid) << EgoMotionFailureName(m.failure);
  EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, H), 0.3);
}

TEST(StabilizerTest, TexturelessFrameIsInvalid) {
  const cv::Mat flat(kFrameHeight, kFrameWidth, CV_8UC1, cv::Scalar(128));
  const EgoMotion m = CreateStabilizer({})->Estimate(flat, flat);
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.failure, EgoMotionFailure::kTooFewCorners);
  EXPECT_EQ(m.H_curr_prev, cv::Matx33d::eye());
  EXPECT_EQ(m.corners, 0);
}

TEST(StabilizerTest, UnrelatedFramesAreInvalid) {
  // Two different scenes: the tracks agree on no homography.
  const cv::Mat a = FrameThrough(AerialTexture(21), cv::Matx33d::eye());
  const cv::Mat b = FrameThrough(AerialTexture(22), cv::Matx33d::eye());
  const EgoMotion m = CreateStabilizer({})->Estimate(a, b);
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.H_curr_prev, cv::Matx33d::eye());
}

TEST(StabilizerTest, DegenerateInputIsAValueNotACrash) {
  const cv::Mat good = FrameThrough(AerialTexture(2), cv::Matx33d::eye());
  auto stabilizer = CreateStabilizer({});
  const cv::Mat colour(kFrameHeight, kFrameWidth, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat tiny(8, 8, CV_8UC1, cv::Scalar(9));
  const cv::Mat wide16(kFrameHeight, kFrameWidth, CV_16UC1, cv::Scalar(9));
  cv::Mat half;
  cv::resize(good, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  for (const cv::Mat* bad : {&colour, &tiny, &wide16}) {
    EXPECT_EQ(stabilizer->Estimate(good, *bad).failure, EgoMotionFailure::kBadInput);
    EXPECT_EQ(stabilizer->Estimate(*bad, good).failure, EgoMotionFailure::kBadInput);
  }
  EXPECT_EQ(stabilizer->Estimate(good, cv::Mat()).failure, EgoMotionFailure::kBadInput);
  EXPECT_EQ(stabilizer->Estimate(good, half).failure, EgoMotionFailure::kBadInput);

  // Update: a bad frame is reported and skipped; the sequence goes on from
  // the last good frame. A size change restarts it.
  EXPECT_EQ(stabilizer->Update(good).failure, EgoMotionFailure::kNoPreviousFrame);
  EXPECT_EQ(stabilizer->Update(cv::Mat()).failure, EgoMotionFailure::kBadInput);
  EXPECT_EQ(stabilizer->Update(colour).failure, EgoMotionFailure::kBadInput);
  EXPECT_TRUE(stabilizer->Update(good).valid);
  EXPECT_EQ(stabilizer->Update(half).failure, EgoMotionFailure::kNoPreviousFrame);
  EXPECT_TRUE(stabilizer->Update(half).valid);
  stabilizer->Reset();
  EXPECT_EQ(stabilizer->Update(half).failure, EgoMotionFailure::kNoPreviousFrame);
}

TEST(StabilizerTest, UpdateCopiesTheFrame) {
  // The caller may reuse its frame buffer: Update keeps its own copy.
  const cv::Mat texture = AerialTexture(4);
  for (int downscale : {1, 2}) {
    StabilizerOptions opt;
    opt.downscale = downscale;
    auto stabilizer = CreateStabilizer(opt);
    cv::Mat buffer = FrameThrough(texture, cv::Matx33d::eye());
    stabilizer->Update(buffer);
    FrameThrough(texture, Translation(2, 1)).copyTo(buffer);
    const EgoMotion m = stabilizer->Update(buffer);
    ASSERT_TRUE(m.valid);
    EXPECT_LT(MaxTransferGapPx(m.H_curr_prev, Translation(2, 1)), 0.3) << downscale;
  }
}

TEST(StabilizerTest, Deterministic) {
  const cv::Mat texture = AerialTexture(9);
  const cv::Mat prev = FrameThrough(texture, cv::Matx33d::eye());
  const cv::Mat curr = FrameThrough(texture, AboutCentre(0.7, 1.01, 1.3, -2.2, 1e-5, 0));
  auto a = CreateStabilizer({});
  auto b = CreateStabilizer({});
  const EgoMotion ma = a->Estimate(prev, curr);
  const EgoMotion mb = b->Estimate(prev, curr);
  const EgoMotion ma2 = a->Estimate(prev, curr);
  b->Update(prev);
  const EgoMotion mu = b->Update(curr);
  // Whatever OpenCV's thread count.
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const EgoMotion single = CreateStabilizer({})->Estimate(prev, curr);
  cv::setNumThreads(threads);
  ASSERT_TRUE(ma.valid);
  for (const EgoMotion* other : {&mb, &ma2, &mu, &single}) {
    EXPECT_EQ(ma.H_curr_prev, other->H_curr_prev);  // bit for bit
    EXPECT_EQ(ma.inliers, other->inliers);
    EXPECT_EQ(ma.tracks, other->tracks);
    EXPECT_EQ(ma.rms_px, other->rms_px);
  }
}

TEST(StabilizerTest, ValidateNamesTheOption) {
  EXPECT_TRUE(StabilizerOptions{}.Validate().ok());
  struct Bad {
    const char* name;
    std::function<void(StabilizerOptions&)> set;
  };
  const Bad bad[] = {
      {"downscale", [](StabilizerOptions& o) { o.downscale = 0; }},
      {"max_corners", [](StabilizerOptions& o) { o.max_corners = 3; }},
      {"quality_level", [](StabilizerOptions& o) { o.quality_level = 0; }},
      {"quality_level", [](StabilizerOptions& o) { o.quality_level = 1.5; }},
      {"min_distance_px", [](StabilizerOptions& o) { o.min_distance_px = -1; }},
      {"corner_block_size", [](StabilizerOptions& o) { o.corner_block_size = 1; }},
      {"corner_level", [](StabilizerOptions& o) { o.corner_level = 4; }},
      {"lk_window_px", [](StabilizerOptions& o) { o.lk_window_px = 2; }},
      {"pyramid_levels", [](StabilizerOptions& o) { o.pyramid_levels = -1; }},
      {"lk_max_iterations", [](StabilizerOptions& o) { o.lk_max_iterations = 0; }},
      {"lk_epsilon_px", [](StabilizerOptions& o) { o.lk_epsilon_px = 0; }},
      {"ransac_reproj_threshold_px",
       [](StabilizerOptions& o) { o.ransac_reproj_threshold_px = 0; }},
      {"ransac_reproj_threshold_px",
       [](StabilizerOptions& o) { o.ransac_reproj_threshold_px = std::nan(""); }},
      {"min_inliers", [](StabilizerOptions& o) { o.min_inliers = 3; }},
      {"min_inliers", [](StabilizerOptions& o) { o.min_inliers = 300; }},
      {"max_area_change", [](StabilizerOptions& o) { o.max_area_change = 0.5; }},
  };
  for (const Bad& b : bad) {
    StabilizerOptions opt;
    b.set(opt);
    const Status s = opt.Validate();
    EXPECT_FALSE(s.ok()) << b.name;
    EXPECT_NE(s.message().find(b.name), std::string::npos) << s.message();
    EXPECT_EQ(s.message().rfind("stabilizer: ", 0), 0u) << s.message();
  }
}

}  // namespace
}  // namespace uavtb::perception
