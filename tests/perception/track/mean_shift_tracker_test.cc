// Mean shift tracking: an orange blob crossing a cluttered background is
// followed frame by frame with a high Bhattacharyya coefficient, the tracker
// reports lost when the blob vanishes, and a new Init resumes tracking; the
// same on grey (infrared-like) frames; bad input and dropped frames.
#include "uavtb/perception/track/mean_shift_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "uavtb/core/rng.h"

namespace uavtb::perception {
namespace {

constexpr int kWidth = 320, kHeight = 240, kRadius = 14;

// Blob centre in frame k: a diagonal sweep at (4, 1.5) px per frame.
cv::Point BlobCentre(int k) { return {40 + 4 * k, 60 + (3 * k) / 2}; }

// Low-saturation grey noise with green patches along the blob's path and a
// blue band on the right, and, when `visible`, an orange blob with a red
// stripe at `centre`, every blob pixel's channels jittered by up to +-25
// (its hue spreads over neighbouring bins).
cv::Mat ColourFrame(cv::Point centre, bool visible, Rng& rng) {
  cv::Mat frame(kHeight, kWidth, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const auto g = static_cast<uint8_t>(rng.UniformInt(90, 160));
      frame.at<cv::Vec3b>(r, c) = {g, static_cast<uint8_t>(g + 4), g};
    }
  }
  for (int k = 0; k < 4; ++k) {
    cv::rectangle(frame, cv::Rect(70 + 50 * k, 50 + 20 * k, 18, 40), cv::Scalar(40, 170, 60),
                  cv::FILLED);
  }
  cv::rectangle(frame, cv::Rect(260, 0, 60, kHeight), cv::Scalar(200, 60, 30), cv::FILLED);
  if (!visible) return frame;
  cv::Mat blob = cv::Mat::zeros(frame.size(), CV_8UC1);
  cv::circle(blob, centre, kRadius, cv::Scalar(255), cv::FILLED);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      if (!blob.at<uint8_t>(r, c)) continue;
      const bool stripe = std::abs(r - centre.y) < 4;
      const cv::Vec3i base = stripe ? cv::Vec3i(30, 40, 200) : cv::Vec3i(20, 120, 240);
      cv::Vec3b& px = frame.at<cv::Vec3b>(r, c);
      for (int ch = 0; ch < 3; ++ch) {
        px[ch] = cv::saturate_cast<uint8_t>(base[ch] + rng.UniformInt(-25, 25));
      }
    }
  }
  return frame;
}

cv::Rect BoxAround(cv::Point centre) {
  return {centre.x - kRadius - 2, centre.y - kRadius - 2, 2 * kRadius + 4, 2 * kRadius + 4};
}

cv::Point Centre(const cv::Rect& box) { return {box.x + box.width / 2, box.y + box.height / 2}; }

std::unique_ptr<MeanShiftTracker> Tracker() {
  return std::move(CreateMeanShiftTracker(MeanShiftTrackerOptions{})).value();
}

TEST(MeanShiftTracker, FollowsAColourBlobAndReportsLostWhenItVanishes) {
  Rng rng(5, "test.leader", "mean_shift");
  const auto tracker = Tracker();
  EXPECT_EQ(tracker->state(), MeanShiftState::kIdle);
  ASSERT_TRUE(tracker->Init(ColourFrame(BlobCentre(0), true, rng), BoxAround(BlobCentre(0))).ok());
  double min_similarity = 1;
  for (int k = 1; k <= 40; ++k) {
    const MeanShiftResult r = tracker->Update(ColourFrame(BlobCentre(k), true, rng));
    ASSERT_EQ(r.state, MeanShiftState::kTracking) << "frame " << k;
    EXPECT_FALSE(r.redetect_needed());
    const cv::Point error = Centre(r.box) - BlobCentre(k);
    EXPECT_LE(std::abs(error.x), 2) << "frame " << k;
    EXPECT_LE(std::abs(error.y), 2) << "frame " << k;
    EXPECT_EQ(r.box.size(), BoxAround(BlobCentre(0)).size());
    min_similarity = std::min(min_similarity, r.similarity);
  }
  // The box takes in green clutter on the way (rho 0.87 at worst, measured).
  EXPECT_GT(min_similarity, 0.8);
  EXPECT_LT(min_similarity, 0.99);

  // The blob is gone: the box sits on grey noise and blue, rho drops.
  const MeanShiftResult gone = tracker->Update(ColourFrame(BlobCentre(41), false, rng));
  EXPECT_EQ(gone.state, MeanShiftState::kLost);
  EXPECT_TRUE(gone.redetect_needed());
  EXPECT_LT(gone.similarity, 0.5);
  // Lost is sticky, even when the blob is back, until Init.
  const cv::Mat back = ColourFrame(BlobCentre(10), true, rng);
  EXPECT_EQ(tracker->Update(back).state, MeanShiftState::kLost);
  ASSERT_TRUE(tracker->Init(back, BoxAround(BlobCentre(10))).ok());
  const MeanShiftResult resumed = tracker->Update(ColourFrame(BlobCentre(11), true, rng));
  EXPECT_EQ(resumed.state, MeanShiftState::kTracking);
  EXPECT_LE(std::abs(Centre(resumed.box).x - BlobCentre(11).x), 2);
}

// Moving onto a region of another hue loses the track as well: the box is
// pulled nowhere (no orange left) and rho measures blue against orange.
TEST(MeanShiftTracker, ABoxOnAnotherHueIsLost) {
  Rng rng(6, "test.leader", "mean_shift");
  const auto tracker = Tracker();
  const cv::Point start(240, 120);
  ASSERT_TRUE(tracker->Init(ColourFrame(start, true, rng), BoxAround(start)).ok());
  cv::Mat frame = ColourFrame(start, false, rng);
  cv::rectangle(frame, BoxAround(start), cv::Scalar(200, 60, 30), cv::FILLED);
  const MeanShiftResult r = tracker->Update(frame);
  EXPECT_EQ(r.state, MeanShiftState::kLost);
  EXPECT_LT(r.similarity, 0.1);
}

TEST(MeanShiftTracker, FollowsABrightBlobInGreyFrames) {
  Rng rng(7, "test.leader", "mean_shift_grey");
  auto grey_frame = [&rng](cv::Point centre) {
    cv::Mat frame(kHeight, kWidth, CV_8UC1);
    for (int r = 0; r < kHeight; ++r) {
      for (int c = 0; c < kWidth; ++c) {
        frame.at<uint8_t>(r, c) = static_cast<uint8_t>(rng.UniformInt(20, 70));
      }
    }
    cv::circle(frame, centre, kRadius, cv::Scalar(220), cv::FILLED);
    return frame;
  };
  const auto tracker = Tracker();
  ASSERT_TRUE(tracker->Init(grey_frame(BlobCentre(0)), BoxAround(BlobCentre(0))).ok());
  for (int k = 1; k <= 30; ++k) {
    const MeanShiftResult r = tracker->Update(grey_frame(BlobCentre(k)));
    ASSERT_EQ(r.state, MeanShiftState::kTracking) << "frame " << k;
    EXPECT_LE(std::abs(Centre(r.box).x - BlobCentre(k).x), 2) << "frame " << k;
    EXPECT_LE(std::abs(Centre(r.box).y - BlobCentre(k).y), 2) << "frame " << k;
  }
}

TEST(MeanShiftTracker, BadInitAndSkippedFrames) {
  Rng rng(8, "test.leader", "mean_shift");
  const auto tracker = Tracker();
  const cv::Mat frame = ColourFrame(BlobCentre(0), true, rng);
  EXPECT_EQ(tracker->Update(frame).state, MeanShiftState::kIdle);
  EXPECT_FALSE(tracker->Init(cv::Mat(), BoxAround(BlobCentre(0))).ok());
  EXPECT_FALSE(tracker->Init(cv::Mat(kHeight, kWidth, CV_32F), BoxAround(BlobCentre(0))).ok());
  EXPECT_FALSE(tracker->Init(frame, cv::Rect(-100, -100, 20, 20)).ok());
  EXPECT_FALSE(tracker->Init(frame, cv::Rect(150, 150, 30, 30)).ok());  // grey only: no hue
  // A box reaching past the frame edge is clipped.
  ASSERT_TRUE(tracker->Init(frame, cv::Rect(BlobCentre(0).x - 20, -10, 40, 100)).ok());
  const MeanShiftResult first = tracker->Update(frame);
  EXPECT_EQ(first.box.size(), cv::Size(40, 90));
  // Dropped frames (empty) and frames of another size are skipped.
  const MeanShiftResult dropped = tracker->Update(cv::Mat());
  EXPECT_EQ(dropped.state, MeanShiftState::kTracking);
  EXPECT_EQ(dropped.iterations, 0);
  EXPECT_EQ(dropped.box, first.box);
  EXPECT_EQ(tracker->Update(cv::Mat(10, 10, CV_8UC3)).box, first.box);

  MeanShiftTrackerOptions bad;
  bad.lost_similarity = 1.5;
  EXPECT_FALSE(CreateMeanShiftTracker(bad).ok());
  bad = {};
  bad.bins = 1;
  EXPECT_FALSE(CreateMeanShiftTracker(bad).ok());
}

}  // namespace
}  // namespace uavtb::perception
