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

namespace uavtb::scenarios {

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

// The foreground of a studio image (black background), the binarisation
// every moment table and query goes through:
//   1. grey = BGR to grey;
//   2. sigma = the noise level, median |g(x+1, y) - g(x, y)| / (0.6745 sqrt 2)
//      over the image (Donoho's estimator; 0 on a clean render, whose
//      background and shading are flat);
//   3. sigma > noise_floor: Gaussian blur of sigma / noise_blur_ratio
//      pixels (at most max_blur_px), which brings white noise down to a few
//      grey levels;
//   4. threshold T0 = b + max(min_threshold, noise_k * s), b the median of
//      the (blurred) grey image and s its spread (1.4826 x its median
//      absolute deviation): the background covers most of the image, so b
//      and s are the background's level and noise;
//   5. after step 3's blur, or when the edges are blurred (the fringe of
//      pixels in (b + 2, T0] counts more than blurred_edge_px per boundary
//      pixel of the T0 mask: about 0.1 on a sharp multisampled render, also
//      under speckle or Poisson noise, 0.4 or more under motion blur of
//      LEN >= 3): T = max(T0, b + edge_fraction (m - b)), m the median of the
//      pixels above T0. A blurred step edge crosses its original position at
//      half its height; the lower fraction keeps the darkest shaded faces.
//      Sharp images keep T0, whose low level is robust to speckle noise
//      (which darkens pixels by up to 77 % at variance 0.2);
//   6. connected components (8-connected) smaller than min_component_fraction
//      of the largest are dropped (noise that survived the blur).
// Speckle and Poisson noise leave a black background black (both scale with
// the pixel value), so only Gaussian noise gets the blur. A clean render's
// mask matches the segmentation to an IoU of about 0.98 (labels.json's
// mask_iou). noise_blur_ratio, edge_fraction and blurred_edge_px were
// chosen by the agreement (IoU) of the masks of distorted and clean
// Database-2 images (10 views): 0.99 / 0.97 / 0.95 at Gaussian variance
// 0.01 / 0.05 / 0.20, 0.98 / 0.96 / 0.92 at motion blur LEN 5 / 11 / 21
// (0.88 at LEN 21 with T0 alone).
struct ForegroundOptions {
  int min_threshold = 24;  // grey levels above the background
  double noise_floor = 2.0;
  double noise_blur_ratio = 16.0;
  double max_blur_px = 10.0;
  double noise_k = 5.0;
  double edge_fraction = 0.3;
  double blurred_edge_px = 0.3;
  double min_component_fraction = 0.05;
};
cv::Mat ForegroundMask(const cv::Mat& image, const ForegroundOptions& options = {});

// What SIFT and ASIFT see: the grey image with the background outside
// `mask` set to black, cropped to the mask's bounding box plus `margin_px`
// (the blob the identification stage is handed); blurred as in
// ForegroundMask's step 3, but with the noise level measured inside the mask
// (speckle and Poisson noise, which leave the background black, count
// there). Empty when the mask is empty.
cv::Mat FeatureView(const cv::Mat& image, const cv::Mat& mask, int margin_px = 8,
                    const ForegroundOptions& options = {});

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

}  // namespace uavtb::scenarios
