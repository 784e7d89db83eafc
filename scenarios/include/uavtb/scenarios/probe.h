// One frame of one camera, at a chosen time of a scenario flown open loop
// (scripted paths and events fly; vehicles under a controller hover where
// they start, since nothing closes their loop): the clean frame, its ground
// truth with segmentation, and the scene's sub-frames for exposure_blur and
// rolling_shutter. What `uavtb gallery` passes through every injector.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "uavtb/core/status.h"
#include "uavtb/render/frame.h"
#include "uavtb/render/inject/subframes.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

class FrameProbe {
 public:
  // `camera` "<vehicle>/<camera>"; empty: the first camera with a perception
  // block, else the first camera. Errors (bad input): no such camera, no
  // camera at all, at_s outside [0, duration]; a world that does not build.
  static StatusOr<std::unique_ptr<FrameProbe>> Fly(const Scenario& scenario, std::uint64_t seed,
                                                   const std::string& camera, double at_s);
  ~FrameProbe();

  const std::string& camera() const;  // "<vehicle>/<camera>"
  const render::Frame& frame() const;
  const render::GroundTruth& truth() const;
  // The label id of the camera's perception target (0: none).
  int target_label_id() const;
  // The scene at instants after the frame, for sub-frame injectors.
  render::SubframeSource* subframes();

 private:
  struct State;
  explicit FrameProbe(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace uavtb::scenarios
