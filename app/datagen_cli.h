// The `datagen`, `datagen-merge` and `datagen-verify` subcommands
// (docs/datagen.md): their options and what each runs.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace uavtb::app {

class DatagenCli {
 public:
  explicit DatagenCli(CLI::App& app);
  bool Selected() const;
  // Exit code: 0 done, 1 verify found problems, 2 bad input, 3 internal error.
  int Run(bool quiet) const;

 private:
  int Generate(bool quiet) const;
  int Merge() const;
  int Verify() const;

  CLI::App* datagen_ = nullptr;
  CLI::App* merge_ = nullptr;
  CLI::App* verify_ = nullptr;
  CLI::Option* seed_opt_ = nullptr;
  std::string spec_, out_, shard_ = "0/1", verify_dir_;
  std::uint64_t seed_ = 0;
  int jobs_ = 1;
  bool quiet_ = false;
  std::vector<std::string> shards_;
};

}  // namespace uavtb::app
