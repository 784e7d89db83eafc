// The DM642 mean shift step against the float tracker
// (track/mean_shift_tracker.h) on grey frames: the same box within 1 px
// every frame, the Bhattacharyya coefficient within 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <random>

#include "uavtb/perception/dm642/mean_shift.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/track/mean_shift_tracker.h"

namespace uavtb::perception {
namespace {

// A grey scene (dim seeded noise) with a bright textured target at
// (cx, cy): rings of grey levels, so the histogram has several bins.
cv::Mat Frame(double cx, double cy, uint64_t seed) {
  cv::Mat frame(240, 320, CV_8UC1);
  cv::RNG(seed).fill(frame, cv::RNG::UNIFORM, 0, 70);
  const cv::Point c(cvRound(cx), cvRound(cy));
  cv::circle(frame, c, 18, cv::Scalar(230), cv::FILLED);
  cv::circle(frame, c, 12, cv::Scalar(170), cv::FILLED);
  cv::circle(frame, c, 6, cv::Scalar(250), cv::FILLED);
  return frame;
}

TEST(Dm642MeanShift, FollowsTheFloatTrackerWithinOnePixel) {
  const cv::Rect start(100 - 20, 120 - 20, 40, 40);
  const cv::Mat first = Frame(100, 120, 1);
  MeanShiftTrackerOptions options;
  auto tracker = CreateMeanShiftTracker(options);
  ASSERT_TRUE(tracker.ok());
  ASSERT_TRUE((*tracker)->Init(first, start).ok());
  dm642_mean_shift_model model;
  ASSERT_EQ(
      dm642_mean_shift_init(first.data, static_cast<int32_t>(first.step), first.cols, first.rows,
                            {start.x, start.y, start.width, start.height}, 4, &model),
      0);
  dm642_rect window = {start.x, start.y, start.width, start.height};
  double total_motion = 0;
  for (int t = 1; t < 40; ++t) {
    const double cx = 100 + 3.3 * t, cy = 120 + 1.7 * t * std::sin(t * 0.3);
    const cv::Mat frame = Frame(cx, cy, 10 + t);
    const MeanShiftResult want = (*tracker)->Update(frame);
    ASSERT_EQ(want.state, MeanShiftState::kTracking) << "frame " << t;
    int32_t rho_q15 = 0;
    dm642_mean_shift_track(frame.data, static_cast<int32_t>(frame.step), frame.cols, frame.rows,
                           &model, options.max_iterations, &window, &rho_q15);
    EXPECT_LE(std::abs(window.x - want.box.x), 1) << "frame " << t;
    EXPECT_LE(std::abs(window.y - want.box.y), 1) << "frame " << t;
    EXPECT_EQ(window.width, want.box.width);
    EXPECT_NEAR(rho_q15 / 32768.0, want.similarity, 1e-3) << "frame " << t;
    total_motion = cx - 100;
  }
  EXPECT_GT(window.x - start.x, total_motion - 5) << "the target was followed";
}

TEST(Dm642MeanShift, RejectsBoxesOutsideTheFrameAndStopsOnEmptyWeights) {
  const cv::Mat frame = Frame(50, 50, 3);
  dm642_mean_shift_model model;
  EXPECT_EQ(dm642_mean_shift_init(frame.data, 320, 320, 240, {300, 10, 40, 40}, 4, &model),
            DM642_ERR_DOMAIN);
  EXPECT_EQ(dm642_mean_shift_init(frame.data, 320, 320, 240, {30, 30, 40, 40}, 8, &model),
            DM642_ERR_DOMAIN);
  ASSERT_EQ(dm642_mean_shift_init(frame.data, 320, 320, 240, {30, 30, 40, 40}, 4, &model), 0);
  // The model holds the noise (0..69) and the target (170..250): a frame of
  // grey 120 has no weight anywhere, so the window stays and rho is 0.
  const cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(120));
  dm642_rect window = {100, 100, 40, 40};
  int32_t rho = -1;
  EXPECT_EQ(dm642_mean_shift_track(grey.data, 320, 320, 240, &model, 10, &window, &rho), 0);
  EXPECT_EQ(window.x, 100) << "no weight: no move";
  EXPECT_EQ(rho, 0);
}

TEST(Dm642MeanShift, ReciprocalDivisionIsCsFloorDivision) {
  // floor(n / d) against C's division (truncation corrected to floor) on
  // the corners of the domain and a million seeded draws across it.
  auto floor_div = [](int64_t n, int64_t d) { return n / d - (n % d != 0 && n < 0); };
  const int64_t dmax = (int64_t{1} << 30) - 1, nmax = (int64_t{1} << 38) - 1;
  for (int64_t d : {int64_t{1}, int64_t{2}, int64_t{3}, int64_t{255}, int64_t{256}, int64_t{257},
                    int64_t{65535}, int64_t{65536}, int64_t{131071}, dmax}) {
    for (int64_t n : {int64_t{0}, int64_t{1}, int64_t{-1}, d - 1, d, d + 1, -d, -d - 1, 3 * d - 1,
                      nmax, -nmax, int64_t{123456789}}) {
      EXPECT_EQ(dm642_divide_by_reciprocal(n, d), floor_div(n, d)) << n << " / " << d;
    }
  }
  std::mt19937_64 rng(42);
  int wrong = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int64_t d = 1 + static_cast<int64_t>(rng() >> (34 + rng() % 30));  // all magnitudes
    const int64_t n = static_cast<int64_t>(rng() >> (26 + rng() % 38)) * (rng() % 2 ? 1 : -1);
    if (d > dmax || n > nmax || n < -nmax) continue;
    wrong += dm642_divide_by_reciprocal(n, d) != floor_div(n, d);
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace uavtb::perception
