// Scenario loader, part of Parser (loader_parser.h): Controllers, events, expectations and the
// output block.
#include <algorithm>
#include <string>

#include "loader_airframe.h"
#include "loader_parser.h"
#include "loader_perception.h"
#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios::loader_internal {

void Parser::ParseController(const Value& item) {
  const std::optional<Map> m =
      Map::Open(item,
                {"type", "vehicle", "camera", "leader", "source", "radio", "gimbal", "rate_hz",
                 "offset", "gains", "limits", "lost", "landing"},
                {"vehicle"});
  if (!m) return;
  ControllerConfig c;
  c.line = item.line();
  m->ReadChoice("type", c.type, {"formation", "landing"}, "controller type");
  const Value vehicle = *m->Get("vehicle");
  c.vehicle = ReadVehicleRef(vehicle);
  if (doc_.failed()) return;
  if (const ControllerConfig* other = FindController(c.vehicle)) {
    vehicle.Fail("vehicle '" + c.vehicle + "' already has a controller (at " +
                 LineRef(other->line) + ")");
    return;
  }
  if (const VehicleConfig* v = FindVehicle(c.vehicle); !v->path.empty()) {
    vehicle.Fail("vehicle '" + c.vehicle + "' flies a path (vehicle at " + LineRef(v->line) +
                 "); a vehicle with a controller must not also have one");
    return;
  }
  if (!c.formation_type()) {
    ParseLandingController(*m, item, c);
    return;
  }
  if (m->Has("landing") && !doc_.failed()) {
    m->Get("landing")->Fail("key 'landing' is not used by controller type formation");
    return;
  }
  ReadLeaderLink(*m, c);
  if (!ParseControllerLeader(*m, c)) return;
  ReadRate(*m, "rate_hz", c.rate_hz);
  m->Read("offset", c.formation.offset_leader_frame);
  ReadFields(*m, "gains", kGainFields, c.formation);
  ReadFields(*m, "limits", kLimitFields, c.formation);
  ReadFields(*m, "lost", kLostFields, c.formation);
  if (const Status st = c.formation.Validate(); !doc_.failed() && !st.ok()) {
    item.Fail(st.message());
  }
  s_.controllers.push_back(std::move(c));
}

// A landing controller: its camera (required, with pipeline landing_spot),
// its rate and its `landing` options; the formation keys are not its.
void Parser::ParseLandingController(const Map& m, const Value& item, ControllerConfig& c) {
  for (const char* key :
       {"leader", "source", "radio", "gimbal", "offset", "gains", "limits", "lost"}) {
    if (m.Has(key) && !doc_.failed()) {
      m.Get(key)->Fail("key '" + std::string(key) + "' is not used by controller type landing");
      return;
    }
  }
  const std::optional<Value> camera = m.Get("camera");
  if (!camera) {
    doc_.Fail(m.self().line(), m.self().path() + ".camera", "required key is missing");
    return;
  }
  c.camera = camera->AsString().value_or("");
  const CameraConfig* cam = FindCamera(c.vehicle, c.camera);
  if (!doc_.failed() && !cam) {
    camera->Fail("camera '" + c.camera + "' is not defined on vehicle '" + c.vehicle + "'" +
                 SuggestionSuffix(c.camera, Views(CameraNamesOn(c.vehicle))));
    return;
  }
  if (!doc_.failed() && (!cam->perception || cam->perception->pipeline != "landing_spot")) {
    camera->Fail("camera '" + c.vehicle + "/" + c.camera +
                 "' has no perception block with pipeline landing_spot");
    return;
  }
  ReadRate(m, "rate_hz", c.rate_hz);
  if (const std::optional<Value> block = m.Get("landing")) {
    Keys keys = {"policy"};
    for (const auto& f : kLandingFields) keys.push_back(f.key);
    if (const std::optional<Map> l = Map::Open(*block, keys)) {
      yaml_reader::ReadFieldValues(
          *l, std::span<const Field<control::LandingOptions>>(kLandingFields), c.landing);
      std::string policy = control::LandingPolicyName(c.landing.policy);
      l->ReadChoice("policy", policy, {"spot_selection", "straight_down"}, "landing policy");
      c.landing.policy = policy == "straight_down" ? control::LandingPolicy::kStraightDown
                                                   : control::LandingPolicy::kSpotSelection;
    }
  }
  if (doc_.failed()) return;
  const Value at = m.Get("landing").value_or(item);  // where a problem is reported
  if (const Status st = c.landing.Validate(); !st.ok()) {
    at.Fail(st.message());
    return;
  }
  if (c.landing.abort_radius_m >= cam->perception->landing_spot.required_radius_m) {
    at.Fail("landing.abort_radius_m (" + FormatNumber(c.landing.abort_radius_m) +
            ") must be less than the pipeline's required_radius_m (" +
            FormatNumber(cam->perception->landing_spot.required_radius_m) + ")");
    return;
  }
  s_.controllers.push_back(std::move(c));
}

// The camera (required unless the controller follows the radio alone)
// and the leader it follows (the camera's target; required without one).
bool Parser::ParseControllerLeader(const Map& m, ControllerConfig& c) {
  const bool radio_only = c.source == control::LeaderSource::kRadio;
  if (const std::optional<Value> camera = m.Get("camera")) {
    c.camera = camera->AsString().value_or("");
    const CameraConfig* cam = FindCamera(c.vehicle, c.camera);
    if (!doc_.failed() && !cam) {
      camera->Fail("camera '" + c.camera + "' is not defined on vehicle '" + c.vehicle + "'" +
                   SuggestionSuffix(c.camera, Views(CameraNamesOn(c.vehicle))));
      return false;
    }
    if (!doc_.failed() && !cam->perception && !radio_only) {
      camera->Fail("camera '" + c.vehicle + "/" + c.camera + "' has no perception block");
      return false;
    }
    if (!doc_.failed() && cam->perception) c.leader = cam->perception->target;
  } else if (!radio_only || c.gimbal) {
    doc_.Fail(m.self().line(), m.self().path() + ".camera", "required key is missing");
    return false;
  }
  if (const std::optional<Value> leader = m.Get("leader")) {
    const std::string name = ReadVehicleRef(*leader);
    if (!doc_.failed() && !c.leader.empty() && name != c.leader) {
      leader->Fail("leader '" + name + "' is not the camera's target ('" + c.leader + "')");
    }
    c.leader = name;
  } else if (c.leader.empty() && !doc_.failed()) {
    doc_.Fail(m.self().line(), m.self().path() + ".leader", "required key is missing");
  }
  if (!doc_.failed() && c.leader == c.vehicle) {
    m.Get("leader")->Fail("leader must be a vehicle other than the controller's own");
  }
  return !doc_.failed();
}

void Parser::ParseEvent(const Value& item) {
  const Keys types = {"path_change", "camera_blackout", "leader_loss", "radio_loss"};
  const std::optional<Value> type_value = item.Peek("type");
  if (!type_value) {
    // Reports "not a mapping" or the missing key.
    Map::Open(item, {"type"}, {"type"});
    return;
  }
  const std::string type = type_value->AsString().value_or("");
  EventConfig e;
  e.line = item.line();
  if (type == "path_change") {
    e.type = EventConfig::Type::kPathChange;
    const std::optional<Map> m =
        Map::Open(item, {"type", "at", "vehicle", "path"}, {"at", "vehicle", "path"});
    if (!m) return;
    m->Read("at", e.at_s, Range{0, s_.duration_s, false, true});
    const Value vehicle = *m->Get("vehicle");
    e.vehicle = ReadVehicleRef(vehicle);
    if (!doc_.failed() && FindController(e.vehicle)) {
      vehicle.Fail("vehicle '" + e.vehicle +
                   "' is flown by a controller; path_change needs a vehicle that flies a path");
    }
    e.path = ParsePath(*m->Get("path"));
    if (!doc_.failed() && e.path.empty()) m->Get("path")->Fail("path must not be empty");
  } else if (type == "camera_blackout" || type == "leader_loss") {
    const bool blackout = type == "camera_blackout";
    e.type = blackout ? EventConfig::Type::kCameraBlackout : EventConfig::Type::kLeaderLoss;
    const std::string_view target = blackout ? "camera" : "vehicle";
    const std::optional<Map> m =
        Map::Open(item, {"type", target, "from", "to"}, {target, "from", "to"});
    if (!m) return;
    if (blackout) {
      e.camera = ReadCameraRef(*m->Get("camera"));
    } else {
      e.vehicle = ReadVehicleRef(*m->Get("vehicle"));
    }
    m->Read("from", e.from_s, Range{0, s_.duration_s, false, true});
    m->Read("to", e.to_s, Closed(0, s_.duration_s));
    if (!doc_.failed() && e.to_s <= e.from_s) {
      m->Get("to")->Fail("to must be > from (" + FormatNumber(e.from_s) + "), got " +
                         FormatNumber(e.to_s));
    }
  } else if (type == "radio_loss") {
    e.type = EventConfig::Type::kRadioLoss;
    const std::optional<Map> m = Map::Open(item, {"type", "vehicle", "from", "to"}, {"from", "to"});
    if (!m) return;
    if (const std::optional<Value> vehicle = m->Get("vehicle")) {
      e.vehicle = ReadVehicleRef(*vehicle);
      const ControllerConfig* c = doc_.failed() ? nullptr : FindController(e.vehicle);
      if (!doc_.failed() && (c == nullptr || !c->radio)) {
        vehicle->Fail("vehicle '" + e.vehicle +
                      "' receives no radio (no controller with a radio block)");
      }
    }
    m->Read("from", e.from_s, Range{0, s_.duration_s, false, true});
    m->Read("to", e.to_s, Closed(0, s_.duration_s));
    if (!doc_.failed() && e.to_s <= e.from_s) {
      m->Get("to")->Fail("to must be > from (" + FormatNumber(e.from_s) + "), got " +
                         FormatNumber(e.to_s));
    }
  } else if (!doc_.failed()) {
    type_value->Fail("unknown event type '" + type + "'" + SuggestionSuffix(type, types));
  }
  if (!doc_.failed()) s_.events.push_back(std::move(e));
}

void Parser::ParseExpectation(const Value& item) {
  const std::optional<Map> m = Map::Open(item, {"metric", "min", "max"}, {"metric"});
  if (!m) return;
  ExpectationConfig x;
  x.line = item.line();
  m->ReadChoice("metric", x.metric, Views(KnownMetrics()), "metric");
  m->Read("min", x.min);
  m->Read("max", x.max);
  if (doc_.failed()) return;
  if (!x.min && !x.max) {
    item.Fail("an expectation needs min, max or both");
  } else if (x.min && x.max && *x.min > *x.max) {
    m->Get("min")->Fail("min (" + FormatNumber(*x.min) + ") must be <= max (" +
                        FormatNumber(*x.max) + ")");
  }
  s_.expectations.push_back(std::move(x));
}

void Parser::ParseOutput(const std::optional<Value>& block) {
  if (block) {
    const std::optional<Map> m = Map::Open(*block, {"video", "record_rate_hz", "video_camera"});
    if (!m) return;
    m->Read("video", s_.output.video);
    ReadRate(*m, "record_rate_hz", s_.output.record_rate_hz);
    if (auto camera = m->Get("video_camera")) s_.output.video_camera = ReadCameraRef(*camera);
  }
  if (s_.output.video_camera.empty()) {
    for (const CameraConfig& c : s_.cameras) {
      if (c.perception) {
        s_.output.video_camera = c.vehicle + "/" + c.name;
        break;
      }
    }
  }
}

}  // namespace uavtb::scenarios::loader_internal
