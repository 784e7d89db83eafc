// The pose look-up table of Mandava, Regentova & Selvaraj ("Real-time
// on-board object tracking for cooperative flight control"): silhouettes of
// each known object rendered at a grid of attitudes, each stored as
//   (object index, pitch, yaw, roll, moment-invariant vector, theta, m00),
// theta the tilt of the silhouette's principal axes and m00 its area. A
// leader's binarised mask is looked up by the minimum Euclidean distance
// between its vector and the entries' (identify/moment_signature.h); the
// nearest entry gives pitch, yaw and roll, and the mask's own moments give
//   tilt     phi = 1/2 atan(2 mu11 / (mu20 - mu02)) with the quadrant rules
//            of moments.h (PrincipalAxisAngleRad): mu20 - mu02 = 0 gives 0
//            when mu11 = 0 and +-45 deg by the sign of mu11; mu20 - mu02 > 0
//            gives 1/2 atan(...) in (-45, 45) deg; mu20 - mu02 < 0 adds
//            +-90 deg by the sign of mu11, so phi lies in (-90, 90] deg,
//            counter-clockwise as seen in the image (mu11 taken with y up,
//            minus the mu11 of image rows; "= 0" within 1e-9 (mu20 + mu02)),
//   scale    m00(table) / m00(image),
//   range    reference_range_m * sqrt(m00(table) / m00(image)): for a
//            projection that scales lengths by 1 / range the area goes as
//            1 / range^2, so a table rendered at range R0 gives
//            R = R0 sqrt(m00(table) / m00(image)),
//   in-plane rotation  phi - theta(entry), wrapped to (-90, 90] deg: the
//            rotation about the line of sight that the rotation-invariant
//            vector cannot see (an axis has no direction, hence the
//            180-degree wrap).
// Entries that differ only by a rotation about the line of sight (roll for
// a camera behind the leader, yaw for one above it) have nearly equal
// vectors, so which of them is nearest is decided by pixel noise; the
// in-plane rotation relative to the entry found is what stays meaningful.
// The table is built from masks the caller supplies (CV_8UC1, nonzero =
// foreground), so any renderer can fill it, and saved to / loaded from a
// binary file. Ties in distance go to the entry added first.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/identify/moment_signature.h"

namespace uavtb::perception {

struct PoseAngles {
  double pitch_deg = 0;
  double yaw_deg = 0;
  double roll_deg = 0;
};

// A regular grid of angles first_deg, first_deg + step_deg, ... (count
// values), used for pitch, yaw and roll alike.
struct PoseGrid {
  double first_deg = 0;
  double step_deg = 0;
  int count = 0;
};
// The paper's Database-1: pitch, yaw, roll in {0, 4, ..., 40} deg, 11^3 =
// 1331 entries per object; Database-2: {0, 6, ..., 36} deg, 7^3 = 343.
inline constexpr PoseGrid kDatabase1Grid{0, 4, 11};
inline constexpr PoseGrid kDatabase2Grid{0, 6, 7};

std::vector<double> GridAnglesDeg(const PoseGrid& grid);
// Every (pitch, yaw, roll) of the grid: pitch slowest, roll fastest.
std::vector<PoseAngles> GridPoses(const PoseGrid& grid);

struct PoseEntry {
  int object_index = 0;
  PoseAngles angles;
  std::vector<double> signature;
  double theta_rad = 0;  // tilt of the entry mask's principal axes, (-pi/2, pi/2]
  double m00 = 0;        // the entry mask's area, pixels
};

struct PoseTableOptions {
  MomentSignatureOptions signature;  // Zernike magnitudes, order 10 by default
  // R0, the range at which the table's masks were rendered, metres; 0 (the
  // default) when it is not known, and then no range is reported.
  double reference_range_m = 0;
  Status Validate() const;
};

struct PoseEstimate {
  bool found = false;  // false: empty table (or no entry of the object), or no mask
  size_t entry = 0;
  int object_index = -1;
  PoseAngles angles;
  double distance = std::numeric_limits<double>::infinity();
  double tilt_rad = 0;      // phi of the observed mask
  double in_plane_rad = 0;  // phi - theta(entry), (-pi/2, pi/2]
  double scale = 0;         // m00(entry) / m00(image)
  double range_m = 0;       // R0 sqrt(scale); 0 when R0 is not known
};

inline constexpr int kAnyObject = -1;

class PoseTable {
 public:
  virtual ~PoseTable() = default;
  // Adds the entry for `mask` of `object_index` at `angles`. Errors: a
  // negative index, or a mask with no extent (MaskHasExtent).
  virtual Status Add(int object_index, const PoseAngles& angles, const cv::Mat& mask) = 0;
  // Adds a ready entry (as loading does). Errors: a negative index, a
  // signature of another length than signature().size(), non-finite values,
  // m00 <= 0 or theta outside (-pi/2, pi/2].
  virtual Status AddEntry(PoseEntry entry) = 0;
  // The nearest entry, among all objects (kAnyObject) or one object's.
  virtual PoseEstimate Lookup(const cv::Mat& mask, int object_index) const = 0;
  virtual const std::vector<PoseEntry>& entries() const = 0;
  virtual const PoseTableOptions& options() const = 0;
  virtual const MomentSignature& signature() const = 0;
};

// Errors: options that fail Validate().
StatusOr<std::unique_ptr<PoseTable>> CreatePoseTable(const PoseTableOptions& options);

// R0 sqrt(scale), the range of an object whose table silhouette, rendered at
// R0, is `scale` = m00(table) / m00(image) times the observed one's area.
double RangeFromScale(double reference_range_m, double scale);

// phi - theta wrapped to (-pi/2, pi/2].
double InPlaneRotationRad(double tilt_rad, double theta_rad);

// The file: "UAVTBPLT", format version, the options, the entry count and the
// signature length, then per entry its index, angles, theta, m00 and vector;
// little-endian int32, uint64 and IEEE doubles. Written atomically
// (core/atomic_file.h). Loading checks every field, and its errors name the
// file and what is wrong (and at which entry).
Status SavePoseTable(const PoseTable& table, const std::filesystem::path& path);
StatusOr<std::unique_ptr<PoseTable>> LoadPoseTable(const std::filesystem::path& path);

}  // namespace uavtb::perception
