// The DM642 fixed-point kernels, emulated on this machine (built without
// SIMD or floating point, -mgeneral-regs-only), beside the float/OpenCV
// kernels they reproduce, per 640 x 480 frame. Host times say what the
// emulation costs in a simulation run; they are not DM642 times. Reported as
// the median of 3 repetitions, in ms. Each fixed kernel's row also carries
// `dm642_model_ms`, the DM642 timing model's prediction (dm642/timing_model.h)
// for the same call on the board; BM_LeaderFrame_Model gives the leader
// pipeline's predicted frame, kernel by kernel, beside the paper's 67.3 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cctype>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "uavtb/perception/bgsub/background_subtractor.h"
#include "uavtb/perception/dm642/bgsub.h"
#include "uavtb/perception/dm642/components.h"
#include "uavtb/perception/dm642/filters.h"
#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/dm642/mean_shift.h"
#include "uavtb/perception/dm642/moments.h"
#include "uavtb/perception/dm642/morphology.h"
#include "uavtb/perception/dm642/timing_model.h"
#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/perception/moments/moments.h"
#include "uavtb/perception/moments/zernike.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"
#include "uavtb/perception/track/mean_shift_tracker.h"

namespace {

namespace perception = uavtb::perception;
namespace model = uavtb::perception::dm642;

const model::Options kModel;

void Predicted(benchmark::State& state, const model::KernelTime& t) {
  state.counters["dm642_model_ms"] = t.ms(kModel);
}

// Runs of nonzero pixels, row by row (what the run-based kernels iterate).
int64_t Runs(const cv::Mat& mask) {
  int64_t runs = 0;
  for (int r = 0; r < mask.rows; ++r) {
    const uint8_t* row = mask.ptr(r);
    for (int c = 0; c < mask.cols; ++c) runs += row[c] != 0 && (c == 0 || row[c - 1] == 0);
  }
  return runs;
}

const cv::Size kFrame(640, 480);

// A textured grey frame with a bright object at x (the object moves
// between frames).
cv::Mat Grey(int x, uint64_t seed) {
  cv::Mat frame(kFrame, CV_8UC1);
  cv::RNG(seed).fill(frame, cv::RNG::UNIFORM, 60, 120);
  cv::GaussianBlur(frame, frame, cv::Size(5, 5), 1.5);
  cv::rectangle(frame, cv::Rect(x, 200, 100, 60), cv::Scalar(220), cv::FILLED);
  return frame;
}

// The leader silhouette of bench_moments (about 100 x 60 px) plus speckle,
// as background subtraction leaves a mask.
cv::Mat LeaderMask() {
  cv::Mat mask = cv::Mat::zeros(kFrame, CV_8UC1);
  const cv::Point c(317, 243);
  const std::vector<cv::Point> wings = {
      {c.x - 50, c.y + 2}, {c.x - 8, c.y - 14}, {c.x + 8, c.y - 14}, {c.x + 50, c.y + 2},
      {c.x + 50, c.y + 8}, {c.x + 8, c.y + 4},  {c.x - 8, c.y + 4},  {c.x - 50, c.y + 8}};
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{wings}, cv::Scalar(255));
  cv::ellipse(mask, c + cv::Point(0, 4), cv::Size(5, 30), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(c.x - 16, c.y + 26, 32, 6), cv::Scalar(255), cv::FILLED);
  cv::RNG rng(3);
  for (int i = 0; i < 300; ++i) {
    mask.at<uint8_t>(rng.uniform(0, kFrame.height), rng.uniform(0, kFrame.width)) = 255;
  }
  return mask;
}

std::vector<uint32_t> Pack(const cv::Mat& mask) {
  const int words = dm642_mask_words(mask.cols);
  std::vector<uint32_t> bits(words * mask.rows);
  for (int r = 0; r < mask.rows; ++r) dm642_pack_mask_row(mask.ptr(r), mask.cols, &bits[r * words]);
  return bits;
}

void BM_FrameDifference_Dm642(benchmark::State& state) {
  const cv::Mat a = Grey(200, 1), b = Grey(206, 2);
  cv::Mat mask(kFrame, CV_8UC1);
  for (auto _ : state) {
    dm642_frame_difference(b.data, a.data, mask.data, static_cast<int32_t>(a.total()), 25);
    benchmark::DoNotOptimize(mask.data);
  }
  Predicted(state, model::FrameDifferenceTime(kFrame.width, kFrame.height, kModel));
}

void BM_FrameDifference_Float(benchmark::State& state) {
  const cv::Mat frames[2] = {Grey(200, 1), Grey(206, 2)};
  auto bgsub = perception::CreateFrameDifference({});
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bgsub->Apply(frames[i++ % 2], nullptr).data);
}

void BM_ApproxMedian_Dm642(benchmark::State& state) {
  const cv::Mat frames[2] = {Grey(200, 1), Grey(206, 2)};
  cv::Mat background = frames[0].clone(), mask(kFrame, CV_8UC1);
  int i = 0;
  for (auto _ : state) {
    dm642_approx_median_step(frames[i++ % 2].data, background.data, mask.data,
                             static_cast<int32_t>(background.total()), 25);
    benchmark::DoNotOptimize(mask.data);
  }
  Predicted(state, model::ApproxMedianTime(kFrame.width, kFrame.height, kModel));
}

void BM_ApproxMedian_Float(benchmark::State& state) {
  const cv::Mat frames[2] = {Grey(200, 1), Grey(206, 2)};
  auto bgsub = perception::CreateApproxMedian({});
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bgsub->Apply(frames[i++ % 2], nullptr).data);
}

void BM_PackUnpack_Dm642(benchmark::State& state) {
  const cv::Mat mask = LeaderMask();
  cv::Mat out(kFrame, CV_8UC1);
  std::vector<uint32_t> bits(dm642_mask_words(kFrame.width) * kFrame.height);
  const int words = dm642_mask_words(kFrame.width);
  for (auto _ : state) {
    for (int r = 0; r < kFrame.height; ++r) {
      dm642_pack_mask_row(mask.ptr(r), kFrame.width, &bits[r * words]);
      dm642_unpack_mask_row(&bits[r * words], kFrame.width, out.ptr(r));
    }
    benchmark::DoNotOptimize(out.data);
  }
  Predicted(state, {"pack + unpack",
                    model::PackMaskTime(kFrame.width, kFrame.height, kModel).cycles() +
                        model::UnpackMaskTime(kFrame.width, kFrame.height, kModel).cycles()});
}

void BM_Erode3x3_Dm642(benchmark::State& state) {
  const std::vector<uint32_t> bits = Pack(LeaderMask());
  std::vector<uint32_t> out(bits.size());
  for (auto _ : state) {
    dm642_erode_3x3(bits.data(), out.data(), kFrame.width, kFrame.height);
    benchmark::DoNotOptimize(out.data());
  }
  Predicted(state, model::Morphology3x3Time(kFrame.width, kFrame.height, kModel));
}

void BM_Erode3x3_OpenCv(benchmark::State& state) {
  const cv::Mat mask = LeaderMask();
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat out;
  for (auto _ : state) {
    cv::erode(mask, out, kernel);
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_Components_Dm642(benchmark::State& state) {
  const std::vector<uint32_t> bits = Pack(LeaderMask());
  std::vector<dm642_run> runs(20000);
  std::vector<dm642_box> boxes(4000);
  for (auto _ : state) {
    benchmark::DoNotOptimize(dm642_component_boxes(bits.data(), kFrame.width, kFrame.height,
                                                   runs.data(), 20000, boxes.data(), 4000));
  }
  Predicted(state, model::ComponentsTime(kFrame.width, kFrame.height, Runs(LeaderMask()), kModel));
}

void BM_Components_OpenCv(benchmark::State& state) {
  const cv::Mat mask = LeaderMask();
  cv::Mat labels, stats, centroids;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S));
  }
}

// Moments on the silhouette's box (the fixed kernel's input); the float
// version on the same box and, as the pipeline calls it, on the whole frame.
const cv::Rect kLeaderBox(267, 217, 101, 61);  // the silhouette's bounding box

void BM_Moments_Dm642(benchmark::State& state) {
  const cv::Mat box = LeaderMask()(kLeaderBox);
  for (auto _ : state) {
    dm642_raw_moments raw;
    dm642_central_moments central;
    dm642_raw_moments_u8(box.data, static_cast<int32_t>(box.step), box.cols, box.rows,
                         DM642_WEIGHT_BINARY, &raw);
    dm642_central_moments_from_raw(&raw, &central);
    benchmark::DoNotOptimize(dm642_tilt_q30(&central));
  }
  Predicted(state,
            model::MomentsTime(box.cols, box.rows, Runs(box), cv::countNonZero(box), kModel));
}

void BM_Moments_Float(benchmark::State& state) {
  const cv::Mat mask = LeaderMask();
  const cv::Mat image = state.range(0) ? mask : mask(kLeaderBox);
  for (auto _ : state) {
    benchmark::DoNotOptimize(perception::PrincipalAxisAngleRad(perception::ComputeMoments(image)));
  }
}

// Zernike magnitudes n <= 12 on the silhouette's box (wide = 0) or on the
// silhouette scaled by 5 (wide = 1, about 500 x 300 px: the kernel's path
// for regions beyond 256 px, dm642/zernike.h): the Q15 kernel and the float
// basis with the same 64 x 64 grid.
cv::Mat ZernikeBox(const benchmark::State& state) {
  const cv::Mat box = LeaderMask()(kLeaderBox);
  if (state.range(0) == 0) return box;
  cv::Mat wide;
  cv::resize(box, wide, cv::Size(), 5, 5, cv::INTER_NEAREST);
  return wide;
}

void BM_Zernike_Dm642(benchmark::State& state) {
  const cv::Mat box = ZernikeBox(state);
  std::vector<dm642_zernike_tables> tables(1);
  if (dm642_zernike_build_tables(tables.data()) != 0) {
    state.SkipWithError("tables");
    return;
  }
  std::vector<uint32_t> grid(DM642_ZERNIKE_GRID * DM642_ZERNIKE_GRID);
  int32_t magnitudes[DM642_ZERNIKE_MOMENTS];
  for (auto _ : state) {
    if (dm642_zernike_magnitudes_q15(box.data, static_cast<int32_t>(box.step), box.cols, box.rows,
                                     tables.data(), grid.data(), magnitudes) != 0) {
      state.SkipWithError("domain");
      return;
    }
    benchmark::DoNotOptimize(magnitudes[0]);
  }
  if (state.range(0) == 0) {
    Predicted(state,
              model::ZernikeTime(box.cols, box.rows, Runs(box), cv::countNonZero(box), kModel));
  }
}

void BM_Zernike_Float(benchmark::State& state) {
  const cv::Mat box = ZernikeBox(state);
  perception::ZernikeOptions options;
  options.max_order = DM642_ZERNIKE_MAX_ORDER;
  options.grid_size = DM642_ZERNIKE_GRID;
  const auto basis = perception::ZernikeBasis::Create(options);
  for (auto _ : state) benchmark::DoNotOptimize(basis->Magnitudes(box));
}

// The leader pipeline's blob extraction in a 160 x 120 window around the
// 100 x 60 object (|I - B|, threshold, closing, components, merge,
// coverage): the dm642 kernels and the float ones (LeaderKernels::Blobs).
void Blobs(benchmark::State& state, const perception::LeaderKernels& kernels) {
  const cv::Mat background = Grey(700, 1), frame = Grey(200, 1);  // the object off / on
  const cv::Rect window(170, 170, 160, 120);
  const perception::LeaderBlobOptions o;
  for (auto _ : state) {
    const auto blobs = kernels.Blobs(frame(window), background(window), window.tl(), o);
    if (blobs.empty()) {
      state.SkipWithError("no blob");
      return;
    }
    benchmark::DoNotOptimize(blobs.front().area_px);
  }
}
void BM_Blobs_Dm642(benchmark::State& state) { Blobs(state, *perception::Dm642LeaderKernels()); }
void BM_Blobs_Float(benchmark::State& state) { Blobs(state, *perception::FloatLeaderKernels()); }

// One mean shift update per frame on grey frames whose 100 x 60 bright
// object moves 6 px between them (the tracker's 16 bins, 10 iterations).
void BM_MeanShift_Dm642(benchmark::State& state) {
  const cv::Mat frames[2] = {Grey(200, 1), Grey(206, 2)};
  dm642_mean_shift_model model;
  const dm642_rect start = {190, 190, 120, 80};
  dm642_mean_shift_init(frames[0].data, static_cast<int32_t>(frames[0].step), kFrame.width,
                        kFrame.height, start, 4, &model);
  int i = 0;
  int64_t iterations = 0;  // of the last update (the two frames alternate)
  for (auto _ : state) {
    dm642_rect window = start;
    int32_t rho_q15;
    iterations = dm642_mean_shift_track(frames[i++ % 2].data, kFrame.width, kFrame.width,
                                        kFrame.height, &model, 10, &window, &rho_q15);
    benchmark::DoNotOptimize(iterations);
  }
  Predicted(state, model::MeanShiftTime(start.width, start.height, std::max<int64_t>(1, iterations),
                                        16, kModel));
}

void BM_MeanShift_Float(benchmark::State& state) {
  const cv::Mat frames[2] = {Grey(200, 1), Grey(206, 2)};
  const cv::Rect start(190, 190, 120, 80);
  auto tracker = perception::CreateMeanShiftTracker({});
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    (void)(*tracker)->Init(frames[0], start);
    state.ResumeTiming();
    benchmark::DoNotOptimize((*tracker)->Update(frames[i++ % 2]).box);
  }
}

template <typename LineKernel>
void ByLines(const cv::Mat& grey, cv::Mat& out, LineKernel kernel) {
  for (int r = 1; r + 1 < grey.rows; ++r) {
    kernel(grey.ptr(r - 1), grey.ptr(r), grey.ptr(r + 1), out.ptr(r), grey.cols);
  }
}

void BM_Sobel_Dm642(benchmark::State& state) {
  const cv::Mat grey = Grey(200, 1);
  cv::Mat out(kFrame, CV_8UC1);
  for (auto _ : state) {
    ByLines(grey, out, dm642_sobel_3x3_line);
    benchmark::DoNotOptimize(out.data);
  }
  Predicted(state, model::Sobel3x3Time(kFrame.width, kFrame.height, kModel));
}

void BM_Sobel_OpenCv(benchmark::State& state) {
  const cv::Mat grey = Grey(200, 1);
  cv::Mat dx, dy, sum, out;
  for (auto _ : state) {
    cv::Sobel(grey, dx, CV_16S, 1, 0, 3);
    cv::Sobel(grey, dy, CV_16S, 0, 1, 3);
    cv::add(cv::abs(dx), cv::abs(dy), sum, cv::noArray(), CV_16S);
    sum.convertTo(out, CV_8U);
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_Median3x3_Dm642(benchmark::State& state) {
  const cv::Mat grey = Grey(200, 1);
  cv::Mat out(kFrame, CV_8UC1);
  for (auto _ : state) {
    ByLines(grey, out, dm642_median_3x3_line);
    benchmark::DoNotOptimize(out.data);
  }
  Predicted(state, model::Median3x3Time(kFrame.width, kFrame.height, kModel));
}

void BM_Median3x3_OpenCv(benchmark::State& state) {
  const cv::Mat grey = Grey(200, 1);
  cv::Mat out;
  for (auto _ : state) {
    cv::medianBlur(grey, out, 3);
    benchmark::DoNotOptimize(out.data);
  }
}

// The leader pipeline's frame on the board as the model predicts it, for
// the bench scene (runs, box and pixel counts from LeaderMask()); the time
// measured here is only the model's own cost. The stabiliser is not in it.
void BM_LeaderFrame_Model(benchmark::State& state) {
  const cv::Mat mask = LeaderMask();
  model::LeaderFrame frame;
  frame.width = kFrame.width;
  frame.height = kFrame.height;
  frame.mask_runs = Runs(mask);
  frame.box_width = kLeaderBox.width;
  frame.box_height = kLeaderBox.height;
  frame.box_runs = Runs(mask(kLeaderBox));
  frame.object_pixels = cv::countNonZero(mask(kLeaderBox));
  auto predicted = model::PredictLeaderFrame(frame, kModel);
  for (auto _ : state) {
    predicted = model::PredictLeaderFrame(frame, kModel);
    benchmark::DoNotOptimize(predicted);
  }
  if (!predicted.ok()) {
    state.SkipWithError(predicted.status().message().c_str());
    return;
  }
  for (const model::KernelTime& k : predicted->kernels) {
    std::string name = k.name;
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    state.counters[name + "_ms"] += k.ms(kModel);
  }
  state.counters["total_ms"] = predicted->total_ms;
  state.counters["paper_ms"] = model::kPaperLeaderFrameMs;
}

void Configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
}

BENCHMARK(BM_FrameDifference_Dm642)->Apply(Configure);
BENCHMARK(BM_FrameDifference_Float)->Apply(Configure);
BENCHMARK(BM_ApproxMedian_Dm642)->Apply(Configure);
BENCHMARK(BM_ApproxMedian_Float)->Apply(Configure);
BENCHMARK(BM_PackUnpack_Dm642)->Apply(Configure);
BENCHMARK(BM_Erode3x3_Dm642)->Apply(Configure);
BENCHMARK(BM_Erode3x3_OpenCv)->Apply(Configure);
BENCHMARK(BM_Components_Dm642)->Apply(Configure);
BENCHMARK(BM_Components_OpenCv)->Apply(Configure);
BENCHMARK(BM_Moments_Dm642)->Apply(Configure);
BENCHMARK(BM_Moments_Float)->ArgName("whole_frame")->Arg(0)->Arg(1)->Apply(Configure);
BENCHMARK(BM_Zernike_Dm642)->ArgName("wide")->Arg(0)->Arg(1)->Apply(Configure);
BENCHMARK(BM_Zernike_Float)->ArgName("wide")->Arg(0)->Arg(1)->Apply(Configure);
BENCHMARK(BM_Blobs_Dm642)->Apply(Configure);
BENCHMARK(BM_Blobs_Float)->Apply(Configure);
BENCHMARK(BM_MeanShift_Dm642)->Apply(Configure);
BENCHMARK(BM_MeanShift_Float)->Apply(Configure);
BENCHMARK(BM_Sobel_Dm642)->Apply(Configure);
BENCHMARK(BM_Sobel_OpenCv)->Apply(Configure);
BENCHMARK(BM_Median3x3_Dm642)->Apply(Configure);
BENCHMARK(BM_Median3x3_OpenCv)->Apply(Configure);
BENCHMARK(BM_LeaderFrame_Model)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
