// `uavtb leader-db` and `uavtb eval-leader` (docs/leader.md): the databases
// and robustness tests of Mandava, Regentova & Selvaraj, "Real-time on-board
// object tracking for cooperative flight control", rendered by the testbed.
//
// leader-db renders, in worlds/studio.xml (black background), one airframe
// of the catalogue (sim/airframes.h) at the origin, scaled to size_m, seen by
// a world camera "world/db" at range_m:
//   Database-1  the leader at pitch, yaw, roll in {0, 4, ..., 40} deg (1331)
//   Database-2  the leader at {0, 6, ..., 36} deg (343)
//   Database-3  35 catalogue classes x 5 views (175), for identification
// and writes per database the colour images, the segmentation masks, a
// labels file, and the moment tables (perception PoseTable files) of the
// binarised images for Hu, complex radial and Zernike vectors: the pose
// look-up tables of Database-1 and -2 and the identification database of
// Database-3 (one entry per class and view; Lookup(mask, kAnyObject) names
// the class).
//
// eval-leader reads such a folder and runs the paper's tests on randomly
// chosen images (Test 1 scale, Test 2 Gaussian / Poisson / speckle noise,
// Test 3 motion blur, Test 4 occlusion, with render/inject's injectors),
// then writes Table 2 (identification accuracy of HM, CRM, ZM, SIFT, ASIFT
// on Database-3) and Table 3 or 4 (pose accuracy of HM, CRM, ZM on
// Database-1 or -2) as CSV, Markdown and PNG charts, the paper's values
// beside ours.
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/perception/segment/foreground.h"
#include "uavtb/workflows/engine.h"

namespace uavtb::workflows {

// The scene of every database image.
struct LeaderSceneOptions {
  std::filesystem::path world_file;  // empty: DataRoot()/worlds/studio.xml
  // The paper's images are 600 x 800, read as rows x columns (the
  // image-processing habit): 800 wide, 600 high.
  int width = 800;
  int height = 600;
  double fovy_deg = 30;
  double range_m = 2.5;  // camera to the object's origin (the centre of its box)
  double size_m = 1.0;   // every airframe scaled to this largest extent
  // Where the camera sits, seen from the object at zero attitude: azimuth
  // from body +x (nose) towards +y (left wing), elevation above the x-y
  // plane. 135 / 30: behind, to the left and above, so that no rotation axis
  // of the grid points along the line of sight (a rotation about the line of
  // sight only turns the silhouette, which rotation-invariant moments cannot
  // see).
  double azimuth_deg = 135;
  double elevation_deg = 30;
  Status Validate() const;
};

struct LeaderDbOptions {
  std::filesystem::path out_dir;
  LeaderSceneOptions scene;
  std::string leader_class = "cessna_like";  // the airframe of Database-1 and -2
  std::vector<int> databases = {1, 2, 3};
  perception::PoseGrid db1_grid = perception::kDatabase1Grid;
  perception::PoseGrid db2_grid = perception::kDatabase2Grid;
  // Database-3: these catalogue classes (empty: the first 35 of the
  // catalogue), each at every one of db3_views.
  std::vector<std::string> db3_classes;
  std::vector<perception::PoseAngles> db3_views = {
      {0, 0, 0}, {20, 0, 0}, {0, 30, 0}, {0, 0, 30}, {15, -20, 10}};
  bool progress = false;  // a progress bar on stderr
  Status Validate() const;
};

struct LeaderDbResult {
  int images = 0;
  double wall_s = 0;
  double render_ms = 0;  // mean per image (colour + segmentation)
};

// Renders and writes the databases (every file atomically; the same options
// give the same bytes). Errors: options that fail Validate() (bad input),
// rendering or disk failures (internal).
StatusOr<LeaderDbResult> WriteLeaderDatabases(const LeaderDbOptions& options);

struct LeaderEvalOptions {
  std::filesystem::path data_dir;  // written by WriteLeaderDatabases
  std::filesystem::path out_dir;
  int db = 2;        // pose tests on Database-1 or -2
  int images = 300;  // per test
  std::uint64_t seed = 1;
  int jobs = 1;                // processes
  bool identification = true;  // Table 2 (Database-3) as well
  bool features = true;        // the SIFT and ASIFT columns of Table 2
  // ASIFT only on the first `asift_images` queries of each test (-1: all).
  // An ASIFT query matches ~2000 descriptors against every Database-3
  // image's (~340 000 in all): seconds per query on one core.
  int asift_images = -1;
  // A pose row "ZM (DM642)": the Zernike look-up on the DM642 fixed-point
  // kernels (dm642/leader_kernels.h), its table rebuilt from the
  // database's images on the kernel's 64 x 64 layout.
  bool dm642 = false;
  // The range prior of the fused pose row (ZM + visible part), in reference
  // ranges: 1, the database's own range, is what a tracker that held the
  // range through the occlusion supplies; other values show how a wrong
  // prior costs.
  double range_prior = 1.0;
  bool progress = false;
  Status Validate() const;
};

// The tests, in the tables' column order.
const std::vector<std::string>&
LeaderTestNames();  // scale, gaussian, poisson, speckle, blur, occlusion

struct LeaderAccuracyRow {
  std::string method;           // HM, CRM, ZM, SIFT, ASIFT
  std::vector<double> percent;  // per test, LeaderTestNames() order
};

struct LeaderEvalResult {
  std::vector<LeaderAccuracyRow> identification;  // Table 2 (empty when not asked)
  std::vector<LeaderAccuracyRow> pose;            // Table 3 (db 1) or 4 (db 2)
  int queries = 0;
  double wall_s = 0;
  std::vector<std::filesystem::path> files;  // what was written
};

// Runs the tests and writes the tables. Errors: bad options or a data folder
// that is missing or not leader-db's (bad input); rendering, disk or child
// process failures (internal).
StatusOr<LeaderEvalResult> RunLeaderEval(const LeaderEvalOptions& options);

}  // namespace uavtb::workflows
