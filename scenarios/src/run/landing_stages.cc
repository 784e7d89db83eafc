#include "run/landing_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "run/camera_stages.h"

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
      s_(s),
      world_(world),
      c_(c),
      vehicle_(world.VehicleIndex(c.vehicle)),
      metrics_(metrics) {}

void LandingObserverStage::Connect(Wiring& wiring) {
  status_ = wiring.Reads<LandingStatus>(c_.vehicle + "/landing");
}

// Horizontal distance from p to the nearest actor's footprint: a box's
// half-extents (axis-aligned, as placed), a sphere's, cylinder's or
// capsule's radius; an airframe's half span.
double LandingObserverStage::TrueClearance(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const sim::ObjectInfo& o : world_.objects()) {
    if (o.kind != "actor") continue;
    const auto a = std::find_if(s_.actors.begin(), s_.actors.end(),
                                [&](const sim::ActorSpec& ac) { return ac.name == o.name; });
    if (a == s_.actors.end()) continue;
    const Vec3 at = world_.ObjectPosition(o.label_id);
    double d;
    if (a->airframe) {
      d = std::hypot(p.x() - at.x(), p.y() - at.y()) - 0.5 * a->airframe->size_m;
    } else if (a->shape == "box") {
      const double dx = std::max(0.0, std::abs(p.x() - at.x()) - a->size.x());
      const double dy = std::max(0.0, std::abs(p.y() - at.y()) - a->size.y());
      d = std::hypot(dx, dy);
    } else {
      d = std::hypot(p.x() - at.x(), p.y() - at.y()) - a->size.x();
    }
    best = std::min(best, std::max(0.0, d));
  }
  return best;
}

Status LandingObserverStage::Step(Tick now, StageTimer&) {
  const LandingStatus* st = status_->Latest(now);
  if (st == nullptr || st->stamp != now) return Status::Ok();
  const double t = ToSeconds(now);
  metrics_.aborts = st->aborts;
  if (std::isnan(metrics_.decision_s) && st->command.has_target) metrics_.decision_s = t;
  // The touchdown is the vehicle on the ground in truth (the controller's
  // own call rests on its navigation height): the first tick it is within
  // kGroundContactM of the ground and no longer sinking.
  const VehicleState truth = world_.TrueState(vehicle_);
  const double height = truth.p_world.z() - c_.landing.ground_height_m;
  if (std::isnan(metrics_.touchdown_s) && height <= kGroundContactM &&
      std::abs(truth.v_world.z()) < 0.2) {
    metrics_.touchdown_s = t;
    metrics_.touchdown_clearance_m = TrueClearance(truth.p_world);
    metrics_.forced = st->forced || st->command.mode == control::LandingMode::kForced;
  }
  return Status::Ok();
}

}  // namespace uavtb::scenarios
