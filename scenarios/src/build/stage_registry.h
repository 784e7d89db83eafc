// The kinds of perception pipeline and controller a scenario may name
// (a perception block's `pipeline:`, a controller's `type:`), each with the
// factory that makes its stages (docs/design.md, Adding a stage). Adding a
// kind is one stage class and one line in stage_registry.cc; a kind with
// options also adds its keys to the loader (config/) and its Options to
// PerceptionConfig or ControllerConfig.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "build/builder.h"
#include "build/leader_tables.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {

// What a factory may use: the scenario, the run being built (its World,
// stats and metrics), the seed, and the leader tables shared by the
// cameras of the run.
struct BuildContext {
  const Scenario& scenario;
  RunState& run;
  std::uint64_t seed;
  LeaderTables& tables;
};

// Appends, in firing order, the stages of camera `camera`'s pipeline and
// their observers. `stats` is the camera's entry in run.cameras.
using PipelineFactory = Status (*)(BuildContext& ctx, const CameraConfig& camera,
                                   CameraStats& stats, std::vector<std::unique_ptr<Stage>>& out);
struct PipelineKind {
  std::string_view name;
  PipelineFactory make;
};
const std::vector<PipelineKind>& PipelineKinds();
const PipelineKind* FindPipelineKind(std::string_view name);

// Appends, in firing order, the stages of controller `k` (run.controllers[k])
// and their observers.
using ControllerFactory = Status (*)(BuildContext& ctx, int k,
                                     std::vector<std::unique_ptr<Stage>>& out);
struct ControllerKind {
  std::string_view name;
  ControllerFactory make;
};
const std::vector<ControllerKind>& ControllerKinds();
const ControllerKind* FindControllerKind(std::string_view name);

// The names, for the loader's choices and its suggestions.
yaml_reader::Keys PipelineNames();
yaml_reader::Keys ControllerNames();

}  // namespace uavtb::scenarios
