#include "run/record_stage.h"

#include <cmath>
#include <limits>

#include "uavtb/core/frames.h"

namespace uavtb::scenarios {
namespace {

using perception::LeaderEstimate;
using perception::TrackState;

double TrackCode(TrackState s) {
  return s == TrackState::kTracked ? 0.0 : (s == TrackState::kCoasting ? 1.0 : 2.0);
}

// The leader's heading frame: the direction of its horizontal velocity (its
// course, which is what a formation keys on and what the follower can
// observe), or its yaw when it is nearly hovering.
double TrueLeaderHeading(const VehicleState& leader) {
  constexpr double kMinCourseSpeed = 1.0;  // m/s
  const Vec2 v = leader.v_world.head<2>();
  return v.norm() >= kMinCourseSpeed ? std::atan2(v.y(), v.x()) : YawOf(leader.q_world_body);
}

}  // namespace

std::vector<std::string> TimeseriesColumns(const Scenario& s) {
  std::vector<std::string> c = {"t"};
  for (const auto& v : s.vehicles) {
    for (const char* k : {"_x", "_y", "_z", "_vx", "_vy", "_vz", "_yaw"}) c.push_back(v.name + k);
  }
  for (const auto& ctl : s.controllers) {
    if (!ctl.formation_type()) {
      for (const char* k : {"_landing_mode", "_spot_x", "_spot_y", "_spot_clearance_m",
                            "_target_clearance_m", "_cmd_vx", "_cmd_vy", "_cmd_vz"}) {
        c.push_back(ctl.vehicle + k);
      }
      continue;
    }
    for (const char* k : {"_true_rel_x",
                          "_true_rel_y",
                          "_true_rel_z",
                          "_est_rel_x",
                          "_est_rel_y",
                          "_est_rel_z",
                          "_est_leader_x",
                          "_est_leader_y",
                          "_est_leader_z",
                          "_track",
                          "_range_true",
                          "_range_est",
                          "_leader_heading_true",
                          "_leader_heading_est",
                          "_formation_err",
                          "_err_x",
                          "_err_y",
                          "_err_z",
                          "_cmd_vx",
                          "_cmd_vy",
                          "_cmd_vz",
                          "_cmd_yaw",
                          "_mode"}) {
      c.push_back(ctl.vehicle + k);
    }
  }
  return c;
}

RecordStage::RecordStage(const Scenario& s, const sim::World& world, Tick period,
                         std::vector<MetricsAccumulator>& metrics, Recorder& recorder)
    : Stage("recorder", "record", period),
      s_(s),
      world_(world),
      metrics_(metrics),
      recorder_(recorder) {
  for (const auto& c : s.controllers) {
    const int leader = c.formation_type() ? world.VehicleIndex(c.leader) : -1;
    followers_.push_back({&c, world.VehicleIndex(c.vehicle), leader});
  }
}

void RecordStage::Connect(Wiring& wiring) {
  for (Follower& f : followers_) {
    if (f.config->formation_type()) {
      f.status = wiring.Reads<FormationStatus>(f.config->vehicle + "/formation");
    } else {
      f.landing = wiring.Reads<LandingStatus>(f.config->vehicle + "/landing");
    }
    f.nav = wiring.Reads<VehicleState>(f.config->vehicle + "/nav");
  }
}

// A landing controller's columns: its mode, the spot it sees and the
// clearances, its command.
void RecordStage::AddLanding(const Follower& fw, Tick now, std::vector<double>& row) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LandingStatus* st = fw.landing->Latest(now);
  if (st == nullptr) {
    row.insert(row.end(), 8, nan);
    return;
  }
  const bool seen = st->has_estimate && st->spot.found;
  const Vec3& v = st->command.v_world;
  row.insert(
      row.end(),
      {static_cast<double>(st->command.mode), seen ? st->spot.spot_world.x() : nan,
       seen ? st->spot.spot_world.y() : nan, seen ? st->spot.clearance_m : nan,
       st->has_estimate && st->spot.target_clearance_m >= 0 ? st->spot.target_clearance_m : nan,
       v.x(), v.y(), v.z()});
}

Status RecordStage::Step(Tick now, StageTimer&) {
  const double t_s = ToSeconds(now);
  std::vector<double> row = {t_s};
  for (int v = 0; v < world_.num_vehicles(); ++v) {
    const VehicleState st = world_.TrueState(v);
    row.insert(row.end(), {st.p_world.x(), st.p_world.y(), st.p_world.z(), st.v_world.x(),
                           st.v_world.y(), st.v_world.z(), YawOf(st.q_world_body)});
  }
  for (size_t k = 0; k < followers_.size(); ++k) {
    const Follower& fw = followers_[k];
    if (!fw.config->formation_type()) {
      AddLanding(fw, now, row);
      continue;
    }
    const VehicleState f = world_.TrueState(fw.vehicle), l = world_.TrueState(fw.leader);
    const Vec3 rel_true = l.p_world - f.p_world;
    // Before the controller's first tick: no estimate, no command.
    const FormationStatus* status = fw.status->Latest(now);
    const FormationStatus none;
    const FormationStatus& st = status ? *status : none;
    // Before the first estimate there is nothing to record: NaN ("nan" in the CSV).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    LeaderEstimate e = st.leader;
    if (!st.has_estimate) {
      e.p_world = Vec3::Constant(nan);
      e.range_m = nan;
      e.heading_rad = nan;
    }
    // The follower's estimate of the leader against its estimate of itself.
    const VehicleState* nav = fw.nav->Latest(now);
    const Vec3 rel_est = e.p_world - (nav ? nav->p_world : f.p_world);
    // The true formation error: where the offset, in the leader's true
    // heading frame, puts the follower, against where it is.
    const Vec3 p_des =
        l.p_world + RotZ(TrueLeaderHeading(l)) * fw.config->formation.offset_leader_frame;
    const Vec3 err = f.p_world - p_des;
    metrics_[k].AddFormation(t_s, err.norm());
    metrics_[k].AddHeading(t_s, YawOf(l.q_world_body), e.heading_rad,
                           st.has_estimate && e.state != TrackState::kLost);
    const control::VelocityCommand& c = st.command;
    row.insert(row.end(), {rel_true.x(),
                           rel_true.y(),
                           rel_true.z(),
                           rel_est.x(),
                           rel_est.y(),
                           rel_est.z(),
                           e.p_world.x(),
                           e.p_world.y(),
                           e.p_world.z(),
                           TrackCode(e.state),
                           rel_true.norm(),
                           e.range_m,
                           TrueLeaderHeading(l),
                           e.heading_rad,
                           err.norm(),
                           err.x(),
                           err.y(),
                           err.z(),
                           c.v_world.x(),
                           c.v_world.y(),
                           c.v_world.z(),
                           c.yaw_rad,
                           static_cast<double>(c.mode)});
  }
  recorder_.Add(std::move(row));
  return Status::Ok();
}

}  // namespace uavtb::scenarios
