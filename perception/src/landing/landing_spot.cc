// The landing-spot pipeline composed from its stages (landing/landing_spot.h).
#include "uavtb/perception/landing/landing_spot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "uavtb/perception/track/camera_pose.h"

namespace uavtb::perception {
namespace {

class Laps {
 public:
  explicit Laps(std::array<double, kLandingStageCount>& ms) : ms_(ms), t_(Clock::now()) {
    ms_.fill(0);
  }
  void Lap(LandingStage stage) {
    const auto now = Clock::now();
    ms_[static_cast<int>(stage)] += std::chrono::duration<double, std::milli>(now - t_).count();
    t_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::array<double, kLandingStageCount>& ms_;
  Clock::time_point t_;
};

// The camera ray through pixel uv meeting the plane z = ground (world).
std::optional<Vec3> GroundPoint(const render::CameraModel& camera, const VehicleState& nav,
                                const cv::Point2d& uv, double ground_z) {
  const CameraPose pose = CameraPoseOf(camera, nav);
  const Vec3 ray_world = pose.R_world_cam * camera.Unproject(Vec2(uv.x, uv.y), 1.0);
  if (!(ray_world.z() < -1e-9)) return std::nullopt;  // level or upward: never meets it
  const double t = (ground_z - pose.p_world_cam.z()) / ray_world.z();
  if (!(t > 0)) return std::nullopt;
  return pose.p_world_cam + t * ray_world;
}

// Where straight down from the camera meets the image, if it does.
std::optional<cv::Point2d> Nadir(const render::CameraModel& camera, const VehicleState& nav) {
  const CameraPose pose = CameraPoseOf(camera, nav);
  const Vec3 down_cam = pose.R_world_cam.transpose() * Vec3(0, 0, -1);
  if (!(down_cam.z() > 1e-6)) return std::nullopt;
  const std::optional<Vec2> uv = camera.Project(down_cam);
  if (!uv || uv->x() < 0 || uv->y() < 0 || uv->x() > camera.width() - 1 ||
      uv->y() > camera.height() - 1) {
    return std::nullopt;
  }
  return cv::Point2d(uv->x(), uv->y());
}

}  // namespace

// The distance from the target's re-projection to the nearest obstacle of
// this frame's mask, in frame pixels (the view's border does not count: a
// low camera sees little ground, not an obstacle); -1 outside the view, and
// the frame's diagonal when nothing in view is an obstacle.
double LandingSpotFinder::TargetClearancePx(const render::CameraModel& camera,
                                            const VehicleState& nav, const cv::Mat& mask,
                                            const Vec3& target) const {
  const Vec3 p_cam = CameraPoseOf(camera, nav).ToCamera(target);
  if (!(p_cam.z() > 0)) return -1;
  const std::optional<Vec2> uv = camera.Project(p_cam);
  if (!uv) return -1;
  const int s = opt_.cut.scale;
  const int x = static_cast<int>(std::floor((uv->x() + 0.5) / s));
  const int y = static_cast<int>(std::floor((uv->y() + 0.5) / s));
  if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) return -1;
  std::vector<cv::Point> obstacles;
  cv::findNonZero(mask, obstacles);
  double best2 = std::numeric_limits<double>::infinity();
  for (const cv::Point& o : obstacles) {
    best2 = std::min(best2, static_cast<double>((o.x - x) * (o.x - x) + (o.y - y) * (o.y - y)));
  }
  if (obstacles.empty()) return std::hypot(camera.width(), camera.height());
  return s * std::sqrt(best2);
}

StabilizerOptions LandingStabilizerOptions() {
  StabilizerOptions o;
  o.corner_response = CornerResponse::kHarris;
  o.harris_k = 0.04;
  o.max_corners = 150;
  o.min_distance_px = 40;
  o.quality_level = 1e-6;
  o.keep_tracks = true;
  o.redetect_below_tracks = 100;
  o.redetect_every_frames = 20;
  o.fit = HomographyFit::kDlt;
  return o;
}

const char* LandingStageName(LandingStage stage) {
  switch (stage) {
    case LandingStage::kGrey:
      return "grey";
    case LandingStage::kNuc:
      return "nuc";
    case LandingStage::kStabilize:
      return "stabilize";
    case LandingStage::kBackground:
      return "background";
    case LandingStage::kEvidence:
      return "evidence";
    case LandingStage::kCut:
      return "cut";
    case LandingStage::kSelect:
      return "select";
  }
  return "unknown";
}

Status LandingSpotOptions::Validate() const {
  if (Status s = stabilizer.Validate(); !s.ok()) return s;
  if (Status s = nuc_options.Validate(); !s.ok()) return s;
  if (Status s = background.Validate(); !s.ok()) return s;
  if (Status s = evidence.Validate(); !s.ok()) return s;
  if (Status s = cut.Validate(); !s.ok()) return s;
  if (Status s = selection.Validate(); !s.ok()) return s;
  if (!(required_radius_m > 0) || !std::isfinite(required_radius_m)) {
    return Status::Error("landing_spot: required_radius_m must be > 0, got " +
                         FormatNumber(required_radius_m));
  }
  if (warmup_frames < 0 || warmup_frames > 10000) {
    return Status::Error("landing_spot: warmup_frames must be in [0, 10000], got " +
                         std::to_string(warmup_frames));
  }
  if (!std::isfinite(ground_height_m)) {
    return Status::Error("landing_spot: ground_height_m must be finite");
  }
  return Status::Ok();
}

LandingSpotFinder::LandingSpotFinder(const LandingSpotOptions& options)
    : opt_(options),
      stabilizer_(CreateStabilizer(options.stabilizer)),
      nuc_(options.nuc_options),
      background_(options.background),
      selector_(options.selection) {}

void LandingSpotFinder::Reset() {
  stabilizer_->Reset();
  nuc_.Reset();
  background_.Reset();
  selector_.Reset();
  registered_run_ = 0;
}

LandingSpotEstimate ToMessage(const LandingSpot& spot, bool frame_valid) {
  LandingSpotEstimate e;
  e.stamp = spot.stamp;
  e.valid = frame_valid;
  e.found = spot.found && spot.ground_world.has_value();
  e.accepted = e.found && spot.accepted;
  if (spot.ground_world) e.spot_world = *spot.ground_world;
  e.clearance_m = spot.clearance_m;
  e.spot_px = Vec2(spot.spot_px.x, spot.spot_px.y);
  e.clearance_px = spot.clearance_px;
  e.target_clearance_m = spot.target_clearance_m;
  if (!spot.obstacle_mask.empty()) e.obstacle_mask = spot.obstacle_mask.clone();
  return e;
}

LandingSpot LandingSpotFinder::Process(const render::Frame& frame, const VehicleState& nav,
                                       const std::optional<Vec3>& expected) {
  Laps laps(stage_ms_);
  LandingSpot out;
  out.stamp = frame.stamp;
  const cv::Mat& image = frame.image;
  if (!frame.valid || (image.type() != CV_8UC3 && image.type() != CV_8UC1)) return out;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  } else {
    grey_ = image;
  }
  laps.Lap(LandingStage::kGrey);
  // Thermal: the frame less the offsets learnt so far is what everything
  // after sees; the stabiliser takes it in 8 bits.
  const cv::Mat* frame_in = &grey_;
  if (opt_.nuc) {
    corrected_ = nuc_.Correct(grey_);
    corrected_.convertTo(corrected8_, CV_8U);
    frame_in = &corrected8_;
  }
  laps.Lap(LandingStage::kNuc);
  out.motion = stabilizer_->Update(*frame_in);
  const bool registered = out.motion.valid;
  laps.Lap(LandingStage::kStabilize);
  if (opt_.nuc) {
    nuc_.Update(corrected_, registered ? &out.motion.H_curr_prev : nullptr);
    laps.Lap(LandingStage::kNuc);
  }
  // Without a registration the warped history means nothing: start over.
  registered_run_ = registered ? registered_run_ + 1 : 0;
  if (!registered) {
    background_.Reset();
    selector_.Reset();
  }
  background_.Apply(opt_.nuc ? corrected_ : grey_, registered ? &out.motion.H_curr_prev : nullptr);
  laps.Lap(LandingStage::kBackground);
  const cv::Mat evidence =
      ObstacleEvidence(background_.difference(), background_.variance(), opt_.evidence);
  laps.Lap(LandingStage::kEvidence);
  out.obstacle_mask = SegmentObstacles(evidence, opt_.cut);
  laps.Lap(LandingStage::kCut);

  const render::CameraModel& camera = frame.camera_model;
  std::optional<cv::Point2d> centre;
  if (opt_.centre_at_nadir) centre = Nadir(camera, nav);
  const SpotChoice choice = selector_.Update(
      out.obstacle_mask, opt_.cut.scale, registered ? &out.motion.H_curr_prev : nullptr, centre);
  out.mean_distance = selector_.mean_distance();
  out.found = choice.found && registered_run_ >= opt_.warmup_frames;
  out.spot_px = choice.spot_px;
  out.clearance_px = choice.clearance_px;
  const double height = nav.p_world.z() - opt_.ground_height_m;
  if (out.found && height > 0 && camera.fx() > 0) {
    out.clearance_m = choice.clearance_px * height / camera.fx();
    out.accepted = out.clearance_m >= opt_.required_radius_m;
    out.ground_world = GroundPoint(camera, nav, choice.spot_px, opt_.ground_height_m);
  }
  if (expected && height > 0 && camera.fx() > 0) {
    out.target_clearance_m =
        TargetClearancePx(camera, nav, out.obstacle_mask, *expected) * height / camera.fx();
  }
  laps.Lap(LandingStage::kSelect);
  return out;
}

}  // namespace uavtb::perception
