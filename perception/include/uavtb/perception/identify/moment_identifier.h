// Leader identification by moment invariants (Mandava, Regentova & Selvaraj,
// "Real-time on-board object tracking for cooperative flight control"): the
// binarised foreground blob's moment-invariant vector is compared with a
// database of the known objects' vectors, one per (object, view), and the
// Euclidean nearest neighbour names the object.
//
// Masks are CV_8UC1, nonzero = foreground (moments/moments.h: kBinary); pass
// the blob's ROI, or a mask holding only that blob, since every foreground
// pixel counts. The vector and its normalisation are MomentSignature's
// (identify/moment_signature.h). Ties in distance go to the entry added first,
// so a database built in a fixed order gives the same answer on every run.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/identify/moment_signature.h"

namespace uavtb::perception {

struct MomentIdentifierOptions {
  MomentSignatureOptions signature;  // Zernike magnitudes, order 10 by default
  Status Validate() const { return signature.Validate(); }
};

// One database entry: which object, which of its views (the caller's
// numbering, e.g. an index into its rendered poses), and its signature.
struct MomentEntry {
  int object_index = 0;
  int view = 0;
  std::vector<double> signature;
};

struct MomentMatch {
  int object_index = -1;  // -1: nothing to compare (empty database or mask)
  int view = -1;
  size_t entry = 0;  // position in entries()
  double distance = std::numeric_limits<double>::infinity();
  bool found() const { return object_index >= 0; }
};

class MomentIdentifier {
 public:
  virtual ~MomentIdentifier() = default;
  // Adds the signature of `mask` as (object_index, view). Errors: a negative
  // object index, or a mask with no extent (empty, not CV_8UC1, one pixel).
  virtual Status Add(int object_index, int view, const cv::Mat& mask) = 0;
  // The nearest entry to the mask's signature; not found for an empty
  // database or a mask with no extent.
  virtual MomentMatch Identify(const cv::Mat& mask) const = 0;
  // The nearest entry of each object, nearest first (ties: the object whose
  // entry was added first); empty where Identify finds nothing. The first is
  // Identify's answer; the second's distance over the first's is its margin.
  virtual std::vector<MomentMatch> Rank(const cv::Mat& mask) const = 0;
  virtual const std::vector<MomentEntry>& entries() const = 0;
  virtual const MomentSignature& signature() const = 0;
};

// Errors: options that fail Validate().
StatusOr<std::unique_ptr<MomentIdentifier>> CreateMomentIdentifier(
    const MomentIdentifierOptions& options);

}  // namespace uavtb::perception
