// Stabiliser: Shi-Tomasi corners -> pyramidal Lucas-Kanade -> RANSAC
// homography, on a downscaled copy of the frame (stabilize/stabilizer.h).
//
// Each frame is decimated, its LK pyramid (with derivatives) built and its
// corners detected once; Update keeps them for the next frame, so the steady
// state costs one resize, one pyramid, one corner detection, one LK pass and
// one RANSAC fit per frame, in buffers reused from frame to frame.
#include "uavtb/perception/stabilize/stabilizer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavtb/perception/stabilize/homography.h"

namespace uavtb::perception {
namespace {

// One frame prepared for tracking: its LK pyramid and Shi-Tomasi corners
// (downscaled pixels); `small` is the buffer for the downscaled frame.
struct TrackFrame {
  cv::Size full_size;
  cv::Mat small;
  std::vector<cv::Mat> pyramid;
  std::vector<cv::Point2f> corners;
};

EgoMotion Invalid(EgoMotionFailure failure) {
  EgoMotion m;
  m.failure = failure;
  return m;
}

class PyrLkStabilizer final : public Stabilizer {
 public:
  explicit PyrLkStabilizer(const StabilizerOptions& options)
      : opt_(options), window_(options.lk_window_px, options.lk_window_px) {}

  EgoMotion Update(const cv::Mat& grey) override {
    if (!Usable(grey)) return Invalid(EgoMotionFailure::kBadInput);
    if (has_prev_ && grey.size() != prev_.full_size) has_prev_ = false;
    Prepare(grey, curr_);
    EgoMotion m = has_prev_ ? Track(prev_, curr_) : Invalid(EgoMotionFailure::kNoPreviousFrame);
    if (has_prev_) m.good_tracks = static_cast<int>(survivors_.size());
    if (!opt_.keep_tracks || !has_prev_) {
      Redetect(m);
    } else {
      // The surviving tracks go on; too few, or grown old, are replaced.
      curr_.corners = survivors_;
      if (++frames_since_detection_ >= opt_.redetect_every_frames ||
          m.good_tracks < opt_.redetect_below_tracks) {
        Redetect(m);
      }
    }
    std::swap(prev_, curr_);
    has_prev_ = true;
    return m;
  }

  EgoMotion Estimate(const cv::Mat& grey_prev, const cv::Mat& grey_curr) override {
    if (!Usable(grey_prev) || !Usable(grey_curr) || grey_prev.size() != grey_curr.size()) {
      return Invalid(EgoMotionFailure::kBadInput);
    }
    Prepare(grey_prev, scratch_prev_);
    DetectCorners(scratch_prev_);
    Prepare(grey_curr, scratch_curr_);
    return Track(scratch_prev_, scratch_curr_);
  }

  void Reset() override { has_prev_ = false; }

  std::vector<cv::Point2f> Points() const override {
    std::vector<cv::Point2f> out;
    if (!has_prev_) return out;
    const cv::Size small = prev_.pyramid[0].size();
    const float sx = static_cast<float>(prev_.full_size.width) / static_cast<float>(small.width);
    const float sy = static_cast<float>(prev_.full_size.height) / static_cast<float>(small.height);
    out.reserve(prev_.corners.size());
    for (const cv::Point2f& p : prev_.corners) out.push_back(ToFull(p, sx, sy));
    return out;
  }

 private:
  void Redetect(EgoMotion& m) {
    DetectCorners(curr_);
    frames_since_detection_ = 0;
    m.redetected = true;
  }

  // CV_8UC1 and, once downscaled, larger than the LK window (smaller images
  // have nothing to track and would make the pyramid degenerate).
  bool Usable(const cv::Mat& grey) const {
    return !grey.empty() && grey.type() == CV_8UC1 &&
           grey.cols / opt_.downscale > opt_.lk_window_px &&
           grey.rows / opt_.downscale > opt_.lk_window_px;
  }

  void Prepare(const cv::Mat& grey, TrackFrame& f) const {
    f.full_size = grey.size();
    if (opt_.downscale > 1) {
      cv::resize(grey, f.small, cv::Size(grey.cols / opt_.downscale, grey.rows / opt_.downscale), 0,
                 0, cv::INTER_AREA);
    }
    // Level 0 is copied into the pyramid's bordered buffer (no reuse of the
    // input), so the caller may overwrite its frame after the call.
    cv::buildOpticalFlowPyramid(opt_.downscale > 1 ? f.small : grey, f.pyramid, window_,
                                opt_.pyramid_levels, true, cv::BORDER_REFLECT_101,
                                cv::BORDER_CONSTANT, false);
  }

  // On pyramid level corner_level (the vector alternates image, derivative),
  // a view into a bordered buffer whose reflected border is what the
  // detector's own default border would supply. pyrDown's pixel j lies on
  // pixel 2 j of the level below, so a corner at p on level l is at 2^l p on
  // the tracking level.
  void DetectCorners(TrackFrame& f) const {
    if (opt_.grid_step_px > 0) {
      // A fixed grid on the tracking level, clear of the LK window's half.
      const float step = static_cast<float>(opt_.grid_step_px / opt_.downscale);
      const float margin = 0.5f * static_cast<float>(opt_.lk_window_px);
      const cv::Size size = f.pyramid[0].size();
      f.corners.clear();
      for (float y = margin; y < size.height - margin; y += step) {
        for (float x = margin; x < size.width - margin; x += step) f.corners.emplace_back(x, y);
      }
      return;
    }
    const int level = std::min(opt_.corner_level, static_cast<int>(f.pyramid.size()) / 2 - 1);
    const float to_level0 = static_cast<float>(1 << level);
    cv::goodFeaturesToTrack(f.pyramid[2 * level], f.corners, opt_.max_corners, opt_.quality_level,
                            opt_.min_distance_px / (opt_.downscale * to_level0), cv::noArray(),
                            opt_.corner_block_size, opt_.corner_response == CornerResponse::kHarris,
                            opt_.harris_k);
    std::transform(f.corners.begin(), f.corners.end(), f.corners.begin(),
                   [to_level0](const cv::Point2f& p) { return p * to_level0; });
  }

  EgoMotion Track(const TrackFrame& prev, const TrackFrame& curr) {
    EgoMotion m;
    survivors_.clear();
    m.corners = static_cast<int>(prev.corners.size());
    if (m.corners < opt_.min_inliers) return Fail(m, EgoMotionFailure::kTooFewCorners);

    const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                    opt_.lk_max_iterations, opt_.lk_epsilon_px);
    cv::calcOpticalFlowPyrLK(prev.pyramid, curr.pyramid, prev.corners, tracked_, status_, error_,
                             window_, opt_.pyramid_levels, criteria);
    CollectTracks(prev, curr);
    m.tracks = static_cast<int>(src_full_.size());
    for (int i : kept_) survivors_.push_back(tracked_[i]);
    if (m.tracks < opt_.min_inliers) return Fail(m, EgoMotionFailure::kTooFewTracks);

    const cv::Mat H = cv::findHomography(src_full_, dst_full_, cv::RANSAC,
                                         opt_.ransac_reproj_threshold_px, inlier_mask_);
    if (H.empty() || H.type() != CV_64F) return Fail(m, EgoMotionFailure::kNoHomography);
    KeepInliers();
    m.inliers = cv::countNonZero(inlier_mask_);
    if (m.inliers < opt_.min_inliers) return Fail(m, EgoMotionFailure::kTooFewInliers);

    std::optional<cv::Matx33d> refit = cv::Matx33d(H.ptr<double>());
    if (opt_.fit != HomographyFit::kOpenCv) refit = RefitInliers();
    if (!refit) return Fail(m, EgoMotionFailure::kNoHomography);
    cv::Matx33d h = *refit;
    if (!std::isfinite(h(2, 2)) || std::abs(h(2, 2)) < 1e-12) {
      return Fail(m, EgoMotionFailure::kImplausible);
    }
    h *= 1.0 / h(2, 2);
    if (!Plausible(h)) return Fail(m, EgoMotionFailure::kImplausible);
    m.H_curr_prev = h;
    m.rms_px = InlierRms(h);
    m.valid = true;
    m.failure = EgoMotionFailure::kNone;
    return m;
  }

  static EgoMotion Fail(EgoMotion m, EgoMotionFailure failure) {
    m.failure = failure;
    m.valid = false;
    m.H_curr_prev = cv::Matx33d::eye();
    return m;
  }

  // Only the inliers are tracked on: the rest are movers or LK's mistakes.
  void KeepInliers() {
    survivors_.clear();
    for (std::size_t j = 0; j < kept_.size(); ++j) {
      if (inlier_mask_.at<uchar>(static_cast<int>(j))) survivors_.push_back(tracked_[kept_[j]]);
    }
  }

  // The normalised DLT on the RANSAC inliers, refined by Levenberg-Marquardt
  // for HomographyFit::kDltLm.
  std::optional<cv::Matx33d> RefitInliers() {
    inlier_src_.clear();
    inlier_dst_.clear();
    for (std::size_t j = 0; j < src_full_.size(); ++j) {
      if (!inlier_mask_.at<uchar>(static_cast<int>(j))) continue;
      inlier_src_.emplace_back(src_full_[j].x, src_full_[j].y);
      inlier_dst_.emplace_back(dst_full_[j].x, dst_full_[j].y);
    }
    std::optional<cv::Matx33d> h = NormalizedDlt(inlier_src_, inlier_dst_);
    if (h && opt_.fit == HomographyFit::kDltLm)
      h = RefineHomographyLm(*h, inlier_src_, inlier_dst_);
    return h;
  }

  // An INTER_AREA pixel j of a frame shrunk by s covers full-resolution
  // pixels [s j, s j + s), so its centre is at s (j + 0.5) - 0.5.
  static cv::Point2f ToFull(const cv::Point2f& p, float sx, float sy) {
    return {sx * (p.x + 0.5f) - 0.5f, sy * (p.y + 0.5f) - 0.5f};
  }

  // Tracks LK kept that end inside the frame, in full-resolution pixels.
  void CollectTracks(const TrackFrame& prev, const TrackFrame& curr) {
    const cv::Size small = prev.pyramid[0].size();
    const float sx = static_cast<float>(prev.full_size.width) / static_cast<float>(small.width);
    const float sy = static_cast<float>(prev.full_size.height) / static_cast<float>(small.height);
    const auto to_full = [sx, sy](const cv::Point2f& p) { return ToFull(p, sx, sy); };
    const cv::Rect2f inside(0.f, 0.f, static_cast<float>(curr.full_size.width - 1),
                            static_cast<float>(curr.full_size.height - 1));
    src_full_.clear();
    dst_full_.clear();
    kept_.clear();
    for (std::size_t i = 0; i < tracked_.size(); ++i) {
      if (!status_[i]) continue;
      const cv::Point2f q = to_full(tracked_[i]);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !inside.contains(q)) continue;
      src_full_.push_back(to_full(prev.corners[i]));
      dst_full_.push_back(q);
      kept_.push_back(static_cast<int>(i));
    }
  }

  // Consecutive frames of a flying camera change the imaged area little; a
  // fit that flips, collapses or blows up the image is a degenerate sample.
  bool Plausible(const cv::Matx33d& h) const {
    for (int i = 0; i < 9; ++i) {
      if (!std::isfinite(h.val[i])) return false;
    }
    const double det = h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0);
    return det >= 1.0 / opt_.max_area_change && det <= opt_.max_area_change;
  }

  double InlierRms(const cv::Matx33d& h) const {
    double sum_sq = 0;
    int n = 0;
    for (std::size_t i = 0; i < src_full_.size(); ++i) {
      if (!inlier_mask_.at<uchar>(static_cast<int>(i))) continue;
      const cv::Vec3d x = h * cv::Vec3d(src_full_[i].x, src_full_[i].y, 1.0);
      const double ex = x[0] / x[2] - dst_full_[i].x;
      const double ey = x[1] / x[2] - dst_full_[i].y;
      sum_sq += ex * ex + ey * ey;
      ++n;
    }
    return n > 0 ? std::sqrt(sum_sq / n) : 0.0;
  }

  StabilizerOptions opt_;
  cv::Size window_;
  bool has_prev_ = false;
  TrackFrame prev_, curr_, scratch_prev_, scratch_curr_;
  // Buffers reused across frames.
  std::vector<cv::Point2f> tracked_, src_full_, dst_full_, survivors_;
  std::vector<cv::Point2d> inlier_src_, inlier_dst_;
  std::vector<int> kept_;  // index into tracked_ of each src_full_ entry
  int frames_since_detection_ = 0;
  std::vector<uchar> status_;
  std::vector<float> error_;
  cv::Mat inlier_mask_;
};

Status Range(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    return Status::Error(std::string("stabilizer: ") + name + " must be in [" + FormatNumber(lo) +
                         ", " + FormatNumber(hi) + "], got " + FormatNumber(value));
  }
  return Status::Ok();
}

}  // namespace

const char* CornerResponseName(CornerResponse response) {
  return response == CornerResponse::kHarris ? "harris" : "shi_tomasi";
}

const char* HomographyFitName(HomographyFit fit) {
  switch (fit) {
    case HomographyFit::kOpenCv:
      return "opencv";
    case HomographyFit::kDlt:
      return "dlt";
    case HomographyFit::kDltLm:
      return "dlt_lm";
  }
  return "opencv";
}

const char* EgoMotionFailureName(EgoMotionFailure failure) {
  switch (failure) {
    case EgoMotionFailure::kNone:
      return "none";
    case EgoMotionFailure::kNoPreviousFrame:
      return "no_previous_frame";
    case EgoMotionFailure::kBadInput:
      return "bad_input";
    case EgoMotionFailure::kTooFewCorners:
      return "too_few_corners";
    case EgoMotionFailure::kTooFewTracks:
      return "too_few_tracks";
    case EgoMotionFailure::kNoHomography:
      return "no_homography";
    case EgoMotionFailure::kTooFewInliers:
      return "too_few_inliers";
    case EgoMotionFailure::kImplausible:
      return "implausible";
  }
  return "unknown";
}

Status StabilizerOptions::Validate() const {
  const struct {
    const char* name;
    double value, lo, hi;
  } checks[] = {
      {"downscale", static_cast<double>(downscale), 1, 8},
      {"max_corners", static_cast<double>(max_corners), 4, 10000},
      {"quality_level", quality_level, 1e-6, 1},
      {"min_distance_px", min_distance_px, 0, 1000},
      {"corner_block_size", static_cast<double>(corner_block_size), 3, 31},
      {"corner_level", static_cast<double>(corner_level), 0, 8},
      {"lk_window_px", static_cast<double>(lk_window_px), 5, 101},
      {"pyramid_levels", static_cast<double>(pyramid_levels), 0, 8},
      {"lk_max_iterations", static_cast<double>(lk_max_iterations), 1, 1000},
      {"lk_epsilon_px", lk_epsilon_px, 1e-6, 1},
      {"ransac_reproj_threshold_px", ransac_reproj_threshold_px, 1e-3, 100},
      {"min_inliers", static_cast<double>(min_inliers), 4, 10000},
      {"max_area_change", max_area_change, 1, 100},
      {"harris_k", harris_k, 1e-4, 0.25},
      {"redetect_below_tracks", static_cast<double>(redetect_below_tracks), 0, 10000},
      {"redetect_every_frames", static_cast<double>(redetect_every_frames), 1, 100000},
      {"grid_step_px", grid_step_px, 0, 1000},
  };
  for (const auto& c : checks) {
    if (Status s = Range(c.name, c.value, c.lo, c.hi); !s.ok()) return s;
  }
  if (corner_level > pyramid_levels) {
    return Status::Error("stabilizer: corner_level (" + std::to_string(corner_level) +
                         ") must not exceed pyramid_levels (" + std::to_string(pyramid_levels) +
                         ")");
  }
  if (min_inliers > max_corners) {
    return Status::Error("stabilizer: min_inliers (" + std::to_string(min_inliers) +
                         ") must not exceed max_corners (" + std::to_string(max_corners) + ")");
  }
  return Status::Ok();
}

std::unique_ptr<Stabilizer> CreateStabilizer(const StabilizerOptions& options) {
  return std::make_unique<PyrLkStabilizer>(options);
}

}  // namespace uavtb::perception
