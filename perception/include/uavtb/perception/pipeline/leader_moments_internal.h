// The leader_moments pipeline's private parts (leader_moments_pipeline.h):
// window geometry, background patches and blob extraction
// (leader_moments_pipeline_segment.cc), and the pipeline class itself.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "uavtb/core/types.h"
#include "uavtb/perception/pipeline/leader_moments_pipeline.h"

namespace uavtb::perception::internal {

// `box` grown by `growth` of its size on every side plus `pad_px`, clipped
// to the frame less a one-pixel border. Empty when nothing is left.
cv::Rect GrowWindow(const cv::Rect2d& box, double growth, int pad_px, cv::Size frame);

// A background for `window` of `grey` without small objects: each pixel
// the median of the `width` pixels of its row centred on it (odd; the row
// taken from the frame beyond the window, clamped at the frame's edge). A
// straight edge that is not vertical (the horizon, tilted or not, a road)
// survives, since the median of a row segment centred on a pixel picks the
// side of the edge the pixel is on; anything narrower than half the
// segment along its rows (a leader of span < width / 2) is removed. A
// square median would carve a bump into the horizon under a leader just
// above it (sky pixels there see more ground plus leader than sky).
cv::Mat RowMedianPatch(const cv::Mat& grey, const cv::Rect& window, int width);

// The background `background_prev` (registered to the previous frame)
// warped by H_curr_prev into the current frame over `window` (bilinear,
// border replicated), as the subtractors warp their models; without H the
// window is copied.
cv::Mat WarpWindow(const cv::Mat& background_prev, const cv::Matx33d* H_curr_prev,
                   const cv::Rect& window);

using BlobOptions = LeaderBlobOptions;
// The silhouette of one blob, in frame pixels: `box` its tight box, `mask`
// over it 255 where the coverage is >= 1/2, `area_px` and `centroid_px`
// coverage-weighted.
using Blob = LeaderSilhouette;

// The float kernels' blob extraction (LeaderKernels::Blobs):
// Blobs of |window_grey - window_background| > threshold: closing, 8-connected
// components, each component with the others within merge_gap_px of its box
// merged into it, largest first; none below min_area_px. Components that
// reach the window's edge are background structure cut by the window (a
// horizon, a road) or a leader the window has lost, and are left out. Coverage: an edge
// pixel's difference over the largest difference of blob pixels within 2 px
// (a pixel half covered differs by half the local contrast), interior
// pixels 1, and the one-pixel ring outside the mask is counted the same way,
// so the area and centroid are not biased by where the threshold cuts the
// anti-aliased rim. `origin` is the window's top-left pixel in the frame.
std::vector<Blob> ExtractBlobs(const cv::Mat& window_grey, const cv::Mat& window_background,
                               cv::Point origin, const BlobOptions& options);

// The merge groups of blob extraction, over components given as (area,
// box): largest first, each seed with every component within merge_gap_px
// of the group's box (transitively), components reaching the window's edge
// left out. `members` index `components`; `area` is their pixel count.
struct ComponentGroup {
  std::vector<int> members;
  cv::Rect box;
  int area = 0;
};
std::vector<ComponentGroup> GroupComponents(const std::vector<std::pair<int, cv::Rect>>& components,
                                            cv::Size window, int merge_gap_px);

// The float kernels' components (LeaderKernels::Components).
std::vector<std::pair<int, cv::Rect>> ComponentBoxes(const cv::Mat& mask);

// Replaces, in `frame`, the pixels of `blob` (its mask dilated by grow_px)
// that lie in `window` by `window_background` (which covers `window`): the
// frame the subtractor learns from then holds no leader.
void PaintFootprint(cv::Mat& frame, const cv::Mat& window_background, const cv::Rect& window,
                    const Blob& blob, int grow_px);

// Accumulates the wall time since the previous lap into one stage.
class StageClock {
 public:
  explicit StageClock(std::array<double, kLeaderStageCount>& ms);
  void Lap(LeaderStage stage);

 private:
  std::array<double, kLeaderStageCount>& ms_;
  std::chrono::steady_clock::time_point t_;
};

// A candidate found while searching: its blob, the window around it and
// that window's figure-ground background.
struct Candidate {
  Blob blob;
  cv::Rect window;
  cv::Mat background;
  double distance = 0;  // pixels to the expected point (minus the area without one)
};

// The pipeline (leader_moments_pipeline.h). Two states: searching
// (leader_moments_pipeline_search.cc: acquisition around the expected
// leader, or wherever the subtractor sees motion) and tracking
// (leader_moments_pipeline.cc: a window follows the leader; the subtractor
// learns each frame with the leader's footprint painted out).
class MomentsPipeline final : public LeaderMomentsPipeline {
 public:
  MomentsPipeline(const LeaderMomentsOptions& options, const LeaderMomentsResources& resources);

  LeaderEstimate Process(const PipelineInput& input) override;
  const Detections& last_detections() const override { return detections_; }
  const LeaderRelativePose& last_pose() const override { return pose_; }
  const std::array<double, kLeaderStageCount>& last_stage_ms() const override { return stage_ms_; }
  bool tracking() const override { return tracking_; }
  const LeaderWork& last_work() const override { return work_; }

 private:
  cv::Mat AdaptToNoise(const cv::Mat& grey);
  cv::Mat CompensateGain(const cv::Mat& grey, const cv::Matx33d* H);
  // Tracking.
  std::optional<Blob> Track(const render::Frame& frame, const cv::Mat& grey, const cv::Matx33d* H,
                            StageClock& clock);
  bool LooksLikeLast(const Blob& blob) const;
  void Measure(const Blob& blob, const render::CameraModel& camera, StageClock& clock);
  void Keep(const Blob& blob);
  void NoteWork(const Blob& blob);
  bool BoxChanged(const Blob& blob) const;
  void StartMeanShift(const cv::Mat& image, const Blob& blob);
  void Miss();
  void Lose();
  // Searching.
  std::optional<Blob> Search(const render::Frame& frame, const cv::Mat& grey, const cv::Matx33d* H,
                             const VehicleState& ego, StageClock& clock);
  void AddCandidate(const cv::Mat& grey, const cv::Rect& box, const std::optional<double>& span_px,
                    std::vector<Candidate>& out) const;
  std::optional<Candidate> Choose(std::vector<Candidate>& candidates,
                                  const std::optional<Vec2>& expected_uv,
                                  const std::optional<double>& span_px) const;
  bool IsLeader(const Blob& blob) const;
  std::vector<cv::Rect> MotionBoxes(const cv::Mat& mask, cv::Point origin) const;
  std::optional<Vec3> ExpectedInCamera(const render::CameraModel& camera,
                                       const VehicleState& ego) const;
  cv::Rect SearchArea(const render::CameraModel& camera, const VehicleState& ego,
                      cv::Size size) const;

  LeaderMomentsOptions opt_;
  LeaderMomentsResources res_;
  std::shared_ptr<const LeaderKernels> kernels_;
  BlobOptions blob_opt_;
  std::unique_ptr<Stabilizer> stabilizer_;
  std::unique_ptr<BackgroundSubtractor> subtractor_;
  std::unique_ptr<MeanShiftTracker> mean_shift_;
  NoiseTracker noise_;
  double gain_ = 1.0;  // this frame's gain against the background model
  LeaderTracker tracker_;
  std::optional<Vec3> expected_;
  bool tracking_ = false;
  bool mean_shift_active_ = false;
  cv::Rect mean_shift_box_;
  Vec2 last_centroid_ = Vec2::Zero();
  cv::Size last_size_;
  double last_area_ = 0;
  int missed_ = 0;
  int since_identify_ = 0;
  Detections detections_;
  LeaderRelativePose pose_;
  LeaderWork work_;
  std::array<double, kLeaderStageCount> stage_ms_{};
};

// Geometry shared by both halves.
Vec2 Centre(const cv::Rect2d& r);
cv::Rect2d BoxAt(const Vec2& centre, cv::Size size);
// The blob whose centroid is nearest `to` (nullopt when there is none).
std::optional<Blob> Nearest(std::vector<Blob>& blobs, const Vec2& to);
// The row-median width that removes a leader of this span: twice it (odd,
// 9..241 px).
int MedianWidth(double span_px);
// The leader's footprint painted out of the subtractor's frame: its mask
// grown by this much (anti-aliased rim and parts just below the threshold).
inline constexpr int kFootprintGrowPx = 3;

}  // namespace uavtb::perception::internal
