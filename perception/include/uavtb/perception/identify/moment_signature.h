// The moment-invariant vector ("signature") that leader identification and
// the pose look-up table of Mandava, Regentova & Selvaraj ("Real-time on-board
// object tracking for cooperative flight control") compare by Euclidean
// distance: Hu's invariants, the complex radial moduli or the Zernike
// magnitudes of a binarised foreground mask (moments/zernike.h, MomentKind).
//
// Per-component normalisation. The complex radial and Zernike vectors are
// used as moments/ returns them: each entry is already a dimensionless ratio
// of the same kind (|C_pq| / m00^((p+q)/2+1); |Z_nl| a fraction of the unit
// disk's mass), and on the tests' plan-view silhouettes their larger entries
// are of one size (complex radial 0.05..0.6, Zernike 0.05..0.35), so no entry
// swamps the distance. Hu's invariants are not: h1 ~ 0.3 while h7 ~ 1e-9,
// because h_k is a polynomial of degree d_k = 1, 2, 2, 2, 4, 3, 4 in the
// eta_pq. HuScaling::kRoot (the default, a choice of this library)
// therefore uses sign(h_k) |h_k|^(1/d_k), which brings every entry back to
// the size of an eta_pq, keeps the sign, and is continuous through 0. The
// usual log scaling, sign(h) log10|h| (as cv::matchShapes), is not used: a
// mirror-symmetric silhouette (an aircraft seen from above or from behind)
// has h7 = 0 up to pixel noise (h7 changes sign under reflection), and the
// noise's sign would throw that entry from about +10 to about -10 between
// two views of one object. HuScaling::kNone gives Hu's invariants unscaled.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/moments/zernike.h"

namespace uavtb::perception {

enum class HuScaling { kNone, kRoot };

struct MomentSignatureOptions {
  // The vector compared: Zernike magnitudes by default, the vector the paper
  // keys its pose look-up table on.
  MomentKind kind = MomentKind::kZernike;
  // Orders of the complex radial (default 4: 7 values) and Zernike (default
  // 10, radius 2.5 r_g, direct sums: 36 values) vectors.
  MomentVectorOptions vector;
  HuScaling hu_scaling = HuScaling::kRoot;  // used when kind is kHu
  Status Validate() const;
};

// Computes signatures of CV_8UC1 masks (pixel nonzero = foreground, as
// PixelWeight::kBinary). Built once: a Zernike grid's tables are made here.
class MomentSignature {
 public:
  static StatusOr<MomentSignature> Create(const MomentSignatureOptions& options);

  const MomentSignatureOptions& options() const { return options_; }
  // Length of every vector Compute returns.
  size_t size() const { return size_; }
  // The signature; all zeros for an empty mask or a single pixel (test
  // ComputeMoments(mask).m00 to tell them from a shape).
  std::vector<double> Compute(const cv::Mat& mask) const;

 private:
  MomentSignature(const MomentSignatureOptions& options, std::optional<ZernikeBasis> zernike);
  MomentSignatureOptions options_;
  std::optional<ZernikeBasis> zernike_;
  size_t size_ = 0;
};

// True when a mask's moments (ComputeMoments, which sees a non-CV_8UC1 image
// as empty) show an extent, i.e. at least two foreground pixels: the
// signature of anything else is all zeros and names nothing.
bool MaskHasExtent(const Moments& m);

// Euclidean distance between two signatures of the same length (infinity
// when the lengths differ).
double SignatureDistance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace uavtb::perception
