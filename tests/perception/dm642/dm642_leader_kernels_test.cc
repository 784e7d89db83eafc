// The leader_moments pipeline's DM642 kernels (dm642/leader_kernels.h)
// against the float ones: subtractors identical under ego motion, blobs with
// the same masks and boxes and coverage areas within the Q8 weights'
// rounding, components identical, hue mean shift within 1 px of the float
// tracker, the fixed-point look-up table finding the float table's entries,
// and the pipeline on the fixed kernels holding the leader as the float one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "support/ego_scene.h"
#include "support/leader_moments_scene.h"
#include "support/leader_shapes.h"
#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/perception/moments/moments.h"

namespace uavtb::perception {
namespace {

using testing::LeaderScene;

const cv::Point2d kCentre(319.5, 239.5);

cv::Mat Grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

TEST(Dm642LeaderKernels, SubtractorsEqualTheFloatOnesUnderEgoMotion) {
  const cv::Mat texture = testing::AerialTexture(21);
  Rng rng(21, "test.dm642", "pan");
  const cv::Matx33d step = testing::Translation(3.4, -1.7);
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  ApproxMedianOptions am;
  am.open_kernel_px = 3;
  FrameDifferenceOptions fd;
  auto float_am = CreateApproxMedian(am), fixed_am = CreateDm642ApproxMedian(am);
  auto float_fd = CreateFrameDifference(fd), fixed_fd = CreateDm642FrameDifference(fd);
  long foreground = 0;
  for (int i = 0; i < 20; ++i) {
    cv::Mat frame = testing::Noisy(testing::FrameThrough(texture, H_frame_ref), 2.0, rng);
    cv::circle(frame, cv::Point(200 + 9 * i, 150), 12, cv::Scalar(250), cv::FILLED);  // a mover
    const cv::Matx33d* H = i == 0 ? nullptr : &step;
    const cv::Mat a = float_am->Apply(frame, H).clone(), b = fixed_am->Apply(frame, H).clone();
    const cv::Mat c = float_fd->Apply(frame, H).clone(), d = fixed_fd->Apply(frame, H).clone();
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0) << "approx median mask, frame " << i;
    EXPECT_EQ(cv::norm(float_am->BackgroundImage(), fixed_am->BackgroundImage(), cv::NORM_INF), 0)
        << "approx median background, frame " << i;
    EXPECT_EQ(cv::norm(c, d, cv::NORM_INF), 0) << "frame difference mask, frame " << i;
    foreground += cv::countNonZero(a) + cv::countNonZero(c);
    H_frame_ref = step * H_frame_ref;
  }
  EXPECT_GT(foreground, 2000);  // the masks are not empty: the comparison means something
}

TEST(Dm642LeaderKernels, BlobsHaveTheFloatMasksAndTheirAreasWithinTheWeightsRounding) {
  const LeaderScene scene;
  const cv::Mat sky = Grey(scene.Frame({0, 0}, kCentre, 0));
  const LeaderBlobOptions o;
  const auto& fixed = *Dm642LeaderKernels();
  const auto& flt = *FloatLeaderKernels();
  int compared = 0;
  double worst_area = 0, worst_centroid = 0;
  int widest = 0;
  for (const double scale : {0.4, 1.0, 2.3, 6.5}) {  // 6.5: a blob beyond 256 px
    for (const testing::Shape shape : {testing::Shape::kHexa, testing::Shape::kTee}) {
      for (const double dx : {0.0, 0.37, 0.81}) {
        const cv::Mat frame =
            Grey(scene.Frame({0, 0}, kCentre + cv::Point2d(dx, 0.2), scale, shape));
        // Two windows: one around the leader, one that cuts it (edge blobs are left out).
        for (const cv::Rect window : {cv::Rect(200, 140, 240, 200), cv::Rect(321, 150, 150, 150),
                                      cv::Rect(4, 4, 632, 472)}) {
          const auto a = flt.Blobs(frame(window), sky(window), window.tl(), o);
          const auto b = fixed.Blobs(frame(window), sky(window), window.tl(), o);
          ASSERT_EQ(a.size(), b.size()) << "scale " << scale << " dx " << dx;
          for (size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].box, b[k].box);
            ASSERT_EQ(a[k].mask.size(), b[k].mask.size());
            EXPECT_EQ(cv::norm(a[k].mask, b[k].mask, cv::NORM_INF), 0);
            // Per rim pixel the Q8 weight is off by at most 1/512 plus the
            // reciprocal's 1/512: the rim is within the grown box's outline.
            const double rim = 2.0 * (a[k].box.width + a[k].box.height + 8);
            const double d_area = std::abs(a[k].area_px - b[k].area_px);
            EXPECT_LE(d_area, rim / 256.0);
            const double d_c = (a[k].centroid_px - b[k].centroid_px).norm();
            EXPECT_LE(d_c, 0.01);
            worst_area = std::max(worst_area, d_area / a[k].area_px);
            widest = std::max(widest, a[k].box.width);
            worst_centroid = std::max(worst_centroid, d_c);
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GE(compared, 40);
  EXPECT_GT(widest, 256);  // beyond the moments' domain: the coverage kernel takes it
  // Measured: area 9.4e-4 relative (the smallest blob), centroid 2.5e-3 px.
  std::printf(
      "compared %d blobs (up to %d px wide): worst area %.2e (relative), centroid %.2e px\n",
      compared, widest, worst_area, worst_centroid);
}

TEST(Dm642LeaderKernels, ComponentsEqualOpenCvsOnAWindowOfAMask) {
  cv::Mat mask = cv::Mat::zeros(120, 170, CV_8UC1);
  cv::RNG rng(5);
  for (int i = 0; i < 40; ++i) {
    cv::ellipse(mask, cv::Point(rng.uniform(0, 170), rng.uniform(0, 120)),
                cv::Size(rng.uniform(1, 12), rng.uniform(1, 8)), rng.uniform(0, 180), 0, 360,
                cv::Scalar(255), cv::FILLED);
  }
  const cv::Mat window = mask(cv::Rect(13, 7, 141, 99));  // not continuous
  auto a = FloatLeaderKernels()->Components(window);
  auto b = Dm642LeaderKernels()->Components(window);
  const auto key = [](const std::pair<int, cv::Rect>& p) {
    return std::tuple(p.second.y, p.second.x, p.second.width, p.second.height, p.first);
  };
  std::sort(a.begin(), a.end(), [&](auto& x, auto& y) { return key(x) < key(y); });
  std::sort(b.begin(), b.end(), [&](auto& x, auto& y) { return key(x) < key(y); });
  ASSERT_GT(a.size(), 10u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(key(a[k]), key(b[k]));
}

TEST(Dm642LeaderKernels, HueMeanShiftFollowsTheFloatTrackerWithinOnePixel) {
  const LeaderScene scene;
  MeanShiftTrackerOptions o;
  auto flt = CreateMeanShiftTracker(o).value();
  auto fixed = CreateDm642MeanShiftTracker(o).value();
  // The model as the pipeline builds it: the leader's own pixels, the rest
  // of the box unsaturated grey (no usable hue).
  const cv::Mat first = scene.Frame({0, 0}, kCentre, 1.5);
  cv::Mat diff, leader;
  cv::absdiff(Grey(first), Grey(scene.Frame({0, 0}, kCentre, 0)), diff);
  cv::dilate(diff > 25, leader, cv::Mat());
  const cv::Rect start = cv::boundingRect(leader);
  cv::Mat model(first.size(), first.type(), cv::Scalar::all(128));
  first.copyTo(model, leader);
  ASSERT_TRUE(flt->Init(model, start).ok());
  ASSERT_TRUE(fixed->Init(model, start).ok());
  int moved = 0;
  for (int k = 1; k < 30; ++k) {
    const cv::Mat frame =
        scene.Frame({2 * k, k}, kCentre + cv::Point2d(2.5 * k, -1.2 * k), 1.5 + 0.01 * k);
    const MeanShiftResult a = flt->Update(frame), b = fixed->Update(frame);
    EXPECT_LE(std::abs(a.box.x - b.box.x), 1) << "frame " << k;
    EXPECT_LE(std::abs(a.box.y - b.box.y), 1) << "frame " << k;
    EXPECT_NEAR(a.similarity, b.similarity, 1e-3) << "frame " << k;
    EXPECT_EQ(a.state, b.state);
    moved = std::max(moved, a.box.x - start.x);
  }
  EXPECT_GT(moved, 60);  // 72 px to the right: the trackers followed it
  MeanShiftTrackerOptions bad;
  bad.bins = 12;
  EXPECT_FALSE(CreateDm642MeanShiftTracker(bad).ok());
}

// A Database-2-like grid of the projected airframe, Zernike on the kernel's
// 64 x 64 layout.
std::shared_ptr<const PoseTable> AirframeTable(int grid_size) {
  PoseTableOptions t;
  t.signature.vector.zernike.grid_size = grid_size;
  t.reference_range_m = 20;
  auto table = CreatePoseTable(t).value();
  for (const double pitch : {0.0, 12.0, 24.0, 36.0}) {
    for (const double yaw : {0.0, 12.0, 24.0, 36.0}) {
      for (const double roll : {0.0, 18.0, 36.0}) {
        const PoseAngles a{pitch, yaw, roll};
        EXPECT_TRUE(table->Add(0, a, test::ProjectAirframe(a, 160, 90)).ok());
      }
    }
  }
  return table;
}

TEST(Dm642LeaderKernels, FixedPointTableFindsTheFloatTablesEntries) {
  const auto table = AirframeTable(DM642_ZERNIKE_GRID);
  const auto fixed = CreateDm642PoseTable(table).value();
  int own = 0, same = 0;
  for (size_t i = 0; i < table->entries().size(); ++i) {
    const PoseEntry& e = table->entries()[i];
    const cv::Mat mask = test::ProjectAirframe(e.angles, 160, 90);
    const PoseEstimate a = table->Lookup(mask, kAnyObject);
    const PoseEstimate b = fixed->Lookup(mask, kAnyObject);
    ASSERT_TRUE(b.found);
    own += b.entry == i;
    same += a.entry == b.entry;
    EXPECT_LT(b.distance, 2e-4);  // its own vector, to the Q15 rounding
    EXPECT_NEAR(a.tilt_rad, b.tilt_rad, 1e-3);
    EXPECT_NEAR(a.scale, b.scale, 1e-3 * a.scale);
  }
  EXPECT_EQ(own, static_cast<int>(table->entries().size()));
  EXPECT_EQ(same, own);
  // Rotated and scaled views: both tables pick the same entry.
  int agree = 0, tried = 0;
  for (size_t i = 0; i < table->entries().size(); i += 3) {
    const cv::Mat mask =
        test::RotateScale(test::ProjectAirframe(table->entries()[i].angles, 160, 90),
                          17.0 * static_cast<double>(i % 7), 0.8);
    agree += table->Lookup(mask, kAnyObject).entry == fixed->Lookup(mask, kAnyObject).entry;
    ++tried;
  }
  EXPECT_GE(agree, tried - 1);
  EXPECT_FALSE(std::const_pointer_cast<PoseTable>(fixed)->AddEntry({}).ok());
  // Built through the kernels, the table finds its own entries exactly.
  PoseTableOptions opts = table->options();
  auto board = CreateEmptyDm642PoseTable(opts).value();
  for (const PoseEntry& e : table->entries()) {
    ASSERT_TRUE(board->Add(0, e.angles, test::ProjectAirframe(e.angles, 160, 90)).ok());
  }
  for (size_t i = 0; i < board->entries().size(); ++i) {
    const PoseEstimate b =
        board->Lookup(test::ProjectAirframe(board->entries()[i].angles, 160, 90), 0);
    EXPECT_EQ(b.entry, i);
    EXPECT_EQ(b.distance, 0.0);
    EXPECT_DOUBLE_EQ(b.scale, 1.0);
  }
}

TEST(Dm642LeaderKernels, TablesOfAnotherLayoutAreRefusedByName) {
  const auto direct = AirframeTable(0);
  const auto made = CreateDm642PoseTable(direct);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.status().message().find("grid_size 64"), std::string::npos)
      << made.status().message();
  PoseTableOptions hu;
  hu.signature.kind = MomentKind::kHu;
  EXPECT_FALSE(CreateDm642PoseTable(CreatePoseTable(hu).value()).ok());
}

TEST(Dm642LeaderKernels, PipelineOnTheFixedKernelsTracksAsTheFloatOne) {
  LeaderMomentsOptions o;
  o.tracker.leader_span_m = 2.0;
  LeaderMomentsResources fixed_res;
  fixed_res.kernels = Dm642LeaderKernels();
  auto flt = CreateLeaderMomentsPipeline(o, {}).value();
  auto fixed = CreateLeaderMomentsPipeline(o, fixed_res).value();
  const LeaderScene scene;
  int both = 0;
  double worst_px = 0;
  for (int k = 0; k < 40; ++k) {
    const cv::Point pan(2 * k, k / 2);  // within the scene's 96 px margin
    const render::Frame frame = testing::MakeFrame(
        scene.Frame(pan, kCentre + cv::Point2d(0.2 * k, 0), 1.0), FromSeconds(k / 15.0));
    flt->ProcessFrame(frame, testing::Ego(), Vec3(20, 0, 0));
    fixed->ProcessFrame(frame, testing::Ego(), Vec3(20, 0, 0));
    const auto& a = flt->last_detections();
    const auto& b = fixed->last_detections();
    ASSERT_EQ(a.empty(), b.empty()) << "frame " << k;
    if (a.empty()) continue;
    ++both;
    worst_px = std::max(worst_px, (a.front().centroid_px - b.front().centroid_px).norm());
    EXPECT_NEAR(a.front().area_px, b.front().area_px, 0.01 * a.front().area_px);
  }
  EXPECT_GE(both, 35);
  EXPECT_LT(worst_px, 0.05);
  EXPECT_TRUE(fixed->tracking());
  EXPECT_TRUE(fixed->last_work().blob);
  EXPECT_GT(fixed->last_work().blob_pixels, 100);

  LeaderMomentsOptions mog = o;
  mog.bgsub = BgsubMethod::kMixtureOfGaussians;
  const auto refused = CreateLeaderMomentsPipeline(mog, fixed_res);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("dm642 kernels have no background subtraction 'mog'"),
            std::string::npos)
      << refused.status().message();
}

}  // namespace
}  // namespace uavtb::perception
