#include "uavtb/perception/identify/fused_identification.h"

#include <cmath>
#include <string>

namespace uavtb::perception {

Status FusedIdentificationOptions::Validate() const {
  if (min_matches < 1) {
    return Status::Error("fused identification: min_matches must be >= 1, got " +
                         std::to_string(min_matches));
  }
  if (!(feature_margin >= 1) || !std::isfinite(feature_margin)) {
    return Status::Error("fused identification: feature_margin must be finite and >= 1");
  }
  if (!(moment_margin >= 1)) {
    return Status::Error("fused identification: moment_margin must be >= 1");
  }
  return Status::Ok();
}

FusedIdentification FuseIdentification(const std::vector<MomentMatch>& ranked,
                                        const FeatureMatch& features,
                                        const FusedIdentificationOptions& o) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  FusedIdentification r;
  const bool moments = !ranked.empty() && ranked.front().found();
  if (moments && ranked.size() > 1) {
    const double d0 = ranked[0].distance, d1 = ranked[1].distance;
    r.moment_margin = d0 > 0 ? d1 / d0 : (d1 > 0 ? kInf : 1.0);
  }
  if (features.found()) {
    r.feature_matches = features.matches;
    r.feature_margin = features.other_matches > 0
                           ? static_cast<double>(features.matches) / features.other_matches
                           : kInf;
  }
  if (!moments && !features.found()) return r;
  if (!features.found()) {
    r.object_index = ranked.front().object_index;
    r.source = IdentificationSource::kMoments;
    return r;
  }
  if (!moments) {
    r.object_index = features.object_index;
    r.source = IdentificationSource::kFeatures;
    return r;
  }
  if (ranked.front().object_index == features.object_index) {
    r.object_index = features.object_index;
    r.source = IdentificationSource::kBoth;
    return r;
  }
  const bool features_sure =
      features.matches >= o.min_matches && r.feature_margin >= o.feature_margin;
  const bool moments_sure = r.moment_margin >= o.moment_margin;
  if (features_sure && !moments_sure) {
    r.object_index = features.object_index;
    r.source = IdentificationSource::kFeatures;
  } else {
    r.object_index = ranked.front().object_index;
    r.source = IdentificationSource::kMoments;
  }
  return r;
}

}  // namespace uavtb::perception
