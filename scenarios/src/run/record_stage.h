// The recorder: at output.record_rate_hz, one timeseries.csv row (every
// vehicle's true state; per follower its true and estimated relative
// position, track, range, leader heading, formation error and command; per
// landing vehicle its mode, spot, clearances and command), and the formation
// and heading metrics from ground truth.
#pragma once

#include <string>
#include <vector>

#include "build/builder.h"
#include "run/messages.h"
#include "run/recorder.h"
#include "uavtb/scenarios/run/stage.h"

namespace uavtb::scenarios {

// The columns of timeseries.csv (docs/outputs.md).
std::vector<std::string> TimeseriesColumns(const Scenario& s);

class RecordStage final : public Stage {
 public:
  RecordStage(const Scenario& s, const sim::World& world, Tick period,
              std::vector<MetricsAccumulator>& metrics, Recorder& recorder);
  void Connect(Wiring& wiring) override;
  Status Step(Tick now, StageTimer& timer) override;

 private:
  struct Follower {
    const ControllerConfig* config;
    int vehicle, leader;
    Channel<FormationStatus>* status = nullptr;  // formation controllers
    Channel<LandingStatus>* landing = nullptr;   // landing controllers
    Channel<VehicleState>* nav = nullptr;
  };
  void AddLanding(const Follower& fw, Tick now, std::vector<double>& row) const;
  const Scenario& s_;
  const sim::World& world_;
  std::vector<MetricsAccumulator>& metrics_;
  Recorder& recorder_;
  std::vector<Follower> followers_;
};

}  // namespace uavtb::scenarios
