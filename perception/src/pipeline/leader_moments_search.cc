// Searching (acquisition) of the leader_moments pipeline: candidates around
// where the topology expects the leader (figure-ground against the window's
// row median) and wherever the subtractor sees motion; identification and
// the prior pick one, which starts a track and a background model that
// never saw the leader.
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "uavtb/perception/pipeline/leader_moments_internal.h"
#include "uavtb/perception/track/camera_pose.h"

namespace uavtb::perception::internal {

std::optional<Blob> MomentsPipeline::Search(const render::Frame& frame, const cv::Mat& grey,
                                            const cv::Matx33d* H, const VehicleState& ego,
                                            StageClock& clock) {
  const cv::Mat motion = subtractor_->Apply(grey, H);
  clock.Lap(LeaderStage::kBgsub);
  const render::CameraModel& camera = frame.camera_model;
  const std::optional<Vec3> expected = ExpectedInCamera(camera, ego);
  const std::optional<Vec2> expected_uv = expected ? camera.Project(*expected) : std::nullopt;
  // The leader's expected span in pixels sizes the median and gates the
  // candidates (nullopt: no prior, any size goes).
  const std::optional<double> span_px =
      expected_uv ? std::optional<double>(camera.fx() * opt_.tracker.leader_span_m / expected->z())
                  : std::nullopt;
  const cv::Rect area = SearchArea(camera, ego, grey.size());
  std::vector<Candidate> candidates;
  if (expected_uv && !area.empty()) {
    const cv::Mat background = RowMedianPatch(grey, area, MedianWidth(*span_px));
    for (const Blob& b : kernels_->Blobs(grey(area), background, area.tl(), blob_opt_)) {
      AddCandidate(grey, b.box, span_px, candidates);
    }
  }
  if (!motion.empty() && !area.empty()) {
    for (const cv::Rect& box : MotionBoxes(motion(area), area.tl())) {
      AddCandidate(grey, box, span_px, candidates);
    }
  }
  clock.Lap(LeaderStage::kBlob);
  std::optional<Candidate> best = Choose(candidates, expected_uv, span_px);
  clock.Lap(LeaderStage::kIdentify);
  if (!best) return std::nullopt;

  subtractor_->Reset();
  cv::Mat feed = grey.clone();
  PaintFootprint(feed, best->background, best->window, best->blob, kFootprintGrowPx);
  subtractor_->Apply(feed, nullptr);
  clock.Lap(LeaderStage::kBgsub);
  tracking_ = true;
  missed_ = 0;
  since_identify_ = 0;
  Keep(best->blob);
  if (mean_shift_) StartMeanShift(frame.image, best->blob);
  clock.Lap(LeaderStage::kTrack);
  return best->blob;
}

// The blob of the window grown around `box`, against that window's row
// median (sized by the expected span, or by the box without a prior).
void MomentsPipeline::AddCandidate(const cv::Mat& grey, const cv::Rect& box,
                                   const std::optional<double>& span_px,
                                   std::vector<Candidate>& out) const {
  constexpr size_t kMaxCandidates = 8;
  if (out.size() >= kMaxCandidates) return;
  Candidate c;
  c.window = GrowWindow(cv::Rect2d(box), opt_.window_growth, opt_.window_pad_px, grey.size());
  if (c.window.empty()) return;
  c.background = RowMedianPatch(grey, c.window,
                                MedianWidth(span_px.value_or(std::max(box.width, box.height))));
  std::vector<Blob> blobs = kernels_->Blobs(grey(c.window), c.background, c.window.tl(), blob_opt_);
  std::optional<Blob> blob = Nearest(blobs, Centre(cv::Rect2d(box)));
  if (!blob) return;
  for (const Candidate& other : out) {
    if ((other.blob.box & blob->box).area() > 0) return;  // found already
  }
  c.blob = std::move(*blob);
  out.push_back(std::move(c));
}

// The leader among the candidates: with a prior, one 0.5 to 2 times its
// expected span wide and at most 1.5 times it high; with identification,
// one whose nearest entry is the leader's within max_identify_distance; of
// those, the one nearest the expected pixel (the topology decides between
// two vehicles of one class), or the largest without a prior.
std::optional<Candidate> MomentsPipeline::Choose(std::vector<Candidate>& candidates,
                                                 const std::optional<Vec2>& expected_uv,
                                                 const std::optional<double>& span_px) const {
  std::optional<Candidate> best;
  for (Candidate& c : candidates) {
    if (span_px && (c.blob.box.width < 0.5 * *span_px || c.blob.box.width > 2.0 * *span_px ||
                    c.blob.box.height > 1.5 * *span_px)) {
      continue;
    }
    if (!IsLeader(c.blob)) continue;
    c.distance = expected_uv ? (c.blob.centroid_px - *expected_uv).norm() : -c.blob.area_px;
    if (!best || c.distance < best->distance) best = c;
  }
  return best;
}

bool MomentsPipeline::IsLeader(const Blob& blob) const {
  if (!res_.identify_table) return true;
  const PoseEstimate match = res_.identify_table->Lookup(blob.mask, kAnyObject);
  return match.found && match.object_index == opt_.leader_object &&
         match.distance <= opt_.max_identify_distance;
}

// Boxes of the motion mask's components, largest first. A mover's edges
// are a fraction of it, so components down to a quarter of min_area_px
// count.
std::vector<cv::Rect> MomentsPipeline::MotionBoxes(const cv::Mat& mask, cv::Point origin) const {
  std::vector<std::pair<int, cv::Rect>> found;
  for (const auto& [area, box] : kernels_->Components(mask)) {
    if (area * 4 < opt_.min_area_px) continue;
    found.push_back({area, box + origin});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<cv::Rect> boxes;
  for (const auto& f : found) boxes.push_back(f.second);
  return boxes;
}

// The expected leader in the camera frame (nullopt: none set, or behind).
std::optional<Vec3> MomentsPipeline::ExpectedInCamera(const render::CameraModel& camera,
                                                      const VehicleState& ego) const {
  if (!expected_) return std::nullopt;
  const Vec3 p_cam = CameraPoseOf(camera, ego).ToCamera(*expected_);
  if (p_cam.z() < 0.5) return std::nullopt;
  return p_cam;
}

// Around the expected leader: its span plus search_margin_m on each side;
// the whole frame when no leader is expected in view.
cv::Rect MomentsPipeline::SearchArea(const render::CameraModel& camera, const VehicleState& ego,
                                     cv::Size size) const {
  const std::optional<Vec3> p = ExpectedInCamera(camera, ego);
  const std::optional<Vec2> uv = p ? camera.Project(*p) : std::nullopt;
  if (!uv) return GrowWindow(cv::Rect2d(0, 0, size.width, size.height), 0, 0, size);
  const double half =
      camera.fx() * (0.5 * opt_.tracker.leader_span_m + opt_.search_margin_m) / p->z();
  return GrowWindow(cv::Rect2d(uv->x() - half, uv->y() - half, 2 * half, 2 * half), 0, 0, size);
}

}  // namespace uavtb::perception::internal
