#include "uavtb/perception/identify/moment_signature.h"

#include <cmath>
#include <limits>
#include <utility>

namespace uavtb::perception {
namespace {

// Degree of h1..h7 as polynomials in the eta_pq (moments.h).
constexpr double kHuDegree[7] = {1, 2, 2, 2, 4, 3, 4};

void ScaleHu(std::vector<double>& h) {
  for (size_t k = 0; k < h.size(); ++k) {
    h[k] = std::copysign(std::pow(std::abs(h[k]), 1.0 / kHuDegree[k]), h[k]);
  }
}

}  // namespace

Status MomentSignatureOptions::Validate() const {
  if (kind != MomentKind::kHu && kind != MomentKind::kComplexRadial &&
      kind != MomentKind::kZernike) {
    return Status::Error("moment_signature: kind must be kHu, kComplexRadial or kZernike");
  }
  if (hu_scaling != HuScaling::kNone && hu_scaling != HuScaling::kRoot) {
    return Status::Error("moment_signature: hu_scaling must be kNone or kRoot");
  }
  return vector.Validate();
}

StatusOr<MomentSignature> MomentSignature::Create(const MomentSignatureOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  std::optional<ZernikeBasis> zernike;
  if (options.kind == MomentKind::kZernike) {
    StatusOr<ZernikeBasis> basis = ZernikeBasis::Create(options.vector.zernike);
    if (!basis.ok()) return basis.status();
    zernike.emplace(std::move(basis).value());
  }
  return MomentSignature(options, std::move(zernike));
}

MomentSignature::MomentSignature(const MomentSignatureOptions& options,
                                 std::optional<ZernikeBasis> zernike)
    : options_(options), zernike_(std::move(zernike)) {
  switch (options_.kind) {
    case MomentKind::kHu:
      size_ = 7;
      break;
    case MomentKind::kComplexRadial:
      size_ = ComplexRadialIndices(options_.vector.complex_radial.max_order).size();
      break;
    case MomentKind::kZernike:
      size_ = zernike_->indices().size();
      break;
  }
}

std::vector<double> MomentSignature::Compute(const cv::Mat& mask) const {
  if (zernike_) return zernike_->Magnitudes(mask, PixelWeight::kBinary);
  std::vector<double> v = MomentVector(mask, options_.kind, options_.vector, PixelWeight::kBinary);
  if (options_.kind == MomentKind::kHu && options_.hu_scaling == HuScaling::kRoot) ScaleHu(v);
  return v;
}

bool MaskHasExtent(const Moments& m) { return m.m00 > 0 && m.mu20 + m.mu02 > 0; }

double SignatureDistance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

}  // namespace uavtb::perception
