// Identification that survives partial silhouettes: the moment nearest
// neighbour (MomentIdentifier, the shape of the whole silhouette) fused with
// local-feature matching (FeatureIdentifier, which needs only part of the
// object) by a confidence rule.
//
// Mandava, Regentova & Selvaraj ("Real-time on-board object tracking for
// cooperative flight control") compare the two and find moments best under
// scale, noise and blur but only 57.5 % correct under occlusion, where SIFT
// keeps 100 %; the two fail in different places, so each answers where it is
// sure:
//   - both name the same object: that object;
//   - they differ: the features' object when their answer is confident
//     (kept matches >= min_matches and >= feature_margin times the most with
//     any other object) and the moments' is not (the nearest other object's
//     distance < moment_margin times the nearest's); otherwise the moments'.
// A silhouette that lost a wing to an occluder matches a wrong object's whole
// silhouette by a thin margin, while the visible part still carries most of
// its features; a small or blurred view carries few features, which is where
// the moments stay in charge.
#pragma once

#include <limits>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/perception/identify/feature_identifier.h"
#include "uavtb/perception/identify/moment_identifier.h"

namespace uavtb::perception {

struct FusedIdentificationOptions {
  // Calibrated on Database-3 queries of eval-leader's seed 2 (docs/leader.md),
  // the tables are reported on seed 1.
  // There, where ZM was wrong and SIFT right (194 of 300 occlusion queries),
  // ZM's margin was under 1.4 and SIFT's over 1.46 in nine cases of ten;
  // where ZM was right and SIFT wrong (233, mostly small or noisy views),
  // ZM's margin was over 3.4 and SIFT's under 1.18 in nine of ten.
  int min_matches = 8;
  double feature_margin = 1.3;
  double moment_margin = 2.0;
  Status Validate() const;
};

enum class IdentificationSource { kNone, kMoments, kFeatures, kBoth };

struct FusedIdentification {
  int object_index = -1;  // -1: neither method found anything
  IdentificationSource source = IdentificationSource::kNone;
  // The confidences the rule read: the second object's moment distance over
  // the first's (infinity with one object), and the features' kept matches
  // over the most with another object (infinity when that is 0).
  double moment_margin = std::numeric_limits<double>::infinity();
  double feature_margin = std::numeric_limits<double>::infinity();
  int feature_matches = 0;
  bool found() const { return object_index >= 0; }
};

// `ranked` as MomentIdentifier::Rank gives it (empty: no moment answer);
// `features` as FeatureIdentifier::Identify does (not found: none).
FusedIdentification FuseIdentification(const std::vector<MomentMatch>& ranked,
                                        const FeatureMatch& features,
                                        const FusedIdentificationOptions& options = {});

}  // namespace uavtb::perception
