#include "leader_cli.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "exit_code.h"
#include "uavtb/sim/airframes.h"

namespace uavtb::app {

LeaderCli::LeaderCli(CLI::App& app) {
  db_ = app.add_subcommand(
      "leader-db",
      "Render the leader-tracking paper's Databases 1-3 with labels and moment tables "
      "(docs/leader.md)");
  db_->add_option("--out", db_out_, "output folder")->required();
  db_->add_option("--databases", databases_, "which databases, e.g. 1,2,3 (default all)")
      ->delimiter(',');
  db_->add_option("--leader", db_options_.leader_class,
                  "airframe class of Database-1 and -2 (default cessna_like)");
  db_->add_option("--classes", classes_, "Database-3: the first N catalogue classes (default 35)")
      ->check(CLI::Range(2, static_cast<int>(sim::AirframeCatalogue().size())));
  db_->add_option("--width", db_options_.scene.width, "image width, px (default 800)");
  db_->add_option("--height", db_options_.scene.height, "image height, px (default 600)");
  db_->add_option("--fovy", db_options_.scene.fovy_deg, "vertical field of view, deg (default 30)");
  db_->add_option("--range", db_options_.scene.range_m, "camera to object, m (default 2.5)");
  db_->add_option("--size", db_options_.scene.size_m,
                  "largest extent every airframe is scaled to, m (default 1)");
  db_->add_option("--azimuth", db_options_.scene.azimuth_deg,
                  "camera azimuth from the nose towards the left wing, deg (default 135)");
  db_->add_option("--elevation", db_options_.scene.elevation_deg,
                  "camera elevation, deg (default 30)");
  db_->add_flag("-q,--quiet", quiet_, "no progress bar");

  eval_ = app.add_subcommand(
      "eval-leader",
      "The paper's identification and pose tests (Tables 2-4) on a leader-db folder");
  eval_->add_option("--data", eval_data_, "folder written by uavtb leader-db")->required();
  eval_->add_option("--db", eval_options_.db, "pose tests on Database 1 or 2 (default 2)")
      ->check(CLI::IsMember({1, 2}));
  eval_->add_option("--out", eval_out_, "output folder (default <data>/eval_db<k>)");
  eval_->add_option("--images", eval_options_.images, "queries per test (default 300)")
      ->check(CLI::Range(1, 100000));
  eval_->add_option("--seed", eval_options_.seed, "seed of the query draws (default 1)");
  eval_->add_option("-j,--jobs", eval_options_.jobs, "processes (default 1)")
      ->check(CLI::Range(1, 256));
  eval_->add_flag("--no-identification", no_identification_, "skip Table 2 (Database-3)");
  eval_
      ->add_option("--asift-images", eval_options_.asift_images,
                   "ASIFT on the first N queries of each test only (default: all)")
      ->check(CLI::Range(0, 100000));
  eval_->add_flag("--no-features", no_features_, "skip the SIFT and ASIFT columns of Table 2");
  eval_->add_flag("--dm642", eval_options_.dm642,
                  "a pose row ZM (DM642): the Zernike look-up on the DM642 fixed-point kernels");
  eval_
      ->add_option("--range-prior", eval_options_.range_prior,
                   "the fused pose's range prior, in reference ranges (default 1: the "
                   "database's range; 1.05: a prior 5 % too far)")
      ->check(CLI::Range(0.1, 10.0));
  eval_->add_flag("-q,--quiet", quiet_, "no progress bar");
}

bool LeaderCli::Selected() const { return *db_ || *eval_; }

int LeaderCli::Run(bool quiet) const {
  return *db_ ? WriteDatabases(quiet || quiet_) : Evaluate(quiet || quiet_);
}

int LeaderCli::WriteDatabases(bool quiet) const {
  workflows::LeaderDbOptions o = db_options_;
  o.out_dir = db_out_;
  o.databases = databases_;
  o.db3_classes.clear();
  for (const auto& c : sim::AirframeCatalogue()) {
    if (static_cast<int>(o.db3_classes.size()) == classes_) break;
    o.db3_classes.push_back(c.name);
  }
  o.progress = !quiet && ::isatty(STDERR_FILENO);
  auto r = workflows::WriteLeaderDatabases(o);
  if (!r.ok()) return ExitFor(r.status());
  std::printf("%s: %d images in %.1f s (%.1f ms per render); leader_db.json lists the databases\n",
              db_out_.c_str(), r->images, r->wall_s, r->render_ms);
  return 0;
}

int LeaderCli::Evaluate(bool quiet) const {
  workflows::LeaderEvalOptions o = eval_options_;
  o.data_dir = eval_data_;
  o.out_dir = eval_out_.empty()
                  ? std::filesystem::path(eval_data_) / ("eval_db" + std::to_string(o.db))
                  : std::filesystem::path(eval_out_);
  o.identification = !no_identification_;
  o.features = !no_features_;
  o.progress = !quiet && ::isatty(STDERR_FILENO);
  auto r = workflows::RunLeaderEval(o);
  if (!r.ok()) return ExitFor(r.status());
  const auto& tests = workflows::LeaderTestNames();
  auto print = [&](const char* title, const std::vector<workflows::LeaderAccuracyRow>& rows) {
    if (rows.empty()) return;
    int width = 11;
    for (const auto& row : rows) width = std::max(width, static_cast<int>(row.method.size()));
    std::printf("%s (accuracy %%)\n  %-*s", title, width, "");
    for (const auto& t : tests) std::printf(" %9s", t.c_str());
    std::printf(" %9s\n", "s 0.7-1.2");
    for (const auto& row : rows) {
      std::printf("  %-*s", width, row.method.c_str());
      for (double p : row.percent) std::printf(" %9.1f", p);
      std::printf("\n");
    }
  };
  print("Table 2, identification (Database-3)", r->identification);
  print(o.db == 1 ? "Table 3, pose (Database-1)" : "Table 4, pose (Database-2)", r->pose);
  std::printf("%d queries in %.1f s; tables and charts in %s\n", r->queries, r->wall_s,
              o.out_dir.string().c_str());
  return 0;
}

}  // namespace uavtb::app
