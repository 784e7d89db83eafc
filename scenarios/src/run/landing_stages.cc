#include "run/landing_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "run/camera_stages.h"
#include "uavtb/core/frames.h"
#include "uavtb/sim/layout.h"

namespace uavtb::scenarios {

LandingPipelineStage::LandingPipelineStage(CameraStats& stats,
                                           const perception::LandingSpotOptions& options)
    : Stage("perception " + stats.full_name, "perception", stats.period),
      stats_(stats),
      finder_(options) {}

void LandingPipelineStage::Connect(Wiring& wiring) {
  const std::string& cam = stats_.full_name;
  frame_ = wiring.Reads<render::Frame>(cam + "/frame");
  nav_ = wiring.Reads<VehicleState>(VehicleOf(cam) + "/nav");
  prior_ = wiring.ReadsOptional<perception::TargetPrior>(cam + "/prior");
  spot_ = wiring.Writes<perception::LandingSpotEstimate>(cam + "/landing_spot");
}

Status LandingPipelineStage::Step(Tick now, StageTimer& timer) {
  const render::Frame* frame = frame_->Latest(now);
  const VehicleState* nav = nav_->Latest(now);
  if (frame == nullptr || nav == nullptr) {
    return Status::Internal(name() + ": no frame or navigation");
  }
  std::optional<Vec3> committed;
  if (const perception::TargetPrior* prior = prior_->Latest(now)) committed = prior->p_world;
  perception::LandingSpotEstimate e;
  {
    StageTimer::Scope scope(timer, "perception");
    e = perception::ToMessage(finder_.Process(*frame, *nav, committed), frame->valid);
  }
  e.stamp = now;
  e.available = std::max(now + frame->delay + stats_.fixed_latency, last_available_);
  last_available_ = e.available;
  if (e.found) ++stats_.frames_with_detection;
  spot_->Publish(now, e.available, e);
  return Status::Ok();
}

LandingControlStage::LandingControlStage(const ControllerConfig& c, Tick period)
    : Stage("landing " + c.vehicle, "control", period), c_(c) {}

void LandingControlStage::Connect(Wiring& wiring) {
  const std::string cam = c_.vehicle + "/" + c_.camera;
  nav_ = wiring.Reads<VehicleState>(c_.vehicle + "/nav");
  spot_ = wiring.Reads<perception::LandingSpotEstimate>(cam + "/landing_spot");
  setpoint_ = wiring.Writes<control::VelocityCommand>(c_.vehicle + "/setpoint");
  prior_ = wiring.Writes<perception::TargetPrior>(cam + "/prior");
  status_ = wiring.Writes<LandingStatus>(c_.vehicle + "/landing");
}

Status LandingControlStage::Step(Tick now, StageTimer&) {
  const VehicleState* nav = nav_->Latest(now);
  if (nav == nullptr) return Status::Internal(name() + ": no navigation estimate");
  control::LandingInput in;
  in.now = now;
  in.ego = *nav;
  const perception::LandingSpotEstimate* spot = spot_->Latest(now);
  if (spot != nullptr) in.spot = *spot;
  const control::LandingMode before = state_.mode;
  const control::LandingCommand cmd = control::ComputeLanding(c_.landing, in, state_);
  if (cmd.mode == control::LandingMode::kRelocate && before != control::LandingMode::kRelocate) {
    ++aborts_;
  }
  control::VelocityCommand v;
  v.stamp = now;
  v.v_world = cmd.v_world;
  v.yaw_rad = cmd.yaw_rad;
  setpoint_->Publish(now, v);
  if (cmd.has_target) prior_->Publish(now, perception::TargetPrior{now, cmd.target_world});
  status_->Publish(now, LandingStatus{now, in.spot, spot != nullptr, cmd, aborts_, state_.forced});
  return Status::Ok();
}

LandingObserverStage::LandingObserverStage(const Scenario& s, const sim::World& world,
                                           const ControllerConfig& c, Tick period,
                                           LandingMetrics& metrics)
    : Stage("landing metrics " + c.vehicle, "", period),
      world_(world),
      c_(c),
      vehicle_(world.VehicleIndex(c.vehicle)),
      metrics_(metrics) {
  for (const CameraConfig& cam : s.cameras) {
    if (cam.vehicle != c.vehicle || cam.mount.name != c.camera) continue;
    focal_px_ = 0.5 * cam.mount.height / std::tan(0.5 * DegToRad(cam.mount.fovy_deg));
    const double alpha = cam.perception ? cam.perception->landing_spot.background.alpha : 0.1;
    const double seconds = (1.0 / alpha) / cam.rate_hz;
    parallax_frames_ = std::max(1, static_cast<int>(std::lround(seconds / ToSeconds(period))));
  }
}

void LandingObserverStage::Connect(Wiring& wiring) {
  status_ = wiring.Reads<LandingStatus>(c_.vehicle + "/landing");
}

template <typename Counts>
double LandingObserverStage::NearestFootprint(const Vec2& p, Counts counts) const {
  double best = std::numeric_limits<double>::infinity();
  const std::vector<sim::ActorSpec>& actors = world_.actors();
  size_t a = 0;
  for (const sim::ObjectInfo& o : world_.objects()) {
    if (o.kind != "actor") continue;
    const sim::ActorSpec& actor = actors[a++];
    if (!counts(actor.category)) continue;
    const Vec3 at = world_.ObjectPosition(o.label_id);
    const double yaw = YawOf(world_.ObjectOrientation(o.label_id));
    best = std::min(best, sim::FootprintDistance(actor, at, yaw, p));
  }
  return best;
}

void LandingObserverStage::WatchParallax(const LandingStatus& st, const VehicleState& truth,
                                         double height) {
  if (st.command.mode != control::LandingMode::kHoverEval || focal_px_ <= 0) return;
  hover_track_.push_back(truth.p_world.head<2>());
  if (static_cast<int>(hover_track_.size()) <= parallax_frames_) return;
  const double moved =
      (hover_track_.back() - hover_track_[hover_track_.size() - 1 - parallax_frames_]).norm();
  const double h = std::max(height, kParallaxStructureM + 1.0);
  metrics_.hover_parallax_samples_px.push_back(focal_px_ * moved *
                                               (1.0 / (h - kParallaxStructureM) - 1.0 / h));
}

Status LandingObserverStage::Step(Tick now, StageTimer&) {
  const LandingStatus* st = status_->Latest(now);
  if (st == nullptr || st->stamp != now) return Status::Ok();
  const double t = ToSeconds(now);
  metrics_.aborts = st->aborts;
  if (std::isnan(metrics_.decision_s) && st->command.has_target) metrics_.decision_s = t;
  const VehicleState truth = world_.TrueState(vehicle_);
  const double height = truth.p_world.z() - c_.landing.ground_height_m;
  const Vec2 p = truth.p_world.head<2>();
  WatchParallax(*st, truth, height);
  if (height < kPersonWatchM && std::isnan(metrics_.touchdown_s)) {
    const double person = NearestFootprint(p, [](const std::string& c) { return c == "person"; });
    if (std::isfinite(person)) {
      metrics_.closest_person_m = std::isnan(metrics_.closest_person_m)
                                      ? person
                                      : std::min(metrics_.closest_person_m, person);
    }
  }
  // The touchdown is the vehicle on the ground in truth (the controller's
  // own call rests on its navigation height): the first tick it is within
  // kGroundContactM of the ground and no longer sinking.
  if (std::isnan(metrics_.touchdown_s) && height <= kGroundContactM &&
      std::abs(truth.v_world.z()) < 0.2) {
    metrics_.touchdown_s = t;
    metrics_.touchdown_clearance_m =
        NearestFootprint(p, [](const std::string& c) { return c != "ground"; });
    metrics_.forced = st->forced || st->command.mode == control::LandingMode::kForced;
  }
  return Status::Ok();
}

}  // namespace uavtb::scenarios
