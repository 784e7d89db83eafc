// SIFT / ASIFT identification: a textured image found among others after
// rotation and scaling (and, for ASIFT, a strong tilt), the same counts on a
// second run, and bad input.
#include "uavtb/perception/identify/feature_identifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "support/leader_shapes.h"

namespace uavtb::perception {
namespace {

constexpr int kSize = 160;
constexpr int kImages = 3;

std::unique_ptr<FeatureIdentifier> Database(FeatureKind kind) {
  FeatureIdentifierOptions options;
  options.kind = kind;
  auto id = std::move(CreateFeatureIdentifier(options)).value();
  for (int k = 0; k < kImages; ++k) {
    EXPECT_TRUE(id->Add(10 + k, test::Texture(kSize, 100 + k)).ok());
  }
  return id;
}

// The image warped by `m` (2 x 3) onto a mid-grey canvas of the same size.
cv::Mat Warp(const cv::Mat& image, const cv::Mat& m) {
  cv::Mat out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(128));
  return out;
}

cv::Mat RotatedScaled(const cv::Mat& image, double angle_deg, double scale) {
  return Warp(image,
              cv::getRotationMatrix2D(cv::Point2f(kSize / 2.0f, kSize / 2.0f), angle_deg, scale));
}

// Squeezed to half its width about the centre, then turned 40 deg: an
// affine view with tilt 2, where SIFT's descriptors (similarity invariant)
// lose most of their matches and ASIFT's simulated tilts recover them.
cv::Mat Tilted(const cv::Mat& image) {
  cv::Mat squeeze = (cv::Mat_<double>(2, 3) << 0.5, 0, kSize / 4.0, 0, 1, 0);
  return RotatedScaled(Warp(image, squeeze), 40, 1.0);
}

void ExpectIdentifies(const FeatureMatch& m, int object) {
  ASSERT_TRUE(m.found());
  EXPECT_EQ(m.object_index, 10 + object);
  EXPECT_EQ(m.entry, static_cast<size_t>(object));
  ASSERT_EQ(m.matches_per_entry.size(), static_cast<size_t>(kImages));
  int other = 0;
  for (int k = 0; k < kImages; ++k) {
    if (k == object) continue;
    EXPECT_GT(m.matches, 3 * m.matches_per_entry[k]) << "image " << k;
    other = std::max(other, m.matches_per_entry[k]);  // every image is its own object
  }
  EXPECT_EQ(m.other_matches, other);
}

TEST(FeatureIdentifier, SiftFindsTheImageAfterRotationAndScale) {
  const auto id = Database(FeatureKind::kSift);
  for (int k = 0; k < kImages; ++k) EXPECT_GT(id->FeatureCount(k), 20) << "image " << k;
  ExpectIdentifies(id->Identify(RotatedScaled(test::Texture(kSize, 101), 35, 0.8)), 1);
  ExpectIdentifies(id->Identify(RotatedScaled(test::Texture(kSize, 102), -120, 1.2)), 2);
}

// Kept matches with the right image over the most with any other.
double Margin(const FeatureMatch& m) {
  int other = 1;
  for (size_t k = 0; k < m.matches_per_entry.size(); ++k) {
    if (k != m.entry) other = std::max(other, m.matches_per_entry[k]);
  }
  return static_cast<double>(m.matches) / other;
}

// On the tilted view ASIFT's margin is several times SIFT's (measured: 738
// matches against at most 59 elsewhere, SIFT 26 against 10).
TEST(FeatureIdentifier, AsiftFindsTheImageAfterRotationScaleAndTilt) {
  const auto asift = Database(FeatureKind::kAsift);
  ExpectIdentifies(asift->Identify(RotatedScaled(test::Texture(kSize, 100), 35, 0.8)), 0);
  const cv::Mat tilted = Tilted(test::Texture(kSize, 102));
  const FeatureMatch by_asift = asift->Identify(tilted);
  ExpectIdentifies(by_asift, 2);
  const FeatureMatch by_sift = Database(FeatureKind::kSift)->Identify(tilted);
  EXPECT_GT(Margin(by_asift), 2 * Margin(by_sift));
}

TEST(FeatureIdentifier, CountsAreTheSameOnEveryRun) {
  const cv::Mat query = RotatedScaled(test::Texture(kSize, 101), 35, 0.8);
  const FeatureMatch first = Database(FeatureKind::kSift)->Identify(query);
  const FeatureMatch second = Database(FeatureKind::kSift)->Identify(query);
  EXPECT_EQ(first.matches_per_entry, second.matches_per_entry);
  EXPECT_GT(first.matches, 0);
}

TEST(FeatureIdentifier, ColourImagesAreConvertedToGrey) {
  const auto id = Database(FeatureKind::kSift);
  cv::Mat colour;
  cv::cvtColor(RotatedScaled(test::Texture(kSize, 100), 10, 1.0), colour, cv::COLOR_GRAY2BGR);
  ExpectIdentifies(id->Identify(colour), 0);
}

TEST(FeatureIdentifier, NothingToFindAndBadInput) {
  FeatureIdentifierOptions options;
  auto id = std::move(CreateFeatureIdentifier(options)).value();
  const cv::Mat texture = test::Texture(kSize, 100);
  EXPECT_FALSE(id->Identify(texture).found());  // empty database
  EXPECT_FALSE(id->Add(-1, texture).ok());
  EXPECT_FALSE(id->Add(0, cv::Mat()).ok());
  EXPECT_FALSE(id->Add(0, cv::Mat(kSize, kSize, CV_32F, cv::Scalar(0))).ok());
  EXPECT_FALSE(id->Add(0, cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(90))).ok());  // featureless
  ASSERT_TRUE(id->Add(0, texture).ok());
  EXPECT_EQ(id->size(), 1u);
  EXPECT_EQ(id->FeatureCount(1), 0);
  EXPECT_FALSE(id->Identify(cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(90))).found());

  options.ratio = 1.5;
  EXPECT_FALSE(CreateFeatureIdentifier(options).ok());
  options.ratio = 0.8;
  options.kind = FeatureKind::kAsift;
  options.max_tilt = -1;
  EXPECT_FALSE(CreateFeatureIdentifier(options).ok());
}

}  // namespace
}  // namespace uavtb::perception
