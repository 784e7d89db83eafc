// Wall-clock timing per stage of the loop (reported in timing.json only).
#pragma once

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "uavtb/scenarios/report.h"

namespace uavtb::scenarios {

class StageTimer {
 public:
  class Scope {
   public:
    Scope(StageTimer& t, const std::string& stage)
        : t_(t), stage_(stage), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      t_.samples_[stage_].push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
              .count());
    }

   private:
    StageTimer& t_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_;
  };

  std::vector<StageTiming> Summary() const {
    std::vector<StageTiming> out;
    for (const auto& [stage, v] : samples_) {
      StageTiming t;
      t.stage = stage;
      t.calls = static_cast<long>(v.size());
      for (double x : v) t.total_ms += x;
      t.mean_ms = v.empty() ? 0 : t.total_ms / static_cast<double>(v.size());
      std::vector<double> sorted = v;
      std::sort(sorted.begin(), sorted.end());
      t.median_ms = sorted.empty() ? 0 : sorted[sorted.size() / 2];
      out.push_back(t);
    }
    return out;
  }

 private:
  std::map<std::string, std::vector<double>> samples_;
};

}  // namespace uavtb::scenarios
