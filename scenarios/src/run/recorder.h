// Recorder: one row per record period (true and estimated relative
// positions, setpoints, per-vehicle state), written as timeseries.csv.
// Numbers are printed with fixed precision so the file is byte-identical for
// the same scenario and seed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavtb/core/status.h"

namespace uavtb::scenarios {

class Recorder {
 public:
  explicit Recorder(std::vector<std::string> columns) : columns_(std::move(columns)) {}

  // Appends a row; values.size() must equal the number of columns.
  void Add(std::vector<double> values) { rows_.push_back(std::move(values)); }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  int Column(const std::string& name) const;  // -1 if absent
  std::vector<double> Series(const std::string& name) const;

  std::string ToCsv() const;
  Status WriteCsv(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace uavtb::scenarios
