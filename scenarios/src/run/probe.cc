#include "uavtb/scenarios/probe.h"

#include "build/builder.h"
#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios {

struct FrameProbe::State {
  std::unique_ptr<RunState> run;
  std::string camera;
  int target_label_id = 0;
  render::Frame frame;
  render::GroundTruth truth;
  std::unique_ptr<render::WorldSubframeSource> subframes;
};

FrameProbe::FrameProbe(std::unique_ptr<State> state) : state_(std::move(state)) {}
FrameProbe::~FrameProbe() = default;
const std::string& FrameProbe::camera() const { return state_->camera; }
const render::Frame& FrameProbe::frame() const { return state_->frame; }
const render::GroundTruth& FrameProbe::truth() const { return state_->truth; }
int FrameProbe::target_label_id() const { return state_->target_label_id; }
render::SubframeSource* FrameProbe::subframes() { return state_->subframes.get(); }

StatusOr<std::unique_ptr<FrameProbe>> FrameProbe::Fly(const Scenario& s, std::uint64_t seed,
                                                      const std::string& camera, double at_s) {
  auto built = BuildRun(s, seed);
  if (!built.ok()) return built.status();
  auto state = std::make_unique<State>();
  state->run = std::move(built).value();
  RunState& run = *state->run;
  sim::World& w = *run.world;

  const CameraStats* cam = nullptr;
  for (const auto& c : run.cameras) {
    const bool chosen = camera.empty() ? (c.has_pipeline && cam == nullptr) : c.full_name == camera;
    if (chosen) cam = &c;
  }
  if (cam == nullptr && camera.empty() && !run.cameras.empty()) cam = &run.cameras[0];
  if (cam == nullptr) {
    return Status::Error(camera.empty()
                             ? s.source.string() + ": the scenario has no camera"
                             : "--camera: no camera '" + camera + "' in " + s.source.string());
  }
  if (!(at_s >= 0) || at_s > s.duration_s) {
    return Status::Error("--at must be within the scenario's duration (0 to " +
                         FormatNumber(s.duration_s) + " s)");
  }

  // Open loop up to the chosen time: navigation, events, autopilots, physics.
  if (Status st = ConnectStages(run); !st.ok()) return st;
  const Tick step = w.timestep();
  StageTimer timer;
  for (Tick t = 0; t < FromSeconds(at_s); t += step) {
    for (Stage* stage : run.open_loop) {
      if (Status st = stage->Step(t, timer); !st.ok()) return st;
    }
  }

  render::RenderRequest request = cam->request;
  request.segmentation = true;  // occlusion of the target
  StatusOr<render::Frame> clean = run.renderer->Render(w, cam->full_name, request, &state->truth);
  if (!clean.ok()) return Status::Internal(clean.status().message());
  state->frame = std::move(clean).value();
  state->camera = cam->full_name;
  state->target_label_id = cam->target_label_id;
  state->subframes =
      std::make_unique<render::WorldSubframeSource>(w, *run.renderer, cam->full_name, request);
  return std::unique_ptr<FrameProbe>(new FrameProbe(std::move(state)));
}

}  // namespace uavtb::scenarios
