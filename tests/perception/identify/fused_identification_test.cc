// The ZM + SIFT confidence rule: agreement, each method's confident answer
// where the other is unsure, and the fallbacks when one finds nothing.
#include "uavtb/perception/identify/fused_identification.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavtb::perception {
namespace {

// Moments naming `first` at distance d0 and `second` at d1.
std::vector<MomentMatch> Moments(int first, double d0, int second, double d1) {
  return {{first, 0, 0, d0}, {second, 0, 1, d1}};
}

FeatureMatch Features(int object, int matches, int other) {
  FeatureMatch f;
  f.object_index = object;
  f.matches = matches;
  f.other_matches = other;
  return f;
}

TEST(FusedIdentification, AgreementIsTakenAndTheMarginsAreReported) {
  const FusedIdentification r = FuseIdentification(Moments(3, 1.0, 4, 1.2), Features(3, 20, 5));
  EXPECT_EQ(r.object_index, 3);
  EXPECT_EQ(r.source, IdentificationSource::kBoth);
  EXPECT_DOUBLE_EQ(r.moment_margin, 1.2);
  EXPECT_DOUBLE_EQ(r.feature_margin, 4.0);
  EXPECT_EQ(r.feature_matches, 20);
}

TEST(FusedIdentification, ConfidentFeaturesOverruleUnsureMoments) {
  // An occluded silhouette: ZM's first two classes nearly tie, SIFT is sure.
  const FusedIdentification r = FuseIdentification(Moments(1, 1.0, 2, 1.1), Features(2, 40, 10));
  EXPECT_EQ(r.object_index, 2);
  EXPECT_EQ(r.source, IdentificationSource::kFeatures);
}

TEST(FusedIdentification, ConfidentMomentsKeepTheirAnswer) {
  // A small, blurred view: ZM is sure, SIFT's answer has more matches than
  // the rule asks for but a wide margin all the same.
  const FusedIdentification r = FuseIdentification(Moments(1, 1.0, 2, 5.0), Features(2, 40, 10));
  EXPECT_EQ(r.object_index, 1);
  EXPECT_EQ(r.source, IdentificationSource::kMoments);
}

TEST(FusedIdentification, UnsureFeaturesLeaveTheMomentsAnswer) {
  FusedIdentificationOptions o;
  // Too few matches.
  EXPECT_EQ(FuseIdentification(Moments(1, 1.0, 2, 1.1), Features(2, o.min_matches - 1, 0), o)
                .object_index,
            1);
  // Enough matches, but another class has nearly as many.
  EXPECT_EQ(FuseIdentification(Moments(1, 1.0, 2, 1.1), Features(2, 40, 35), o).object_index, 1);
  // Just confident enough on both counts.
  EXPECT_EQ(
      FuseIdentification(Moments(1, 1.0, 2, 1.1), Features(2, 26, 20), o).object_index,
      2);  // 26 / 20 = 1.3
}

TEST(FusedIdentification, OneMethodAloneAndNeither) {
  const FusedIdentification only_moments = FuseIdentification(Moments(5, 1, 6, 2), FeatureMatch{});
  EXPECT_EQ(only_moments.object_index, 5);
  EXPECT_EQ(only_moments.source, IdentificationSource::kMoments);
  const FusedIdentification only_features = FuseIdentification({}, Features(7, 3, 0));
  EXPECT_EQ(only_features.object_index, 7);
  EXPECT_EQ(only_features.source, IdentificationSource::kFeatures);
  EXPECT_TRUE(std::isinf(only_features.feature_margin));  // no other class matched
  const FusedIdentification neither = FuseIdentification({}, FeatureMatch{});
  EXPECT_FALSE(neither.found());
  EXPECT_EQ(neither.source, IdentificationSource::kNone);
  // One object in the database: the moments' margin is infinite.
  EXPECT_TRUE(std::isinf(FuseIdentification({{0, 0, 0, 1.0}}, FeatureMatch{}).moment_margin));
}

TEST(FusedIdentification, OptionsAreValidated) {
  EXPECT_TRUE(FusedIdentificationOptions{}.Validate().ok());
  FusedIdentificationOptions o;
  o.min_matches = 0;
  EXPECT_FALSE(o.Validate().ok());
  o = {};
  o.feature_margin = 0.5;
  EXPECT_FALSE(o.Validate().ok());
  o = {};
  o.moment_margin = std::nan("");
  EXPECT_FALSE(o.Validate().ok());
}

}  // namespace
}  // namespace uavtb::perception
