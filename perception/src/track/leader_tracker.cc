// Leader tracker: size-and-bearing measurement + constant-velocity Kalman
// filter in the world frame. The filter follows Bar-Shalom, Li and
// Kirubarajan, "Estimation with Applications to Tracking and Navigation"
// (2001): the discrete white-noise acceleration model (sec. 6.3.2), the
// validation gate d^2 = nu' S^-1 nu <= gate_sigma^2 with nearest-neighbour
// association, and the Joseph form of the covariance update (numerically
// robust with the very anisotropic measurement covariance).
#include "uavtb/perception/track/leader_tracker.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "uavtb/core/frames.h"
#include "uavtb/perception/track/camera_pose.h"

namespace uavtb::perception {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// One detection turned into a world-frame position measurement.
struct LeaderTracker::Measurement {
  Vec3 p_world;    // measured leader position
  Mat3 cov_world;  // its covariance
  Vec3 p_cam;      // the same point in the camera frame
  const Detection* detection;
  bool bearing_only;  // cut by the image border or too narrow: width unusable
};

namespace {

// The blob reaches the first or last pixel row/column (box edges are
// continuous: the first column spans [-0.5, 0.5]).
bool TouchesBorder(const cv::Rect2d& box, const render::CameraModel& camera) {
  return box.x < 0.5 || box.y < 0.5 || box.br().x > camera.width() - 1.5 ||
         box.br().y > camera.height() - 1.5;
}

Status Positive(const char* name, double v) {
  if (v > 0 && std::isfinite(v)) return Status::Ok();
  return Status::Error(std::string("leader_tracker: ") + name + " must be > 0, got " +
                       std::to_string(v));
}

}  // namespace

LeaderTracker::LeaderTracker(const LeaderTrackerOptions& options) : opt_(options) {}

void LeaderTracker::Reset() { *this = LeaderTracker(opt_); }

std::optional<Vec3> LeaderTracker::PredictedPosition(Tick stamp) const {
  if (!initialised_) return std::nullopt;
  return Vec3(x_.head<3>() + ToSeconds(stamp - last_stamp_) * x_.tail<3>());
}

double LeaderTracker::SpanM(double los_azimuth_rad) const {
  if (!opt_.quad_x_aspect || !heading_valid_) return opt_.leader_span_m;
  // Rotor axes at body angles 45° + k·90°, radius a. Seen along a horizontal
  // line of sight at aspect alpha their lateral offsets are a·sin(45° + k·90°
  // - alpha); the silhouette spans the extreme offsets plus one rotor radius
  // on each side. a follows from the span seen from behind (alpha = 0).
  const double r = opt_.leader_rotor_radius_m;
  const double a = (opt_.leader_span_m - 2.0 * r) / (2.0 * std::sin(kPi / 4));
  const double b = kPi / 4 - (heading_ - los_azimuth_rad);
  return 2.0 * a * std::max(std::abs(std::sin(b)), std::abs(std::cos(b))) + 2.0 * r;
}

void LeaderTracker::Predict(Tick stamp) {
  const double dt = ToSeconds(stamp - last_stamp_);
  if (dt <= 0) return;
  Mat6 F = Mat6::Identity();
  F.block<3, 3>(0, 3) = dt * Mat3::Identity();
  // Discrete white-noise acceleration: Q = G G^T sigma_a^2, G = [dt^2/2; dt].
  const double q = opt_.accel_sigma * opt_.accel_sigma;
  Mat6 Q = Mat6::Zero();
  Q.block<3, 3>(0, 0) = 0.25 * dt * dt * dt * dt * q * Mat3::Identity();
  Q.block<3, 3>(0, 3) = 0.5 * dt * dt * dt * q * Mat3::Identity();
  Q.block<3, 3>(3, 0) = Q.block<3, 3>(0, 3);
  Q.block<3, 3>(3, 3) = dt * dt * q * Mat3::Identity();
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

LeaderEstimate LeaderTracker::Update(const Detections& detections,
                                     const render::CameraModel& camera, const VehicleState& ego,
                                     Tick stamp) {
  if (initialised_) Predict(stamp);
  last_stamp_ = stamp;
  const CameraPose pose = CameraPoseOf(camera, ego);
  // Depth of the prediction, used for detections whose width is cut by the
  // image border (bearing-only updates).
  std::optional<double> predicted_depth;
  if (initialised_) {
    const double z = (pose.R_world_cam.transpose() * (x_.head<3>() - pose.p_world_cam)).z();
    if (z > 0) predicted_depth = z;
  }

  auto measure = [&](const Detection& d) -> std::optional<Measurement> {
    const Vec2 uv(d.box.x + 0.5 * d.box.width, d.box.y + 0.5 * d.box.height);
    const Vec3 ray_cam = camera.Ray(uv);
    if (ray_cam.z() <= 0) return std::nullopt;
    const Vec3 ray_world = pose.R_world_cam * ray_cam;
    const double width_px = d.box.width + opt_.width_correction_px;
    const bool bearing_only = TouchesBorder(d.box, camera) || width_px < opt_.min_width_px;
    double depth_m = 0, depth_sigma_m = 0;
    if (bearing_only) {
      if (!predicted_depth) return std::nullopt;
      depth_m = *predicted_depth;
      depth_sigma_m = depth_m;  // range carries no information
    } else {
      depth_m = camera.fx() * SpanM(std::atan2(ray_world.y(), ray_world.x())) / width_px;
      depth_sigma_m = depth_m * opt_.size_sigma_px / width_px;  // sigma_r = r sigma_w / w
    }
    Measurement m;
    m.p_cam = ray_cam * (depth_m / ray_cam.z());
    // Covariance of p_cam = z (x_n, y_n, 1): first-order propagation of the
    // pixel noise (d p / d u = z / fx along x, d p / d v = z / fy along y)
    // and of the depth noise (d p / d z = p / z).
    const double su = opt_.bearing_sigma_px * depth_m / camera.fx();
    const double sv = opt_.bearing_sigma_px * depth_m / camera.fy();
    const Vec3 dp_dz = m.p_cam / depth_m;
    Mat3 cov_cam = depth_sigma_m * depth_sigma_m * dp_dz * dp_dz.transpose();
    cov_cam(0, 0) += su * su;
    cov_cam(1, 1) += sv * sv;
    m.p_world = pose.p_world_cam + pose.R_world_cam * m.p_cam;
    m.cov_world = pose.R_world_cam * cov_cam * pose.R_world_cam.transpose();
    m.detection = &d;
    m.bearing_only = bearing_only;
    return m;
  };

  std::optional<Measurement> used;
  if (initialised_) {
    // Nearest neighbour inside the chi-square gate d^2 <= gate_sigma^2.
    double best_d2 = opt_.gate_sigma * opt_.gate_sigma;
    for (const Detection& d : detections) {
      std::optional<Measurement> m = measure(d);
      if (!m) continue;
      const Mat3 S = P_.block<3, 3>(0, 0) + m->cov_world;
      const Vec3 innovation = m->p_world - x_.head<3>();
      const double d2 = innovation.dot(S.ldlt().solve(innovation));
      if (d2 <= best_d2) {
        best_d2 = d2;
        used = m;
      }
    }
    if (used) {
      Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
      H.block<3, 3>(0, 0) = Mat3::Identity();
      const Mat3 S = H * P_ * H.transpose() + used->cov_world;
      const Eigen::Matrix<double, 6, 3> K = P_ * H.transpose() * S.inverse();
      x_ += K * (used->p_world - H * x_);
      const Mat6 I_KH = Mat6::Identity() - K * H;
      P_ = I_KH * P_ * I_KH.transpose() + K * used->cov_world * K.transpose();
    }
  } else {
    // A new track starts from the largest detection with a usable width.
    for (const Detection& d : detections) {
      if (used && d.area_px <= used->detection->area_px) continue;
      std::optional<Measurement> m = measure(d);
      if (m && !m->bearing_only) used = m;
    }
    if (used) {
      // Velocity prior: the follower's own velocity (zero relative velocity),
      // right for a follower in formation and zero for one that hovers.
      x_.head<3>() = used->p_world;
      x_.tail<3>() = ego.v_world;
      P_.setZero();
      P_.block<3, 3>(0, 0) = used->cov_world;
      P_.block<3, 3>(3, 3) = opt_.init_speed_sigma * opt_.init_speed_sigma * Mat3::Identity();
      initialised_ = true;
    }
  }
  if (used) {
    last_measurement_ = stamp;
    p_cam_last_ = used->p_cam;
  }

  LeaderEstimate est;
  est.stamp = stamp;
  est.available = stamp;
  est.has_measurement = used.has_value();
  if (used) {
    est.state = TrackState::kTracked;
    est.detection = *used->detection;
  } else if (initialised_ && stamp - last_measurement_ <= FromSeconds(opt_.coast_s)) {
    est.state = TrackState::kCoasting;
  } else {
    est.state = TrackState::kLost;
    initialised_ = false;
    heading_valid_ = false;
  }
  if (est.state != TrackState::kLost) {
    // Heading from the velocity only once the velocity is known well enough
    // for its direction to mean something: a fresh track (velocity prior of
    // several m/s spread) of a leader pulling away would otherwise read its
    // heading from noise, as likely backwards as forwards.
    const double speed_xy = x_.segment<2>(3).norm();
    const double speed_sigma = std::sqrt(0.5 * (P_(3, 3) + P_(4, 4)));
    if (speed_xy >= opt_.min_heading_speed && speed_xy >= 3.0 * speed_sigma) {
      heading_ = std::atan2(x_(4), x_(3));
      heading_valid_ = true;
    }
  }
  est.p_world = x_.head<3>();
  est.v_world = x_.tail<3>();
  est.heading_rad = heading_;
  est.p_cam = p_cam_last_;
  est.range_m = (est.p_world - pose.p_world_cam).norm();
  est.covariance = P_;
  return est;
}

Status LeaderTrackerOptions::Validate() const {
  for (const auto& [name, value] : {std::pair{"leader_span_m", leader_span_m},
                                    {"bearing_sigma_px", bearing_sigma_px},
                                    {"size_sigma_px", size_sigma_px},
                                    {"accel_sigma", accel_sigma},
                                    {"init_speed_sigma", init_speed_sigma},
                                    {"gate_sigma", gate_sigma}}) {
    if (Status s = Positive(name, value); !s.ok()) return s;
  }
  if (!(coast_s >= 0)) {
    return Status::Error("leader_tracker: coast_s must be >= 0, got " + std::to_string(coast_s));
  }
  if (!(min_heading_speed >= 0)) {
    return Status::Error("leader_tracker: min_heading_speed must be >= 0, got " +
                         std::to_string(min_heading_speed));
  }
  if (!(min_width_px >= 0.5)) {
    return Status::Error("leader_tracker: min_width_px must be >= 0.5, got " +
                         std::to_string(min_width_px));
  }
  if (!(std::abs(width_correction_px) <= 2.0)) {
    return Status::Error("leader_tracker: width_correction_px must be within [-2, 2] px, got " +
                         std::to_string(width_correction_px));
  }
  if (quad_x_aspect && !(leader_rotor_radius_m >= 0 && 2 * leader_rotor_radius_m < leader_span_m)) {
    return Status::Error(
        "leader_tracker: with quad_x_aspect, need 0 <= 2 * leader_rotor_radius_m < leader_span_m, "
        "got leader_rotor_radius_m=" +
        std::to_string(leader_rotor_radius_m) + ", leader_span_m=" + std::to_string(leader_span_m));
  }
  return Status::Ok();
}

}  // namespace uavtb::perception
