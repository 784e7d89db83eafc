// The leader_moments pipeline through its public factory, on synthetic
// frames (leader_moments_scene.h): acquisition where the topology expects
// the leader, a leader that stays still in a panning view is never absorbed
// by the background model (all three subtractors), range from the table's
// scale, identification, dropped frames, and options.
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/leader_moments_scene.h"
#include "uavtb/perception/pipeline/leader_moments_internal.h"

namespace uavtb::perception {
namespace {

using testing::LeaderScene;
using testing::Shape;

constexpr double kSpanM = 2.0;
constexpr double kRange0 = 20.0;  // the table's renders: 40 px wide at scale 1
const cv::Point2d kCentre(319.5, 239.5);

LeaderMomentsOptions Options(BgsubMethod bgsub = BgsubMethod::kApproxMedian) {
  LeaderMomentsOptions o;
  o.bgsub = bgsub;
  o.tracker.leader_span_m = kSpanM;
  return o;
}

cv::Mat Grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

// A table of the hexa at scale 1 (kRange0), cut from the scene's sky as the
// builder cuts rendered ones: one entry per pixel shift (so the test sees
// nothing the table lacks but the scale).
std::shared_ptr<const PoseTable> HexaTable(const LeaderMomentsOptions& o) {
  PoseTableOptions t;
  t.reference_range_m = kRange0;
  auto table = CreatePoseTable(t).value();
  const LeaderScene scene;
  const cv::Mat sky = Grey(scene.Frame({0, 0}, kCentre, 0));
  for (int k = 0; k < 4; ++k) {
    const cv::Mat frame = Grey(scene.Frame({0, 0}, kCentre + cv::Point2d(0.25 * k, 0), 1.0));
    const std::optional<LeaderSilhouette> cut = CutLeaderSilhouette(frame, sky, o);
    EXPECT_TRUE(cut.has_value());
    PoseEntry e;
    e.angles = {0, 0, 0};
    e.signature = table->signature().Compute(cut->mask);
    e.theta_rad = PrincipalAxisAngleRad(ComputeMoments(cut->mask));
    e.m00 = cut->area_px;
    EXPECT_TRUE(table->AddEntry(e).ok());
  }
  return table;
}

struct Flight {
  int frames = 0, detections = 0;
  double last_area = 0;
  LeaderEstimate last;
  bool tracking = false;
};

// Frames with the camera panning `pan` px per frame and the leader at scale
// `scale` at the principal point, the expected leader `expected_m` ahead.
Flight Fly(LeaderMomentsPipeline& p, int frames, cv::Point pan, double scale, double expected_m,
           Shape shape = Shape::kHexa) {
  const LeaderScene scene;
  Flight run;
  for (int k = 0; k < frames; ++k) {
    const render::Frame frame =
        testing::MakeFrame(scene.Frame(pan * k, kCentre, scale, shape), FromSeconds(k / 15.0));
    run.last = p.ProcessFrame(frame, testing::Ego(), Vec3(expected_m, 0, 0));
    ++run.frames;
    if (!p.last_detections().empty()) {
      ++run.detections;
      run.last_area = p.last_detections().front().area_px;
    }
    run.tracking = p.tracking();
  }
  return run;
}

TEST(LeaderMomentsTest, CoverageWeightedAreaHardlyDependsOnTheThreshold) {
  const LeaderScene scene;
  const cv::Mat sky = Grey(scene.Frame({0, 0}, kCentre, 0));
  const cv::Mat frame = Grey(scene.Frame({0, 0}, kCentre + cv::Point2d(0.3, 0.2), 1.0));
  const double truth = LeaderScene::Area(1.0);
  double weighted_lo = 10, weighted_hi = 0, count_lo = 10, count_hi = 0;
  for (const int threshold : {15, 25, 40}) {
    LeaderMomentsOptions o = Options();
    o.threshold = threshold;
    const std::optional<LeaderSilhouette> cut = CutLeaderSilhouette(frame, sky, o);
    ASSERT_TRUE(cut.has_value());
    const double weighted = cut->area_px / truth;
    EXPECT_NEAR(weighted, 1.0, 0.05) << "threshold " << threshold;
    EXPECT_NEAR(cut->centroid_px.x(), kCentre.x + 0.3, 0.15);
    cv::Mat over;
    cv::absdiff(frame, sky, over);
    const double count = cv::countNonZero(over > threshold) / truth;
    weighted_lo = std::min(weighted_lo, weighted);
    weighted_hi = std::max(weighted_hi, weighted);
    count_lo = std::min(count_lo, count);
    count_hi = std::max(count_hi, count);
  }
  // Measured: 1.043, 1.033, 1.019 weighted; 1.189, 1.017, 0.968 counted.
  EXPECT_LT(weighted_hi - weighted_lo, 0.03);
  EXPECT_GT(count_hi - count_lo, 0.15);
}

TEST(LeaderMomentsTest, RowMedianKeepsATiltedHorizonAndRemovesTheLeader) {
  // Sky 200 above a horizon tilted by 8 degrees, ground 90 below, and a
  // 40 px leader just above the horizon.
  cv::Mat clean(200, 300, CV_8UC1);
  for (int r = 0; r < clean.rows; ++r) {
    for (int c = 0; c < clean.cols; ++c) {
      clean.at<uchar>(r, c) = r > 120 + std::tan(DegToRad(8)) * (c - 150) ? 90 : 200;
    }
  }
  cv::Mat with = clean.clone();
  cv::rectangle(with, cv::Rect(130, 100, 40, 4), cv::Scalar(60), cv::FILLED);
  cv::rectangle(with, cv::Rect(145, 104, 10, 10), cv::Scalar(60), cv::FILLED);
  const cv::Rect window(60, 40, 180, 120);
  const cv::Mat median = internal::RowMedianPatch(with, window, 81);
  int wrong = 0;
  for (int r = 0; r < window.height; ++r) {
    for (int c = 0; c < window.width; ++c) {
      wrong += std::abs(median.at<uchar>(r, c) - clean(window).at<uchar>(r, c)) > 2;
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST(LeaderMomentsTest, StillLeaderInAPanningViewIsHeldByEverySubtractor) {
  for (const BgsubMethod m : {BgsubMethod::kFrameDifference, BgsubMethod::kApproxMedian,
                              BgsubMethod::kMixtureOfGaussians}) {
    const LeaderMomentsOptions o = Options(m);
    auto p = CreateLeaderMomentsPipeline(o, {}).value();
    // 90 frames (6 s) of a pan along the horizon: the approximate median
    // would absorb a still object of this contrast within ~70 frames if it
    // learned it.
    const Flight run = Fly(*p, 90, {1, 0}, 1.0, kRange0);
    EXPECT_TRUE(run.tracking) << BgsubMethodName(m);
    EXPECT_GE(run.detections, 88) << BgsubMethodName(m);
    EXPECT_NEAR(run.last_area / LeaderScene::Area(1.0), 1.0, 0.08) << BgsubMethodName(m);
    // Without a table the range comes from the width and the span.
    EXPECT_NEAR(run.last.range_m, kRange0, 1.0) << BgsubMethodName(m);
  }
}

TEST(LeaderMomentsTest, RangeFollowsTheTableScale) {
  LeaderMomentsOptions o = Options();
  const auto table = HexaTable(o);
  auto p = CreateLeaderMomentsPipeline(o, {table, table, nullptr}).value();
  // At scale 0.8 the leader is 1.25 times as far as the table's 20 m.
  const Flight run = Fly(*p, 30, {1, 0}, 0.8, 25.0);
  ASSERT_TRUE(run.tracking);
  EXPECT_TRUE(p->last_pose().valid);
  EXPECT_NEAR(p->last_pose().range_m, 25.0, 0.6);
  EXPECT_NEAR(run.last.range_m, 25.0, 0.6);
  EXPECT_LT(p->last_pose().distance, o.max_pose_distance);
}

TEST(LeaderMomentsTest, ABlobNoEntryMatchesGivesABearingOnlyWithoutRangeFromWidth) {
  LeaderMomentsOptions o = Options();
  const auto table = HexaTable(o);
  // No identification: the T-shaped blob is tracked, and matches no pose.
  auto by_width = CreateLeaderMomentsPipeline(o, {nullptr, table, nullptr}).value();
  const Flight wide = Fly(*by_width, 10, {1, 0}, 1.0, kRange0, Shape::kTee);
  ASSERT_TRUE(wide.tracking);
  EXPECT_FALSE(by_width->last_pose().valid);
  EXPECT_EQ(wide.last.state, TrackState::kTracked);  // the width gave a range
  o.range_from_width = false;
  auto bearing = CreateLeaderMomentsPipeline(o, {nullptr, table, nullptr}).value();
  const Flight narrow = Fly(*bearing, 10, {1, 0}, 1.0, kRange0, Shape::kTee);
  ASSERT_TRUE(narrow.tracking);
  ASSERT_FALSE(bearing->last_detections().empty());
  EXPECT_EQ(bearing->last_detections().front().box.width, 0.0);
  // A bearing alone never starts a filter track.
  EXPECT_EQ(narrow.last.state, TrackState::kLost);
}

TEST(LeaderMomentsTest, IdentificationRejectsAnotherShape) {
  LeaderMomentsOptions o = Options();
  const auto table = HexaTable(o);
  auto p = CreateLeaderMomentsPipeline(o, {table, table, nullptr}).value();
  const Flight other = Fly(*p, 20, {1, 0}, 1.0, kRange0, Shape::kTee);
  EXPECT_FALSE(other.tracking);
  EXPECT_EQ(other.detections, 0);
  auto q = CreateLeaderMomentsPipeline(o, {table, table, nullptr}).value();
  EXPECT_TRUE(Fly(*q, 5, {1, 0}, 1.0, kRange0).tracking);
}

TEST(LeaderMomentsTest, DroppedFramesCoastThenTheTrackIsLost) {
  auto p = CreateLeaderMomentsPipeline(Options(), {}).value();
  Flight run = Fly(*p, 10, {1, 0}, 1.0, kRange0);
  ASSERT_EQ(run.last.state, TrackState::kTracked);
  render::Frame dropped = testing::MakeFrame(cv::Mat(), FromSeconds(0.8));
  dropped.valid = false;
  EXPECT_EQ(p->ProcessFrame(dropped, testing::Ego()).state, TrackState::kCoasting);
  EXPECT_TRUE(p->last_detections().empty());
  dropped.stamp = FromSeconds(3.0);
  EXPECT_EQ(p->ProcessFrame(dropped, testing::Ego()).state, TrackState::kLost);
}

// The light brightens 2.5 times in one second (a cloud leaving the sun)
// while the camera pans. The approximate median follows a grey level per
// frame, the sky several, so without the gain compensation the model lags
// behind the light and the silhouette, cut against it, loses its brighter
// parts (15 % of its area here, a range 8 % long); divided by its gain the
// frame keeps the model's light and the leader its area.
TEST(LeaderMomentsTest, AGlobalLightChangeIsDividedOut) {
  for (const bool compensate : {true, false}) {
    LeaderMomentsOptions o = Options();
    o.compensate_gain = compensate;
    auto p = CreateLeaderMomentsPipeline(o, {}).value();
    const LeaderScene scene;
    int detections = 0;
    double worst = 0, last = 0;
    constexpr int kFrames = 60, kRampStart = 15, kRamp = 15;
    for (int k = 0; k < kFrames; ++k) {
      const double gain =
          k < kRampStart ? 1.0 : std::min(2.5, 1.0 + 1.5 * (k - kRampStart) / kRamp);
      cv::Mat image;
      scene.Frame(cv::Point(k, 0), kCentre, 1.0).convertTo(image, CV_8U, gain);
      p->ProcessFrame(testing::MakeFrame(image, FromSeconds(k / 15.0)), testing::Ego(),
                      Vec3(kRange0, 0, 0));
      if (k >= kRampStart && !p->last_detections().empty()) {
        ++detections;
        last = p->last_detections().front().area_px / LeaderScene::Area(1.0);
        worst = std::max(worst, std::abs(last - 1.0));
      }
    }
    EXPECT_TRUE(p->tracking()) << compensate;
    EXPECT_GE(detections, kFrames - kRampStart - 3) << compensate;
    if (compensate) {
      EXPECT_LT(worst, 0.08);  // within 7 % in every frame of the ramp and after
    } else {
      EXPECT_LT(last, 0.9) << "the light change should leave the model behind";
    }
  }
}

TEST(LeaderMomentsTest, WithoutAPriorAMovingLeaderIsFoundByItsMotion) {
  auto p = CreateLeaderMomentsPipeline(Options(BgsubMethod::kFrameDifference), {}).value();
  const LeaderScene scene;
  bool found = false;
  for (int k = 0; k < 10 && !found; ++k) {
    const cv::Point2d at(200 + 6 * k, 200);  // moves over a still background
    p->ProcessFrame(testing::MakeFrame(scene.Frame({0, 0}, at, 1.0), FromSeconds(k / 15.0)),
                    testing::Ego());
    found = p->tracking();
    if (found) {
      EXPECT_NEAR(p->last_detections().front().centroid_px.x(), at.x, 1.5);
    }
  }
  EXPECT_TRUE(found);
}

TEST(LeaderMomentsTest, StageTimesAreReported) {
  auto p = CreateLeaderMomentsPipeline(Options(), {}).value();
  Fly(*p, 3, {1, 0}, 1.0, kRange0);
  double total = 0;
  for (const double ms : p->last_stage_ms()) total += ms;
  EXPECT_GT(total, 0);
  EXPECT_STREQ(LeaderStageName(LeaderStage::kStabilize), "stabilize");
  EXPECT_STREQ(BgsubMethodName(BgsubMethod::kMixtureOfGaussians), "mog");
}

TEST(LeaderMomentsTest, BadOptionsAndTablesAreNamed) {
  const auto message = [](LeaderMomentsOptions o) { return o.Validate().message(); };
  LeaderMomentsOptions o = Options();
  EXPECT_TRUE(o.Validate().ok());
  o.threshold = 300;
  EXPECT_NE(message(o).find("leader_moments: threshold"), std::string::npos);
  o = Options();
  o.close_kernel_px = 4;
  EXPECT_NE(message(o).find("close_kernel_px"), std::string::npos);
  o = Options();
  o.max_pose_distance = 0;
  EXPECT_NE(message(o).find("max_pose_distance"), std::string::npos);
  o = Options();
  o.approx_median.threshold = -1;
  EXPECT_NE(message(o).find("approx_median"), std::string::npos);
  EXPECT_FALSE(CreateLeaderMomentsPipeline(o, {}).ok());

  const auto no_range = std::shared_ptr<const PoseTable>(CreatePoseTable({}).value());
  const auto made = CreateLeaderMomentsPipeline(Options(), {nullptr, no_range, nullptr});
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.status().message().find("reference range"), std::string::npos);
  o = Options();
  o.leader_object = 3;
  const auto table = HexaTable(o);
  const auto other = CreateLeaderMomentsPipeline(o, {table, nullptr, nullptr});
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("no entry of object 3"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception
