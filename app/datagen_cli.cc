#include "datagen_cli.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "exit_code.h"
#include "uavtb/workflows/datagen.h"

namespace uavtb::app {

DatagenCli::DatagenCli(CLI::App& app) {
  datagen_ = app.add_subcommand("datagen",
                                "Render a labelled dataset from a datagen spec (docs/datagen.md)");
  datagen_->add_option("spec", spec_, "datagen spec YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  datagen_->add_option("--out", out_, "dataset folder")->required();
  datagen_->add_option("--shard", shard_, "render shard i of N (sequences k with k mod N = i)");
  seed_opt_ = datagen_->add_option("--seed", seed_, "override the spec's seed");
  datagen_->add_option("-j,--jobs", jobs_, "sequences rendered at a time (processes, default 1)")
      ->check(CLI::Range(1, 1024));
  datagen_->add_flag("-q,--quiet", quiet_, "no progress bar");

  merge_ = app.add_subcommand("datagen-merge",
                              "Join datagen shards into one dataset (equal to the unsharded run)");
  merge_->add_option("--out", out_, "dataset folder to write")->required();
  merge_->add_option("shards", shards_, "shard folders, every shard once")->required();

  verify_ = app.add_subcommand(
      "datagen-verify", "Check a dataset against its manifest (sizes, SHA-256, no extra files)");
  verify_->add_option("dir", verify_dir_, "dataset folder")->required();
}

bool DatagenCli::Selected() const { return *datagen_ || *merge_ || *verify_; }

int DatagenCli::Run(bool quiet) const {
  if (*datagen_) return Generate(quiet || quiet_);
  if (*merge_) return Merge();
  return Verify();
}

int DatagenCli::Generate(bool quiet) const {
  auto spec = workflows::LoadDatagenSpec(spec_);
  if (!spec.ok()) return ExitFor(spec.status());
  auto shard = workflows::ParseShard(shard_);
  if (!shard.ok()) return ExitFor(shard.status());
  workflows::DatagenOptions options;
  options.out_dir = out_;
  options.shard = shard.value();
  options.jobs = jobs_;
  if (*seed_opt_) options.seed = seed_;
  options.progress = !quiet && ::isatty(STDERR_FILENO);
  auto r = workflows::RunDatagen(spec.value(), options);
  if (!r.ok()) return ExitFor(r.status());
  if (r->sequences_done == 0 && r->sequences_skipped == 0) {
    std::printf("%s: already complete\n", out_.c_str());
    return 0;
  }
  std::printf(
      "%s: %d sequences rendered, %d already complete; %ld labelled frames in %.1f s "
      "(%.1f frames/s)\n",
      out_.c_str(), r->sequences_done, r->sequences_skipped, r->frames, r->wall_s, r->frames_per_s);
  if (r->finalized) {
    std::printf("  dataset: %s (annotations/coco.json, labels/, mot/, pose/, dataset.json)\n",
                out_.c_str());
  } else {
    std::printf("  shard %s written; join the shards with uavtb datagen-merge\n", shard_.c_str());
  }
  return 0;
}

int DatagenCli::Merge() const {
  std::vector<std::filesystem::path> dirs(shards_.begin(), shards_.end());
  if (Status st = workflows::MergeDatagen(dirs, out_); !st.ok()) return ExitFor(st);
  std::printf("%s: merged %zu shards\n", out_.c_str(), dirs.size());
  return 0;
}

int DatagenCli::Verify() const {
  auto r = workflows::VerifyDataset(verify_dir_);
  if (!r.ok()) return ExitFor(r.status());
  for (const auto& p : r->problems) std::printf("%s\n", p.c_str());
  std::printf("%s: %ld files, %zu problems\n", verify_dir_.c_str(), r->files, r->problems.size());
  return r->problems.empty() ? 0 : 1;
}

}  // namespace uavtb::app
