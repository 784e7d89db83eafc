// The `leader-db` and `eval-leader` subcommands (docs/leader.md): the
// leader-tracking paper's databases and robustness tables.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "uavtb/workflows/leader_paper.h"

namespace uavtb::app {

class LeaderCli {
 public:
  explicit LeaderCli(CLI::App& app);
  bool Selected() const;
  // Exit code: 0 done, 2 bad input, 3 internal error.
  int Run(bool quiet) const;

 private:
  int WriteDatabases(bool quiet) const;
  int Evaluate(bool quiet) const;

  CLI::App* db_ = nullptr;
  CLI::App* eval_ = nullptr;
  std::string db_out_;
  std::vector<int> databases_ = {1, 2, 3};
  int classes_ = 35;
  workflows::LeaderDbOptions db_options_;
  std::string eval_data_, eval_out_;
  workflows::LeaderEvalOptions eval_options_;
  bool no_identification_ = false, no_features_ = false, quiet_ = false;
};

}  // namespace uavtb::app
