// Per-frame cost of the leader identification, pose look-up (moments and the
// visible-part match) and mean shift tracking building blocks on 640 x 480
// input: a foreground mask holding one
// ~100 x 60 px fixed-wing silhouette (as bench_moments), and a colour frame
// with an orange ~40 px blob on grey noise. Reported as the median of 5
// repetitions, in ms.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/core/rng.h"
#include "uavtb/perception/identify/moment_identifier.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/perception/pose/silhouette_match.h"
#include "uavtb/perception/track/mean_shift_tracker.h"

namespace {

namespace perception = uavtb::perception;

// Wings (100 px span, swept), fuselage (60 px) and tailplane about `c`,
// turned by `angle_deg` on a 640 x 480 mask.
cv::Mat LeaderMask(double angle_deg = 0) {
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  const cv::Point c(317, 243);
  const std::vector<cv::Point> wings = {
      {c.x - 50, c.y + 2}, {c.x - 8, c.y - 14}, {c.x + 8, c.y - 14}, {c.x + 50, c.y + 2},
      {c.x + 50, c.y + 8}, {c.x + 8, c.y + 4},  {c.x - 8, c.y + 4},  {c.x - 50, c.y + 8}};
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{wings}, cv::Scalar(255));
  cv::ellipse(mask, c + cv::Point(0, 4), cv::Size(5, 30), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(c.x - 16, c.y + 26, 32, 6), cv::Scalar(255), cv::FILLED);
  if (angle_deg == 0) return mask;
  cv::Mat turned;
  cv::warpAffine(mask, turned, cv::getRotationMatrix2D(cv::Point2f(c), angle_deg, 1.0),
                 mask.size());
  cv::threshold(turned, turned, 127, 255, cv::THRESH_BINARY);
  return turned;
}

// Identification against 36 views (the silhouette turned in 10 degree steps)
// of each of 4 objects, 144 entries; state.range(0) is the MomentKind.
void BM_MomentIdentify(benchmark::State& state) {
  perception::MomentIdentifierOptions options;
  options.signature.kind = static_cast<perception::MomentKind>(state.range(0));
  auto identifier = perception::CreateMomentIdentifier(options);
  if (!identifier.ok()) {
    state.SkipWithError(identifier.status().message().c_str());
    return;
  }
  for (int view = 0; view < 36; ++view) {
    const cv::Mat mask = LeaderMask(10.0 * view);
    for (int object = 0; object < 4; ++object) (*identifier)->Add(object, view, mask);
  }
  const cv::Mat query = LeaderMask(23);
  for (auto _ : state) benchmark::DoNotOptimize((*identifier)->Identify(query));
}

// Database-1: 1331 entries. Their vectors are the silhouette's Zernike
// magnitudes with a seeded relative jitter of 10 %: the scan's cost does not
// depend on the values, and rendering 1331 views is not what is measured.
void BM_PoseLookupDatabase1(benchmark::State& state) {
  auto table = perception::CreatePoseTable(perception::PoseTableOptions{});
  if (!table.ok()) {
    state.SkipWithError(table.status().message().c_str());
    return;
  }
  const cv::Mat mask = LeaderMask();
  const std::vector<double> signature = (*table)->signature().Compute(mask);
  uavtb::Rng rng(1, "bench.leader", "pose_table");
  for (const perception::PoseAngles& angles : perception::GridPoses(perception::kDatabase1Grid)) {
    perception::PoseEntry entry{0, angles, signature, 0.1, 1900};
    for (double& v : entry.signature) v *= 1 + rng.Uniform(-0.1, 0.1);
    (*table)->AddEntry(entry);
  }
  const cv::Mat query = LeaderMask(23);
  for (auto _ : state) benchmark::DoNotOptimize((*table)->Lookup(query, perception::kAnyObject));
}

// For comparison: the query's signature alone (the part of the look-up
// that is not the scan).
void BM_ZernikeSignature(benchmark::State& state) {
  auto signature = perception::MomentSignature::Create(perception::MomentSignatureOptions{});
  const cv::Mat query = LeaderMask(23);
  for (auto _ : state) benchmark::DoNotOptimize(signature->Compute(query));
}

cv::Mat ColourFrame(cv::Point blob) {
  cv::Mat frame(480, 640, CV_8UC3);
  uavtb::Rng rng(2, "bench.leader", "frame");
  for (int r = 0; r < frame.rows; ++r) {
    for (int c = 0; c < frame.cols; ++c) {
      const auto g = static_cast<uint8_t>(rng.UniformInt(90, 160));
      frame.at<cv::Vec3b>(r, c) = {g, g, g};
    }
  }
  cv::circle(frame, blob, 20, cv::Scalar(20, 120, 240), cv::FILLED);
  return frame;
}

// One Update: HSV conversion of the frame, back-projection, mean shift and
// the Bhattacharyya coefficient. The frames alternate between two blob
// positions 6 px apart so every step moves the box. state.range(0): 3 for
// colour, 1 for the grey (infrared) path.
void BM_MeanShiftStep(benchmark::State& state) {
  std::vector<cv::Mat> frames = {ColourFrame({300, 240}), ColourFrame({306, 240})};
  if (state.range(0) == 1) {
    for (cv::Mat& f : frames) cv::cvtColor(f, f, cv::COLOR_BGR2GRAY);
  }
  auto tracker = perception::CreateMeanShiftTracker(perception::MeanShiftTrackerOptions{});
  if (!tracker.ok() || !(*tracker)->Init(frames[0], cv::Rect(276, 216, 48, 48)).ok()) {
    state.SkipWithError("tracker init failed");
    return;
  }
  size_t k = 1;
  for (auto _ : state) benchmark::DoNotOptimize((*tracker)->Update(frames[k++ % 2]));
}

// The visible-part pose match (silhouette_match.h) on eval-leader's scale:
// state.range(0) views (343: Database-2, 1331: Database-1) of a ~350 px
// silhouette on 800 x 600 masks (the bench silhouette, scaled 3.5 and
// turned in equal steps), queried with one view's left 30 % cut away.
cv::Mat LargeView(double angle_deg) {
  const cv::Mat small = LeaderMask();
  cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(317, 243), angle_deg, 3.5);
  m.at<double>(0, 2) += 400 - 317;
  m.at<double>(1, 2) += 300 - 243;
  cv::Mat out;
  cv::warpAffine(small, out, m, cv::Size(800, 600));
  cv::threshold(out, out, 127, 255, cv::THRESH_BINARY);
  return out;
}

void BM_SilhouetteMatch(benchmark::State& state) {
  auto matcher = perception::SilhouetteMatcher::Create({});
  if (!matcher.ok()) {
    state.SkipWithError(matcher.status().message().c_str());
    return;
  }
  const int views = static_cast<int>(state.range(0));
  for (int k = 0; k < views; ++k) {
    (*matcher)->Add(0, {}, LargeView(360.0 * k / views));
  }
  cv::Mat query = LargeView(360.0 * 7 / views);
  const cv::Rect box = cv::boundingRect(query);
  query(cv::Rect(box.x, box.y, box.width * 3 / 10, box.height)).setTo(0);
  for (auto _ : state) benchmark::DoNotOptimize((*matcher)->Match(query, 0, 1.0));
}

void Configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}

BENCHMARK(BM_MomentIdentify)->ArgName("kind")->Arg(0)->Arg(1)->Arg(2)->Apply(Configure);
BENCHMARK(BM_PoseLookupDatabase1)->Apply(Configure);
BENCHMARK(BM_ZernikeSignature)->Apply(Configure);
BENCHMARK(BM_MeanShiftStep)->ArgName("channels")->Arg(3)->Arg(1)->Apply(Configure);
BENCHMARK(BM_SilhouetteMatch)->ArgName("views")->Arg(343)->Arg(1331)->Apply(Configure);

}  // namespace

BENCHMARK_MAIN();
