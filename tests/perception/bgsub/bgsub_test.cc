#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "support/ego_scene.h"
#include "uavtb/core/rng.h"
#include "uavtb/perception/bgsub/background_subtractor.h"

namespace uavtb::perception {
namespace {

using testing::AerialTexture;
using testing::FrameThrough;
using testing::kFrameHeight;
using testing::kFrameWidth;
using testing::Noisy;
using testing::PaintObject;
using testing::Translation;

const cv::Size kSize(kFrameWidth, kFrameHeight);

double ForegroundFraction(const cv::Mat& mask) {
  return cv::countNonZero(mask) / static_cast<double>(mask.total());
}

// ---- Approximated median (McFarlane and Schofield) -------------------------

TEST(ApproxMedianTest, ConvergesByExactlyOneGreyLevelPerFrame) {
  auto bgsub = CreateApproxMedian({});
  const cv::Mat zeros(kSize, CV_8UC1, cv::Scalar(0));
  const cv::Mat hundred(kSize, CV_8UC1, cv::Scalar(100));
  EXPECT_EQ(cv::countNonZero(bgsub->Apply(zeros, nullptr)), 0);  // B_0 = 0
  for (int k = 1; k <= 130; ++k) {
    const cv::Mat mask = bgsub->Apply(hundred, nullptr);
    // Classified against B_{k-1} = k - 1: foreground while 100 - (k - 1) > T = 25.
    const int expected = 100 - (k - 1) > 25 ? 255 : 0;
    double lo = 0, hi = 0;
    cv::minMaxLoc(mask, &lo, &hi);
    ASSERT_EQ(lo, expected) << "frame " << k;
    ASSERT_EQ(hi, expected) << "frame " << k;
    cv::minMaxLoc(bgsub->BackgroundImage(), &lo, &hi);
    ASSERT_EQ(lo, std::min(k, 100)) << "frame " << k;
    ASSERT_EQ(hi, std::min(k, 100)) << "frame " << k;
  }
  // And down again, one level per frame.
  const cv::Mat forty(kSize, CV_8UC1, cv::Scalar(40));
  for (int k = 1; k <= 70; ++k) {
    bgsub->Apply(forty, nullptr);
    double lo = 0, hi = 0;
    cv::minMaxLoc(bgsub->BackgroundImage(), &lo, &hi);
    ASSERT_EQ(lo, std::max(100 - k, 40)) << "frame " << k;
    ASSERT_EQ(hi, std::max(100 - k, 40)) << "frame " << k;
  }
}

TEST(ApproxMedianTest, StepsPerPixelTowardEachPixel) {
  // Per pixel, not per frame: pixels above, below and at B move +1, -1, 0.
  auto bgsub = CreateApproxMedian({});
  cv::Mat first(2, 3, CV_8UC1, cv::Scalar(50));
  bgsub->Apply(first, nullptr);
  const cv::Mat next = (cv::Mat_<uchar>(2, 3) << 0, 50, 255, 51, 49, 77);
  const cv::Mat mask = bgsub->Apply(next, nullptr);
  const cv::Mat expected_b = (cv::Mat_<uchar>(2, 3) << 49, 50, 51, 51, 49, 51);
  const cv::Mat expected_mask = (cv::Mat_<uchar>(2, 3) << 255, 0, 255, 0, 0, 255);
  EXPECT_EQ(cv::countNonZero(bgsub->BackgroundImage() != expected_b), 0);
  EXPECT_EQ(cv::countNonZero(mask != expected_mask), 0);
}

TEST(ApproxMedianTest, UpdatesEveryNthFrame) {
  ApproxMedianOptions opt;
  opt.update_every_n_frames = 3;
  ASSERT_TRUE(opt.Validate().ok());
  auto bgsub = CreateApproxMedian(opt);
  bgsub->Apply(cv::Mat(kSize, CV_8UC1, cv::Scalar(0)), nullptr);
  const cv::Mat hundred(kSize, CV_8UC1, cv::Scalar(100));
  for (int k = 1; k <= 12; ++k) {
    bgsub->Apply(hundred, nullptr);
    double lo = 0, hi = 0;
    cv::minMaxLoc(bgsub->BackgroundImage(), &lo, &hi);
    ASSERT_EQ(hi, k / 3) << "frame " << k;  // frames 3, 6, 9, 12 step
    ASSERT_EQ(lo, k / 3) << "frame " << k;
  }
}

TEST(ApproxMedianTest, MovingSquareIsForegroundStaticSceneIsNot) {
  const cv::Mat scene = FrameThrough(AerialTexture(1), cv::Matx33d::eye());
  auto bgsub = CreateApproxMedian({});
  bgsub->Apply(scene, nullptr);
  for (int k = 0; k < 12; ++k) {
    cv::Mat frame = scene.clone();
    const cv::Rect square(60 + 40 * k, 150 + 10 * k, 30, 30);
    PaintObject(frame(square));
    cv::Mat expected(kSize, CV_8UC1, cv::Scalar(0));
    expected(square).setTo(255);
    const cv::Mat mask = bgsub->Apply(frame, nullptr);
    ASSERT_EQ(cv::countNonZero(mask != expected), 0) << "frame " << k;
  }
}

// ---- Frame differencing -----------------------------------------------------

TEST(FrameDifferenceTest, MarksExactlyThePixelsThatChangedByMoreThanT) {
  Rng rng(3, "test.bgsub", "frame_difference");
  cv::Mat a(kSize, CV_8UC1), b(kSize, CV_8UC1), expected(kSize, CV_8UC1);
  for (int r = 0; r < kFrameHeight; ++r) {
    for (int c = 0; c < kFrameWidth; ++c) {
      const int va = static_cast<int>(rng.UniformInt(40, 215));  // no clipping below
      // Changes around T = 25, both signs, including exactly T and T + 1.
      const int vb = std::clamp(va + static_cast<int>(rng.UniformInt(-40, 40)), 0, 255);
      a.at<uchar>(r, c) = static_cast<uchar>(va);
      b.at<uchar>(r, c) = static_cast<uchar>(vb);
      expected.at<uchar>(r, c) = std::abs(vb - va) > 25 ? 255 : 0;
    }
  }
  auto bgsub = CreateFrameDifference({});
  EXPECT_EQ(cv::countNonZero(bgsub->Apply(a, nullptr)), 0);  // no previous frame yet
  const cv::Mat mask = bgsub->Apply(b, nullptr);
  EXPECT_EQ(cv::countNonZero(mask != expected), 0);
  // 30 of the 81 changes exceed T: the test is not vacuous.
  EXPECT_NEAR(ForegroundFraction(mask), 30.0 / 81, 0.02);
  EXPECT_EQ(cv::countNonZero(bgsub->BackgroundImage() != b), 0);  // I_{t-1} for the next frame

  FrameDifferenceOptions strict;
  strict.threshold = 0;
  auto any_change = CreateFrameDifference(strict);
  any_change->Apply(a, nullptr);
  EXPECT_EQ(cv::countNonZero(any_change->Apply(b, nullptr)), cv::countNonZero(a != b));
}

// ---- Mixture of Gaussians (Zivkovic; OpenCV's MOG2) ------------------------

// A static noisy scene, then a square (its own texture) crossing it.
std::vector<cv::Mat> StaticSceneWithMovingSquare(int static_frames, int moving_frames,
                                                 std::vector<cv::Rect>* squares) {
  const cv::Mat scene = FrameThrough(AerialTexture(8), cv::Matx33d::eye());
  Rng rng(8, "test.bgsub", "noise");
  std::vector<cv::Mat> frames;
  for (int i = 0; i < static_frames; ++i) frames.push_back(Noisy(scene, 2.0, rng));
  for (int i = 0; i < moving_frames; ++i) {
    cv::Mat frame = scene.clone();
    const cv::Rect square(100 + 12 * i, 120 + 4 * i, 48, 48);
    PaintObject(frame(square));
    frames.push_back(Noisy(frame, 2.0, rng));
    if (squares) squares->push_back(square);
  }
  return frames;
}

TEST(MixtureOfGaussiansTest, LearnsAStaticSceneAndFlagsAMovingObject) {
  std::vector<cv::Rect> squares;
  const std::vector<cv::Mat> frames = StaticSceneWithMovingSquare(40, 15, &squares);
  auto bgsub = CreateMixtureOfGaussians({});
  for (int i = 0; i < 40; ++i) {
    const cv::Mat mask = bgsub->Apply(frames[i], nullptr);
    if (i == 0) {
      EXPECT_EQ(cv::countNonZero(mask), 0);
    } else if (i >= 10) {
      EXPECT_LT(ForegroundFraction(mask), 0.002) << "frame " << i;
    }
  }
  for (int i = 0; i < 15; ++i) {
    const cv::Mat mask = bgsub->Apply(frames[40 + i], nullptr);
    const cv::Rect& square = squares[i];
    EXPECT_GT(cv::countNonZero(mask(square)), 0.95 * square.area()) << "frame " << i;
    cv::Mat outside = mask.clone();
    outside(square).setTo(0);
    EXPECT_LT(ForegroundFraction(outside), 0.002) << "frame " << i;
  }
  // The background image is the scene, not the object that crossed it.
  cv::Mat diff;
  cv::absdiff(bgsub->BackgroundImage(), frames[0], diff);
  EXPECT_LT(cv::mean(diff)[0], 3.0);
}

TEST(MixtureOfGaussiansTest, MatchesOpenCvMog2OnAStaticCamera) {
  const std::vector<cv::Mat> frames = StaticSceneWithMovingSquare(25, 20, nullptr);
  cv::Ptr<cv::BackgroundSubtractorMOG2> reference =
      cv::createBackgroundSubtractorMOG2(500, 16, false);
  auto bgsub = CreateMixtureOfGaussians({});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    cv::Mat expected;
    reference->apply(frames[i], expected);
    const cv::Mat mask = bgsub->Apply(frames[i], nullptr);
    if (i == 0) continue;  // OpenCV marks its first frame foreground throughout
    ASSERT_EQ(cv::countNonZero(mask != expected), 0) << "frame " << i;
  }
  cv::Mat reference_background;
  reference->getBackgroundImage(reference_background);
  EXPECT_EQ(cv::countNonZero(bgsub->BackgroundImage() != reference_background), 0);
}

// ---- Ego-motion compensation ------------------------------------------------

struct Method {
  const char* name;
  std::function<std::unique_ptr<BackgroundSubtractor>()> create;
};
void PrintTo(const Method& m, std::ostream* os) { *os << m.name; }
const Method kMethods[] = {
    {"frame_difference", [] { return CreateFrameDifference({}); }},
    {"approx_median", [] { return CreateApproxMedian({}); }},
    {"mixture_of_gaussians", [] { return CreateMixtureOfGaussians({}); }},
};

class EgoMotionTest : public ::testing::TestWithParam<Method> {};

// The camera pans: the scene moves by `step` in the image every frame.
std::vector<cv::Mat> PanningFrames(int n, const cv::Matx33d& step, std::vector<cv::Matx33d>* H) {
  const cv::Mat texture = AerialTexture(12);
  Rng rng(12, "test.bgsub", "pan");
  std::vector<cv::Mat> frames;
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  for (int i = 0; i < n; ++i) {
    frames.push_back(Noisy(FrameThrough(texture, H_frame_ref), 1.0, rng));
    H->push_back(step);
    H_frame_ref = step * H_frame_ref;
  }
  return frames;
}

TEST_P(EgoMotionTest, KnownEgoMotionLeavesAnAlmostEmptyMask) {
  std::vector<cv::Matx33d> H;
  const std::vector<cv::Mat> frames = PanningFrames(30, Translation(5.2, -2.6), &H);
  auto compensated = GetParam().create();
  auto uncompensated = GetParam().create();
  double worst_compensated = 0, least_uncompensated = 1;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const cv::Matx33d* ego = i == 0 ? nullptr : &H[i - 1];
    const double with = ForegroundFraction(compensated->Apply(frames[i], ego));
    const double without = ForegroundFraction(uncompensated->Apply(frames[i], nullptr));
    if (i < 3) continue;  // the mixture's first frames still learn
    worst_compensated = std::max(worst_compensated, with);
    least_uncompensated = std::min(least_uncompensated, without);
  }
  EXPECT_LT(worst_compensated, 0.01) << GetParam().name;
  EXPECT_GT(least_uncompensated, 0.1) << GetParam().name;
}

TEST_P(EgoMotionTest, SlowSubPixelDriftStaysRegistered) {
  // 0.3 px per frame: a warp that rounds each step to whole pixels would stay
  // put and fall ~12 px behind the scene over 40 frames.
  std::vector<cv::Matx33d> H;
  const std::vector<cv::Mat> frames =
      PanningFrames(40, testing::AboutCentre(0.02, 1.0005, 0.3, 0.2), &H);
  auto bgsub = GetParam().create();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const cv::Mat mask = bgsub->Apply(frames[i], i == 0 ? nullptr : &H[i - 1]);
    if (i >= 3) {
      EXPECT_LT(ForegroundFraction(mask), 0.01) << GetParam().name << " frame " << i;
    }
  }
}

// The camera moves by `step` every frame; after `lead_in` frames of scene
// alone a 40 px object crosses the frame at 25 px per frame. From its fifth
// frame on it is found where it is, and nothing else is.
void ExpectObjectFoundInPlace(const Method& method, const cv::Matx33d& step, int lead_in) {
  const cv::Mat texture = AerialTexture(13);
  Rng rng(13, "test.bgsub", "object");
  auto bgsub = method.create();
  cv::Matx33d H_frame_ref = cv::Matx33d::eye();
  for (int i = 0; i < lead_in + 16; ++i) {
    cv::Mat frame = Noisy(FrameThrough(texture, H_frame_ref), 1.0, rng);
    const int k = i - lead_in;
    const cv::Rect square(60 + 25 * k, 200 - 3 * k, 40, 40);
    if (k >= 0) PaintObject(frame(square));
    const cv::Mat mask = bgsub->Apply(frame, i == 0 ? nullptr : &step);
    H_frame_ref = step * H_frame_ref;
    if (k < 5) continue;
    // Frame differencing misses where the square overlaps its last position
    // (~35 %) and flags that position too.
    EXPECT_GT(cv::countNonZero(mask(square)), 0.6 * square.area()) << method.name << " " << i;
    // Where the square was, carried into this frame by the object's motion
    // and the pan: (-25, +3) px and at most (-3, +2) px, with a 4 px margin.
    const cv::Rect around = square | (square + cv::Point(-28, 5));
    cv::Mat rest = mask.clone();
    rest((around - cv::Point(4, 4) + cv::Size(8, 8)) & cv::Rect(cv::Point(), kSize)).setTo(0);
    EXPECT_LT(ForegroundFraction(rest), 0.01) << method.name << " frame " << i;
  }
}

TEST_P(EgoMotionTest, MovingObjectIsFoundUnderEgoMotion) {
  ExpectObjectFoundInPlace(GetParam(), testing::AboutCentre(0.3, 1.003, -3.1, 1.7), 0);
}

TEST_P(EgoMotionTest, MovingObjectIsFoundInPlaceAfterALongSlowDrift) {
  // 40 frames of sub-pixel drift, rotation and zoom first: the model must
  // still describe the scene at its own pixel (the mixture's residuals must
  // stay small), or the object comes out displaced.
  ExpectObjectFoundInPlace(GetParam(), testing::AboutCentre(0.02, 1.0005, 0.3, 0.2), 40);
}

TEST_P(EgoMotionTest, PixelsWithoutHistoryAreBackgroundAndReinitialised) {
  // A 10 px pan exposes a 10 px strip on the left that has no history.
  const cv::Mat texture = AerialTexture(15);
  const cv::Mat first = FrameThrough(texture, cv::Matx33d::eye());
  const cv::Matx33d H = Translation(10, 0);
  cv::Mat second = FrameThrough(texture, H);
  second(cv::Rect(0, 0, 10, kFrameHeight)).setTo(255);  // new content, unlike anything
  auto bgsub = GetParam().create();
  bgsub->Apply(first, nullptr);
  const cv::Mat mask = bgsub->Apply(second, &H);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(0, 0, 10, kFrameHeight))), 0) << GetParam().name;
  EXPECT_LT(ForegroundFraction(mask), 0.01) << GetParam().name;
  // The strip's model is the current frame: unchanged it is background.
  cv::Mat third = FrameThrough(texture, H);
  third(cv::Rect(0, 0, 10, kFrameHeight)).setTo(255);
  const cv::Matx33d still = cv::Matx33d::eye();
  const cv::Mat mask3 = bgsub->Apply(third, &still);
  EXPECT_EQ(cv::countNonZero(mask3(cv::Rect(0, 0, 10, kFrameHeight))), 0) << GetParam().name;
  const cv::Mat background = bgsub->BackgroundImage();
  cv::Mat strip_diff;
  cv::absdiff(background(cv::Rect(0, 0, 10, kFrameHeight)), 255, strip_diff);
  EXPECT_LE(cv::mean(strip_diff)[0], 1.0) << GetParam().name;
}

TEST_P(EgoMotionTest, UnusableHomographyRestartsTheModel) {
  const cv::Mat frame = FrameThrough(AerialTexture(16), cv::Matx33d::eye());
  const cv::Mat other = FrameThrough(AerialTexture(17), cv::Matx33d::eye());
  const cv::Matx33d singular(1, 2, 0, 2, 4, 0, 0, 0, 1);
  const cv::Matx33d not_finite(1, 0, std::nan(""), 0, 1, 0, 0, 0, 1);
  for (const cv::Matx33d* H : {&singular, &not_finite}) {
    auto bgsub = GetParam().create();
    bgsub->Apply(frame, nullptr);
    EXPECT_EQ(cv::countNonZero(bgsub->Apply(other, H)), 0) << GetParam().name;
    EXPECT_EQ(cv::countNonZero(bgsub->BackgroundImage() != other), 0) << GetParam().name;
  }
}

TEST_P(EgoMotionTest, BadFramesReturnEmptyAndKeepTheModel) {
  const cv::Mat frame = FrameThrough(AerialTexture(18), cv::Matx33d::eye());
  auto bgsub = GetParam().create();
  EXPECT_TRUE(bgsub->BackgroundImage().empty());
  bgsub->Apply(frame, nullptr);
  const cv::Mat before = bgsub->BackgroundImage();
  EXPECT_TRUE(bgsub->Apply(cv::Mat(), nullptr).empty());
  EXPECT_TRUE(bgsub->Apply(cv::Mat(kSize, CV_8UC3, cv::Scalar::all(9)), nullptr).empty());
  EXPECT_TRUE(bgsub->Apply(cv::Mat(kSize, CV_32FC1, cv::Scalar(9)), nullptr).empty());
  EXPECT_EQ(cv::countNonZero(bgsub->BackgroundImage() != before), 0);
  // A size change restarts from the new frame; so does Reset().
  cv::Mat half;
  cv::resize(frame, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  EXPECT_EQ(cv::countNonZero(bgsub->Apply(half, nullptr)), 0);
  EXPECT_EQ(bgsub->BackgroundImage().size(), half.size());
  bgsub->Reset();
  EXPECT_TRUE(bgsub->BackgroundImage().empty());
}

TEST_P(EgoMotionTest, ReturnedMaskIsNotOverwritten) {
  const cv::Mat a(kSize, CV_8UC1, cv::Scalar(0));
  const cv::Mat b(kSize, CV_8UC1, cv::Scalar(200));
  auto bgsub = GetParam().create();
  bgsub->Apply(a, nullptr);
  bgsub->Apply(a, nullptr);
  const cv::Mat kept = bgsub->Apply(b, nullptr);  // all foreground
  ASSERT_EQ(cv::countNonZero(kept), kFrameWidth * kFrameHeight) << GetParam().name;
  // Frame differencing would now write zeros over the same frame.
  const cv::Mat next = bgsub->Apply(b, nullptr);
  EXPECT_EQ(cv::countNonZero(kept), kFrameWidth * kFrameHeight) << GetParam().name;
  EXPECT_NE(kept.data, next.data);
}

INSTANTIATE_TEST_SUITE_P(Methods, EgoMotionTest, ::testing::ValuesIn(kMethods),
                         [](const ::testing::TestParamInfo<Method>& info) {
                           return std::string(info.param.name);
                         });

// ---- Options -----------------------------------------------------------------

template <class Options>
void ExpectRejected(const char* method, const char* name,
                    const std::function<void(Options&)>& set) {
  Options opt;
  set(opt);
  const Status s = opt.Validate();
  EXPECT_FALSE(s.ok()) << method << "." << name;
  EXPECT_NE(s.message().find(name), std::string::npos) << s.message();
  EXPECT_EQ(s.message().rfind(std::string(method) + ": ", 0), 0u) << s.message();
}

TEST(BackgroundSubtractorOptionsTest, DefaultsAreValid) {
  EXPECT_TRUE(FrameDifferenceOptions{}.Validate().ok());
  EXPECT_TRUE(ApproxMedianOptions{}.Validate().ok());
  EXPECT_TRUE(MixtureOfGaussiansOptions{}.Validate().ok());
  MixtureOfGaussiansOptions fixed_rate;
  fixed_rate.learning_rate = 0.01;
  fixed_rate.open_kernel_px = 3;
  EXPECT_TRUE(fixed_rate.Validate().ok());
}

TEST(BackgroundSubtractorOptionsTest, InvalidOptionsAreNamed) {
  using FD = FrameDifferenceOptions;
  using AM = ApproxMedianOptions;
  using MG = MixtureOfGaussiansOptions;
  const char* fd = "frame_difference";
  const char* am = "approx_median";
  const char* mg = "mixture_of_gaussians";
  ExpectRejected<FD>(fd, "threshold", [](FD& o) { o.threshold = -1; });
  ExpectRejected<FD>(fd, "threshold", [](FD& o) { o.threshold = 255; });
  ExpectRejected<FD>(fd, "open_kernel_px", [](FD& o) { o.open_kernel_px = 4; });
  ExpectRejected<AM>(am, "threshold", [](AM& o) { o.threshold = 300; });
  ExpectRejected<AM>(am, "update_every_n_frames", [](AM& o) { o.update_every_n_frames = 0; });
  ExpectRejected<AM>(am, "open_kernel_px", [](AM& o) { o.open_kernel_px = 1; });
  ExpectRejected<MG>(mg, "history", [](MG& o) { o.history = 0; });
  ExpectRejected<MG>(mg, "learning_rate", [](MG& o) { o.learning_rate = 1.5; });
  ExpectRejected<MG>(mg, "var_threshold", [](MG& o) { o.var_threshold = 0; });
  ExpectRejected<MG>(mg, "var_threshold_gen", [](MG& o) { o.var_threshold_gen = -2; });
  ExpectRejected<MG>(mg, "n_mixtures", [](MG& o) { o.n_mixtures = 0; });
  ExpectRejected<MG>(mg, "n_mixtures", [](MG& o) { o.n_mixtures = 9; });
  ExpectRejected<MG>(mg, "background_ratio", [](MG& o) { o.background_ratio = 1.2; });
  ExpectRejected<MG>(mg, "var_init", [](MG& o) { o.var_init = std::nan(""); });
  ExpectRejected<MG>(mg, "var_min", [](MG& o) { o.var_min = 100; });
  ExpectRejected<MG>(mg, "var_max", [](MG& o) { o.var_max = 0; });
  ExpectRejected<MG>(mg, "complexity_reduction", [](MG& o) { o.complexity_reduction = -0.1; });
  ExpectRejected<MG>(mg, "open_kernel_px", [](MG& o) { o.open_kernel_px = 17; });
}

TEST(BackgroundSubtractorOptionsTest, OpeningRemovesSpecks) {
  // Single-pixel changes survive the raw difference, not a 3 x 3 opening; a
  // 5 x 5 change survives both.
  cv::Mat a(kSize, CV_8UC1, cv::Scalar(100)), b = a.clone();
  b.at<uchar>(10, 10) = 200;
  b.at<uchar>(300, 400) = 0;
  b(cv::Rect(200, 200, 5, 5)).setTo(200);
  FrameDifferenceOptions opened;
  opened.open_kernel_px = 3;
  auto raw = CreateFrameDifference({});
  auto clean = CreateFrameDifference(opened);
  raw->Apply(a, nullptr);
  clean->Apply(a, nullptr);
  EXPECT_EQ(cv::countNonZero(raw->Apply(b, nullptr)), 27);
  EXPECT_EQ(cv::countNonZero(clean->Apply(b, nullptr)), 25);
}

}  // namespace
}  // namespace uavtb::perception
