// Golden vectors: each DM642 kernel run on checked-in inputs must reproduce
// its checked-in output byte for byte, so that any change to a kernel's bits
// fails here (tests/data/dm642/README.md lists the files).
//
// UAVTB_DM642_WRITE_GOLDEN=1 rewrites the files from the current kernels
// (inputs from their seeded generators, then outputs) instead of comparing;
// do that only for a deliberate change of a kernel's arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "uavtb/perception/dm642/bgsub.h"
#include "uavtb/perception/dm642/components.h"
#include "uavtb/perception/dm642/coverage.h"
#include "uavtb/perception/dm642/filters.h"
#include "uavtb/perception/dm642/mean_shift.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/dm642/morphology.h"
#include "uavtb/perception/dm642/zernike.h"

namespace {

constexpr int kWidth = 64, kHeight = 32, kFrames = 3;
constexpr int kPixels = kWidth * kHeight;
constexpr uint8_t kThreshold = 25;

using Bytes = std::vector<uint8_t>;

std::string DataPath(const std::string& name) {
  return std::string(UAVTB_SOURCE_DIR) + "/tests/data/dm642/" + name;
}

bool Writing() {
  const char* v = std::getenv("UAVTB_DM642_WRITE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

Bytes ReadFile(const std::string& name) {
  std::ifstream in(DataPath(name), std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& name, const Bytes& bytes) {
  std::ofstream out(DataPath(name), std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << DataPath(name);
}

// Compares (or, when writing, stores) a kernel's output; reports the first
// differing byte.
void ExpectGolden(const std::string& name, const Bytes& got) {
  if (Writing()) {
    WriteFile(name, got);
    return;
  }
  const Bytes want = ReadFile(name);
  ASSERT_EQ(got.size(), want.size()) << name << ": size (missing file?)";
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i], want[i]) << name << ": first difference at byte " << i;
  }
}

// The seeded inputs: three grey frames (a gradient, noise, a moving bright
// rectangle and a dark disk) and one binary mask (blobs and speckle).
Bytes GenerateFrames() {
  Bytes bytes;
  for (int t = 0; t < kFrames; ++t) {
    cv::Mat frame(kHeight, kWidth, CV_8UC1);
    for (int r = 0; r < kHeight; ++r) {
      for (int c = 0; c < kWidth; ++c) frame.at<uint8_t>(r, c) = static_cast<uint8_t>(3 * c + r);
    }
    cv::Mat noise(frame.size(), CV_8UC1);
    cv::RNG(7 + t).fill(noise, cv::RNG::UNIFORM, 0, 40);
    frame += noise;
    cv::rectangle(frame, cv::Rect(8 + 5 * t, 6 + t, 14, 9), cv::Scalar(240), cv::FILLED);
    cv::circle(frame, cv::Point(48 - 2 * t, 20), 6, cv::Scalar(5), cv::FILLED);
    bytes.insert(bytes.end(), frame.data, frame.data + kPixels);
  }
  return bytes;
}

Bytes GenerateMask() {
  cv::Mat mask = cv::Mat::zeros(kHeight, kWidth, CV_8UC1);
  cv::RNG rng(99);
  for (int i = 0; i < 7; ++i) {
    cv::ellipse(mask, cv::Point(rng.uniform(0, kWidth), rng.uniform(0, kHeight)),
                cv::Size(rng.uniform(1, 9), rng.uniform(1, 6)), rng.uniform(0, 180), 0, 360,
                cv::Scalar(255), cv::FILLED);
  }
  for (int i = 0; i < 60; ++i)
    mask.at<uint8_t>(rng.uniform(0, kHeight), rng.uniform(0, kWidth)) = 255;
  return Bytes(mask.data, mask.data + kPixels);
}

Bytes Input(const std::string& name, Bytes (*generate)(), std::size_t size) {
  if (Writing()) {
    const Bytes bytes = generate();
    WriteFile(name, bytes);
    return bytes;
  }
  Bytes bytes = ReadFile(name);
  EXPECT_EQ(bytes.size(), size) << name;
  bytes.resize(size);
  return bytes;
}

Bytes Frames() { return Input("grey_64x32x3.u8", GenerateFrames, kFrames * kPixels); }
Bytes Mask() { return Input("mask_64x32.u8", GenerateMask, kPixels); }

void AppendLe(Bytes& out, int64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i)
    out.push_back(static_cast<uint8_t>(static_cast<uint64_t>(v) >> (8 * i)));
}

TEST(Dm642Golden, FrameDifference) {
  const Bytes frames = Frames();
  Bytes out(2 * kPixels);
  for (int t = 1; t < kFrames; ++t) {
    dm642_frame_difference(&frames[t * kPixels], &frames[(t - 1) * kPixels],
                           &out[(t - 1) * kPixels], kPixels, kThreshold);
  }
  ExpectGolden("frame_difference.out", out);
}

TEST(Dm642Golden, ApproxMedian) {
  const Bytes frames = Frames();
  Bytes background(frames.begin(), frames.begin() + kPixels), out;
  Bytes mask(kPixels);
  for (int t = 1; t < kFrames; ++t) {
    dm642_approx_median_step(&frames[t * kPixels], background.data(), mask.data(), kPixels,
                             kThreshold);
    out.insert(out.end(), mask.begin(), mask.end());
    out.insert(out.end(), background.begin(), background.end());
  }
  ExpectGolden("approx_median.out", out);
}

std::vector<uint32_t> PackedMask(const Bytes& mask) {
  const int words = dm642_mask_words(kWidth);
  std::vector<uint32_t> bits(words * kHeight);
  for (int r = 0; r < kHeight; ++r)
    dm642_pack_mask_row(&mask[r * kWidth], kWidth, &bits[r * words]);
  return bits;
}

TEST(Dm642Golden, Morphology) {
  const std::vector<uint32_t> bits = PackedMask(Mask());
  std::vector<uint32_t> eroded(bits.size()), dilated(bits.size());
  dm642_erode_3x3(bits.data(), eroded.data(), kWidth, kHeight);
  dm642_dilate_3x3(bits.data(), dilated.data(), kWidth, kHeight);
  Bytes out;
  for (uint32_t w : bits) AppendLe(out, w, 4);
  for (uint32_t w : eroded) AppendLe(out, w, 4);
  for (uint32_t w : dilated) AppendLe(out, w, 4);
  ExpectGolden("morphology.out", out);
}

TEST(Dm642Golden, Components) {
  const std::vector<uint32_t> bits = PackedMask(Mask());
  std::vector<dm642_run> runs(kPixels);
  std::vector<dm642_box> boxes(kPixels);
  const int32_t n = dm642_component_boxes(bits.data(), kWidth, kHeight, runs.data(), kPixels,
                                          boxes.data(), kPixels);
  ASSERT_GT(n, 0);
  Bytes out;
  AppendLe(out, n, 4);
  for (int i = 0; i < n; ++i) {
    for (int32_t v : {boxes[i].x, boxes[i].y, boxes[i].width, boxes[i].height, boxes[i].area}) {
      AppendLe(out, v, 4);
    }
  }
  ExpectGolden("components.out", out);
}

void AppendMoments(Bytes& out, const uint8_t* image, dm642_pixel_weight weight) {
  dm642_raw_moments r;
  ASSERT_EQ(dm642_raw_moments_u8(image, kWidth, kWidth, kHeight, weight, &r), 0);
  for (int64_t v : {int64_t{r.m00}, int64_t{r.m10}, int64_t{r.m01}, r.m20, r.m11, r.m02, r.m30,
                    r.m21, r.m12, r.m03}) {
    AppendLe(out, v, 8);
  }
  dm642_central_moments c;
  ASSERT_EQ(dm642_central_moments_from_raw(&r, &c), 0);
  for (int64_t v : {int64_t{c.xc_q16}, int64_t{c.yc_q16}, c.mu20, c.mu11, c.mu02, c.mu30, c.mu21,
                    c.mu12, c.mu03, int64_t{dm642_tilt_q30(&c)}}) {
    AppendLe(out, v, 8);
  }
}

TEST(Dm642Golden, Moments) {
  const Bytes mask = Mask();
  Bytes faint = Frames();  // frame 0 scaled to 1/8: m00 within the central step's 65536
  for (uint8_t& v : faint) v = static_cast<uint8_t>(v >> 3);
  Bytes out;
  AppendMoments(out, mask.data(), DM642_WEIGHT_BINARY);
  AppendMoments(out, faint.data(), DM642_WEIGHT_GREY);
  // The CORDIC on fixed directions, every octant and scale.
  const std::array<std::array<int64_t, 2>, 8> yx = {{{1, 3},
                                                     {5, 2},
                                                     {7, -1},
                                                     {2, -9},
                                                     {-3, -3},
                                                     {-123456789, -2},
                                                     {-5, 0x7FFFFFFF},
                                                     {-0x3FFFFFFFFF, 0x1234567890}}};
  for (const auto& p : yx) AppendLe(out, dm642_atan2_q29(p[0], p[1]), 4);
  dm642_uq16_16 ratio;
  ASSERT_EQ(dm642_scale_ratio_uq16(12345, 678, &ratio), 0);
  AppendLe(out, ratio, 4);
  ExpectGolden("moments.out", out);
}

template <typename LineKernel>
void ExpectLinesGolden(const std::string& name, LineKernel kernel) {
  const Bytes frames = Frames();
  Bytes out(kPixels, 0);  // edges stay 0: the kernels do not write them
  for (int r = 1; r + 1 < kHeight; ++r) {
    kernel(&frames[(r - 1) * kWidth], &frames[r * kWidth], &frames[(r + 1) * kWidth],
           &out[r * kWidth], kWidth);
  }
  ExpectGolden(name, out);
}

TEST(Dm642Golden, Sobel) { ExpectLinesGolden("sobel.out", dm642_sobel_3x3_line); }

TEST(Dm642Golden, Median) { ExpectLinesGolden("median.out", dm642_median_3x3_line); }

TEST(Dm642Golden, MeanShift) {
  const Bytes frames = Frames();
  dm642_mean_shift_model model;
  ASSERT_EQ(
      dm642_mean_shift_init(frames.data(), kWidth, kWidth, kHeight, {6, 4, 18, 13}, 4, &model), 0);
  Bytes out;
  for (uint8_t w : model.weight) out.push_back(w);
  dm642_rect window = {6, 4, 18, 13};
  for (int t = 1; t < kFrames; ++t) {
    int32_t rho_q15 = 0;
    const int32_t iterations = dm642_mean_shift_track(&frames[t * kPixels], kWidth, kWidth, kHeight,
                                                      &model, 10, &window, &rho_q15);
    for (int32_t v : {iterations, window.x, window.y, rho_q15}) AppendLe(out, v, 4);
  }
  ExpectGolden("mean_shift.out", out);
}

TEST(Dm642Golden, Zernike) {
  const Bytes mask = Mask();
  std::vector<dm642_zernike_tables> tables(1);
  ASSERT_EQ(dm642_zernike_build_tables(tables.data()), 0);
  std::vector<uint32_t> grid(DM642_ZERNIKE_GRID * DM642_ZERNIKE_GRID);
  std::array<int32_t, DM642_ZERNIKE_MOMENTS> magnitudes;
  ASSERT_EQ(dm642_zernike_magnitudes_q15(mask.data(), kWidth, kWidth, kHeight, tables.data(),
                                         grid.data(), magnitudes.data()),
            0);
  Bytes out;
  for (int32_t m : magnitudes) AppendLe(out, m, 4);
  ExpectGolden("zernike.out", out);
}

TEST(Dm642Golden, AbsDifference) {
  const Bytes frames = Frames();
  Bytes out(2 * kPixels);
  for (int t = 1; t < kFrames; ++t) {
    dm642_abs_difference(&frames[t * kPixels], &frames[(t - 1) * kPixels], &out[(t - 1) * kPixels],
                         kPixels);
  }
  ExpectGolden("abs_difference.out", out);
}

// The mask's blobs weighted by |frame 1 - frame 0|: the half mask, then the
// area, centroid and box.
TEST(Dm642Golden, Coverage) {
  const Bytes frames = Frames(), mask = Mask();
  Bytes diff(kPixels), half(kPixels), scratch(3 * kPixels);
  dm642_abs_difference(&frames[kPixels], frames.data(), diff.data(), kPixels);
  std::array<uint32_t, 256> reciprocal;
  dm642_reciprocal_table_q16(reciprocal.data());
  dm642_coverage cov;
  ASSERT_EQ(dm642_blob_coverage(diff.data(), mask.data(), kWidth, kWidth, kHeight,
                                reciprocal.data(), half.data(), scratch.data(), &cov),
            0);
  Bytes out = half;
  for (int32_t v : {cov.area_q8, cov.cx_q8, cov.cy_q8, cov.x0, cov.y0, cov.x1, cov.y1}) {
    AppendLe(out, v, 4);
  }
  for (uint32_t r : reciprocal) AppendLe(out, r, 4);
  ExpectGolden("coverage.out", out);
}

// Mean shift with the mask as the usable plane (frame 0's box model, then
// frames 1 and 2).
TEST(Dm642Golden, MeanShiftMasked) {
  const Bytes frames = Frames(), usable = Mask();
  dm642_mean_shift_model model;
  ASSERT_EQ(dm642_mean_shift_init_masked(frames.data(), usable.data(), kWidth, kWidth, kHeight,
                                         {4, 2, 24, 20}, 4, &model),
            0);
  Bytes out;
  for (uint8_t w : model.weight) out.push_back(w);
  AppendLe(out, model.total, 4);
  dm642_rect window = {4, 2, 24, 20};
  for (int t = 1; t < kFrames; ++t) {
    int32_t rho_q15 = 0;
    const int32_t iterations =
        dm642_mean_shift_track_masked(&frames[t * kPixels], usable.data(), kWidth, kWidth, kHeight,
                                      &model, 10, &window, &rho_q15);
    for (int32_t v : {iterations, window.x, window.y, rho_q15}) AppendLe(out, v, 4);
  }
  ExpectGolden("mean_shift_masked.out", out);
}

}  // namespace
