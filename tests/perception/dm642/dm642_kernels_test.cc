// The DM642 image kernels against their float (OpenCV and perception/)
// references on the same inputs: frame differencing, the approximated
// median, 3 x 3 erosion and dilation, connected-component boxes, Sobel and
// median filters. Each must be identical, pixel for pixel; each test also
// checks that its input exercises both outcomes, so that agreement means
// something.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <vector>

#include "uavtb/perception/bgsub/background_subtractor.h"
#include "uavtb/perception/dm642/bgsub.h"
#include "uavtb/perception/dm642/components.h"
#include "uavtb/perception/dm642/filters.h"
#include "uavtb/perception/dm642/morphology.h"

namespace uavtb::perception {
namespace {

// A grey frame: a smooth gradient with seeded noise, a bright rectangle at
// (x, y) and a dark disk, so differences span small and large values.
cv::Mat SceneFrame(cv::Size size, int x, int y, uint64_t seed) {
  cv::Mat frame(size, CV_8UC1);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) frame.at<uint8_t>(r, c) = (c * 255 / size.width + r) % 256;
  }
  cv::Mat noise(size, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 24);
  frame += noise;
  cv::rectangle(frame, cv::Rect(x, y, size.width / 5, size.height / 4), cv::Scalar(250),
                cv::FILLED);
  cv::circle(frame, cv::Point(size.width - x - 10, size.height / 2), size.height / 6, cv::Scalar(3),
             cv::FILLED);
  return frame;
}

// Blobs of several sizes, touching diagonally in places, plus speckle.
cv::Mat BlobMask(cv::Size size, uint64_t seed) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  cv::RNG rng(seed);
  for (int i = 0; i < 12; ++i) {
    const cv::Point c(rng.uniform(0, size.width), rng.uniform(0, size.height));
    cv::ellipse(mask, c, cv::Size(rng.uniform(1, 15), rng.uniform(1, 10)), rng.uniform(0, 180), 0,
                360, cv::Scalar(255), cv::FILLED);
  }
  for (int i = 0; i < size.area() / 20; ++i) {
    mask.at<uint8_t>(rng.uniform(0, size.height), rng.uniform(0, size.width)) = 255;
  }
  return mask;
}

int CountDifferent(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::compare(a, b, diff, cv::CMP_NE);
  return cv::countNonZero(diff);
}

TEST(Dm642FrameDifference, IdenticalToTheFloatReference) {
  const cv::Size size(203, 61);  // 203 % 4 = 3: the tail path too
  const cv::Mat prev = SceneFrame(size, 20, 10, 1), cur = SceneFrame(size, 27, 13, 2);
  for (int threshold : {0, 1, 25, 200, 254}) {
    FrameDifferenceOptions opt;
    opt.threshold = threshold;
    auto reference = CreateFrameDifference(opt);
    reference->Apply(prev, nullptr);
    const cv::Mat want = reference->Apply(cur, nullptr);
    cv::Mat got(size, CV_8UC1);
    for (int r = 0; r < size.height; ++r) {
      dm642_frame_difference(cur.ptr(r), prev.ptr(r), got.ptr(r), size.width,
                             static_cast<uint8_t>(threshold));
    }
    EXPECT_EQ(CountDifferent(got, want), 0) << "T = " << threshold;
    if (threshold < 254) {
      EXPECT_GT(cv::countNonZero(want), 0) << "T = " << threshold;
    }
    EXPECT_LT(cv::countNonZero(want), size.area()) << "T = " << threshold;
  }
}

TEST(Dm642ApproxMedian, MasksAndBackgroundIdenticalFrameByFrame) {
  const cv::Size size(161, 45);
  ApproxMedianOptions opt;
  opt.threshold = 20;
  auto reference = CreateApproxMedian(opt);
  cv::Mat background, mask(size, CV_8UC1);
  int foreground_total = 0;
  for (int t = 0; t < 30; ++t) {
    const cv::Mat frame = SceneFrame(size, 5 + 3 * t, 8 + t / 3, 100 + t);
    const cv::Mat want = reference->Apply(frame, nullptr);
    if (t == 0) {
      background = frame.clone();  // B_0 = I_0, as the reference
      continue;
    }
    for (int r = 0; r < size.height; ++r) {
      dm642_approx_median_step(frame.ptr(r), background.ptr(r), mask.ptr(r), size.width, 20);
    }
    ASSERT_EQ(CountDifferent(mask, want), 0) << "frame " << t;
    ASSERT_EQ(CountDifferent(background, reference->BackgroundImage()), 0) << "frame " << t;
    foreground_total += cv::countNonZero(want);
  }
  EXPECT_GT(foreground_total, 0);
}

cv::Mat Pack(const cv::Mat& mask) {
  const int words = dm642_mask_words(mask.cols);
  cv::Mat bits(mask.rows, words, CV_32SC1);
  for (int r = 0; r < mask.rows; ++r) {
    dm642_pack_mask_row(mask.ptr(r), mask.cols, bits.ptr<uint32_t>(r));
  }
  return bits;
}

cv::Mat Unpack(const cv::Mat& bits, int width) {
  cv::Mat mask(bits.rows, width, CV_8UC1);
  for (int r = 0; r < bits.rows; ++r) {
    dm642_unpack_mask_row(bits.ptr<uint32_t>(r), width, mask.ptr(r));
  }
  return mask;
}

TEST(Dm642Morphology, PackRoundTripsAndClearsTheTail) {
  const cv::Mat mask = BlobMask(cv::Size(70, 9), 5);  // 70 = 2 words + 6 bits
  const cv::Mat bits = Pack(mask);
  for (int r = 0; r < bits.rows; ++r) EXPECT_EQ(bits.at<uint32_t>(r, 2) >> 6, 0u) << "row " << r;
  EXPECT_EQ(CountDifferent(Unpack(bits, mask.cols), mask), 0);
  cv::Mat ones(3, 5, CV_8UC1, cv::Scalar(7));  // any nonzero is set
  EXPECT_EQ(Pack(ones).at<uint32_t>(1, 0), 0x1Fu);
}

TEST(Dm642Morphology, ErodeDilateIdenticalToOpenCv) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  for (const cv::Size size : {cv::Size(100, 37), cv::Size(64, 20), cv::Size(33, 5), cv::Size(1, 1),
                              cv::Size(5, 1), cv::Size(1, 6)}) {
    for (uint64_t seed : {11u, 12u}) {
      cv::Mat mask = BlobMask(size, seed);
      if (seed == 12u) mask.setTo(255);  // full mask: the border rule decides
      cv::Mat eroded, dilated;
      cv::erode(mask, eroded, kernel);
      cv::dilate(mask, dilated, kernel);
      const cv::Mat bits = Pack(mask);
      cv::Mat out(bits.size(), CV_32SC1);
      dm642_erode_3x3(bits.ptr<uint32_t>(), out.ptr<uint32_t>(), size.width, size.height);
      EXPECT_EQ(CountDifferent(Unpack(out, size.width), eroded), 0) << size << " seed " << seed;
      dm642_dilate_3x3(bits.ptr<uint32_t>(), out.ptr<uint32_t>(), size.width, size.height);
      EXPECT_EQ(CountDifferent(Unpack(out, size.width), dilated), 0) << size << " seed " << seed;
    }
  }
  // The full mask stays full under erosion: outside counts as set.
  const cv::Mat full(7, 40, CV_8UC1, cv::Scalar(255));
  const cv::Mat bits = Pack(full);
  cv::Mat out(bits.size(), CV_32SC1);
  dm642_erode_3x3(bits.ptr<uint32_t>(), out.ptr<uint32_t>(), 40, 7);
  EXPECT_EQ(cv::countNonZero(Unpack(out, 40)), 280);
}

using BoxTuple = std::tuple<int, int, int, int, int>;  // y, x, height, width, area

std::vector<BoxTuple> OpenCvBoxes(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<BoxTuple> boxes;
  for (int i = 1; i < n; ++i) {
    boxes.emplace_back(stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_LEFT),
                       stats.at<int>(i, cv::CC_STAT_HEIGHT), stats.at<int>(i, cv::CC_STAT_WIDTH),
                       stats.at<int>(i, cv::CC_STAT_AREA));
  }
  return boxes;
}

TEST(Dm642Components, BoxesAndAreasIdenticalToOpenCv) {
  for (const cv::Size size : {cv::Size(120, 80), cv::Size(65, 33), cv::Size(1, 1)}) {
    for (uint64_t seed : {21u, 22u, 23u}) {
      const cv::Mat mask = BlobMask(size, seed);
      const cv::Mat bits = Pack(mask);
      std::vector<dm642_run> runs(size.area());
      std::vector<dm642_box> boxes(size.area());
      const int n = dm642_component_boxes(bits.ptr<uint32_t>(), size.width, size.height,
                                          runs.data(), static_cast<int>(runs.size()), boxes.data(),
                                          static_cast<int>(boxes.size()));
      ASSERT_GE(n, 0);
      std::vector<BoxTuple> got;
      for (int i = 0; i < n; ++i) {
        const dm642_box& b = boxes[i];
        got.emplace_back(b.y, b.x, b.height, b.width, b.area);
      }
      // Raster order of the first pixel: the tops never decrease.
      EXPECT_TRUE(std::is_sorted(got.begin(), got.end(), [](const BoxTuple& a, const BoxTuple& b) {
        return std::get<0>(a) < std::get<0>(b);
      }));
      std::vector<BoxTuple> want = OpenCvBoxes(mask);
      std::sort(got.begin(), got.end());
      std::sort(want.begin(), want.end());
      EXPECT_EQ(got, want) << size << " seed " << seed;
      if (size.area() > 1) {
        EXPECT_GT(want.size(), 5u);
      }
    }
  }
}

TEST(Dm642Components, DiagonalNeighboursJoinAndWorkspaceLimitsAreReported) {
  // Two pixels touching at a corner are one component (8-connectivity);
  // a third two columns away is another.
  cv::Mat mask = cv::Mat::zeros(3, 40, CV_8UC1);
  mask.at<uint8_t>(0, 33) = mask.at<uint8_t>(1, 32) = mask.at<uint8_t>(1, 35) = 255;
  const cv::Mat bits = Pack(mask);
  std::array<dm642_run, 8> runs;
  std::array<dm642_box, 4> boxes;
  ASSERT_EQ(dm642_component_boxes(bits.ptr<uint32_t>(), 40, 3, runs.data(), 8, boxes.data(), 4), 2);
  EXPECT_EQ(boxes[0].x, 32);
  EXPECT_EQ(boxes[0].y, 0);
  EXPECT_EQ(boxes[0].width, 2);
  EXPECT_EQ(boxes[0].height, 2);
  EXPECT_EQ(boxes[0].area, 2);
  EXPECT_EQ(boxes[1].x, 35);
  EXPECT_EQ(boxes[1].area, 1);
  EXPECT_EQ(dm642_component_boxes(bits.ptr<uint32_t>(), 40, 3, runs.data(), 2, boxes.data(), 4),
            DM642_ERR_TOO_MANY_RUNS);
  EXPECT_EQ(dm642_component_boxes(bits.ptr<uint32_t>(), 40, 3, runs.data(), 8, boxes.data(), 1),
            DM642_ERR_TOO_MANY_BOXES);
}

// Runs a one-line kernel over every interior row; border pixels keep the
// sentinel 77.
template <typename LineKernel>
cv::Mat ByLines(const cv::Mat& grey, LineKernel kernel) {
  cv::Mat out(grey.size(), CV_8UC1, cv::Scalar(77));
  for (int r = 1; r + 1 < grey.rows; ++r) {
    kernel(grey.ptr(r - 1), grey.ptr(r), grey.ptr(r + 1), out.ptr(r), grey.cols);
  }
  return out;
}

cv::Rect Interior(cv::Size size) { return cv::Rect(1, 1, size.width - 2, size.height - 2); }

TEST(Dm642Filters, SobelIdenticalToOpenCvInsideAndEdgesUntouched) {
  for (const cv::Size size : {cv::Size(97, 40), cv::Size(3, 3), cv::Size(6, 4)}) {
    const cv::Mat grey = SceneFrame(size, 10, 5, 31);
    cv::Mat dx, dy, magnitude;
    cv::Sobel(grey, dx, CV_16S, 1, 0, 3);
    cv::Sobel(grey, dy, CV_16S, 0, 1, 3);
    cv::add(cv::abs(dx), cv::abs(dy), magnitude, cv::noArray(), CV_16S);
    magnitude.convertTo(magnitude, CV_8U);  // saturates at 255
    const cv::Mat got = ByLines(grey, dm642_sobel_3x3_line);
    const cv::Rect in = Interior(size);
    EXPECT_EQ(CountDifferent(got(in), magnitude(in)), 0) << size;
    for (int r = 0; r < size.height; ++r) {
      EXPECT_EQ(got.at<uint8_t>(r, 0), 77) << "left edge written, row " << r;
      EXPECT_EQ(got.at<uint8_t>(r, size.width - 1), 77) << "right edge written, row " << r;
    }
    if (size.width > 20) {
      EXPECT_GT(cv::countNonZero(magnitude(in) == 255), 0) << "no clamped pixels";
      EXPECT_GT(cv::countNonZero(magnitude(in) < 255), 0);
    }
  }
}

TEST(Dm642Filters, MedianIdenticalToOpenCvInsideAndEdgesUntouched) {
  for (const cv::Size size : {cv::Size(97, 40), cv::Size(3, 3), cv::Size(6, 4)}) {
    cv::Mat grey(size, CV_8UC1);
    cv::RNG(41).fill(grey, cv::RNG::UNIFORM, 0, 256);
    cv::Mat want;
    cv::medianBlur(grey, want, 3);
    const cv::Mat got = ByLines(grey, dm642_median_3x3_line);
    const cv::Rect in = Interior(size);
    EXPECT_EQ(CountDifferent(got(in), want(in)), 0) << size;
    for (int r = 0; r < size.height; ++r) {
      EXPECT_EQ(got.at<uint8_t>(r, 0), 77) << "row " << r;
      EXPECT_EQ(got.at<uint8_t>(r, size.width - 1), 77) << "row " << r;
    }
  }
}

}  // namespace
}  // namespace uavtb::perception
