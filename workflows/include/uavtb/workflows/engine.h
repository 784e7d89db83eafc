// The run engine's vocabulary in the workflows' namespace: a workflow loads
// scenarios, runs them and reads their results through these names.
#pragma once

#include "uavtb/scenarios/config/injector_registry.h"
#include "uavtb/scenarios/config/option_fields.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/output/plot.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::workflows {

namespace option_fields = scenarios::option_fields;
namespace yaml_reader = scenarios::yaml_reader;
using scenarios::CameraConfig;
using scenarios::CapturedFrame;
using scenarios::ControllerConfig;
using scenarios::DataRoot;
using scenarios::ExpectationResult;
using scenarios::InjectorConfig;
using scenarios::KnownMetrics;
using scenarios::LoadScenarioFile;
using scenarios::LoadScenarioText;
using scenarios::MetricValue;
using scenarios::PlotSeries;
using scenarios::PlotSpec;
using scenarios::RunOptions;
using scenarios::RunResult;
using scenarios::RunScenario;
using scenarios::Scenario;
using scenarios::StageTiming;
using scenarios::VehicleConfig;
using scenarios::WritePlotPng;

}  // namespace uavtb::workflows
