// Moment-vector identification: Hu root scaling (known answers and
// invariance), database masks finding their own entries, and nearest
// neighbours among plan-view shapes under rotation, scale and edge noise.
#include "uavtb/perception/identify/moment_identifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "support/leader_shapes.h"

namespace uavtb::perception {
namespace {

using test::DrawShape;
using test::Shape;

constexpr MomentKind kAllKinds[] = {MomentKind::kHu, MomentKind::kComplexRadial,
                                    MomentKind::kZernike};

MomentSignature Signature(MomentKind kind, HuScaling scaling = HuScaling::kRoot) {
  MomentSignatureOptions options;
  options.kind = kind;
  options.hu_scaling = scaling;
  return MomentSignature::Create(options).value();
}

std::unique_ptr<MomentIdentifier> Identifier(MomentKind kind) {
  MomentIdentifierOptions options;
  options.signature.kind = kind;
  return std::move(CreateMomentIdentifier(options)).value();
}

double Norm(const std::vector<double>& v) {
  return SignatureDistance(v, std::vector<double>(v.size()));
}

// An ellipse with semi-axes a, b has eta20 = a / (4 pi b), eta02 = b / (4 pi a),
// eta11 = 0 and no third-order moments, so the root-scaled signature is
// (a/b + b/a) / 4pi, |a/b - b/a| / 4pi, then zeros. cv::ellipse fills the
// pixels on its outline too, so the digital ellipse's semi-axes are half a
// pixel longer than the ones it is given.
TEST(MomentSignature, HuRootScalingOfAnEllipseHasTheClosedForm) {
  cv::Mat mask = cv::Mat::zeros(400, 400, CV_8UC1);
  cv::ellipse(mask, cv::Point(200, 200), cv::Size(150, 50), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  const double a = 150.5, b = 50.5;
  const std::vector<double> h = Signature(MomentKind::kHu).Compute(mask);
  ASSERT_EQ(h.size(), 7u);
  EXPECT_NEAR(h[0], (a / b + b / a) / (4 * std::numbers::pi), 1e-3 * h[0]);
  EXPECT_NEAR(h[1], (a / b - b / a) / (4 * std::numbers::pi), 1e-3 * h[1]);
  for (int k = 2; k < 7; ++k) EXPECT_LT(std::abs(h[k]), 1e-2 * h[1]) << "h" << k + 1;

  const std::vector<double> raw = Signature(MomentKind::kHu, HuScaling::kNone).Compute(mask);
  EXPECT_NEAR(raw[1], h[1] * h[1], 1e-12);
  EXPECT_NEAR(raw[4], std::copysign(std::pow(h[4], 4.0), h[4]), 1e-15);
}

// Root scaling keeps the Hu signature of a binary silhouette within a few
// per cent of its norm under rotation and scale (3.5 % measured: the outline
// of a binary mask moves by up to half a pixel), while the other shapes lie
// at 45 % and more.
TEST(MomentSignature, HuIsInvariantUnderRotationAndScale) {
  const MomentSignature hu = Signature(MomentKind::kHu);
  const cv::Mat reference = DrawShape(Shape::kAirliner, 400, 200);
  const std::vector<double> h0 = hu.Compute(reference);
  double nearest_other = 1e9;
  for (const Shape other : {Shape::kDelta, Shape::kQuadrotor, Shape::kEllipse}) {
    nearest_other =
        std::min(nearest_other, SignatureDistance(h0, hu.Compute(DrawShape(other, 400, 200))));
  }
  for (const double angle : {17.0, 45.0, 103.0, 200.0, 311.0}) {
    for (const double scale : {0.6, 1.0, 1.5}) {
      const std::vector<double> h = hu.Compute(test::RotateScale(reference, angle, scale));
      const double d = SignatureDistance(h, h0);
      EXPECT_LT(d, 0.05 * Norm(h0)) << angle << " deg, x" << scale;
      EXPECT_LT(d, 0.1 * nearest_other) << angle << " deg, x" << scale;
      EXPECT_NEAR(h[0], h0[0], 1e-2 * h0[0]);
    }
  }
}

TEST(MomentIdentifier, DatabaseMasksReturnTheirOwnEntries) {
  for (const MomentKind kind : kAllKinds) {
    const auto id = Identifier(kind);
    int object = 0;
    for (const Shape shape : test::kAllShapes) {
      for (int view = 0; view < 3; ++view) {
        ASSERT_TRUE(
            id->Add(object, view,
                    test::RotateScale(DrawShape(shape, 240, 150), 25.0 * view, 1.0 - 0.15 * view))
                .ok());
      }
      ++object;
    }
    object = 0;
    for (const Shape shape : test::kAllShapes) {
      for (int view = 0; view < 3; ++view) {
        const MomentMatch m = id->Identify(
            test::RotateScale(DrawShape(shape, 240, 150), 25.0 * view, 1.0 - 0.15 * view));
        ASSERT_TRUE(m.found());
        EXPECT_EQ(m.object_index, object);
        EXPECT_EQ(m.view, view);
        EXPECT_EQ(m.entry, static_cast<size_t>(object * 3 + view));
        EXPECT_EQ(m.distance, 0.0);
      }
      ++object;
    }
  }
}

// One upright view per shape in the database; queries rotated, scaled and
// with 30 % of the pixels in a 1 px band around the outline flipped.
TEST(MomentIdentifier, NearestNeighbourPicksTheShapeUnderNoise) {
  Rng rng(21, "test.leader", "edge_noise");
  for (const MomentKind kind : kAllKinds) {
    const auto id = Identifier(kind);
    int object = 0;
    for (const Shape shape : test::kAllShapes) {
      ASSERT_TRUE(id->Add(object++, 0, DrawShape(shape, 320, 200)).ok());
    }
    object = 0;
    for (const Shape shape : test::kAllShapes) {
      for (const double angle : {30.0, 75.0, 160.0, 250.0}) {
        const cv::Mat query =
            test::EdgeNoise(test::RotateScale(DrawShape(shape, 320, 200), angle, 0.7), 1, 0.3, rng);
        const MomentMatch m = id->Identify(query);
        EXPECT_EQ(m.object_index, object)
            << "kind " << static_cast<int>(kind) << ", shape " << object << ", " << angle << " deg";
      }
      ++object;
    }
  }
}

// Rank gives one match per object, nearest first; its first is Identify's
// answer, and each object's match is that object's nearest entry.
TEST(MomentIdentifier, RankListsEachObjectsNearestEntryNearestFirst) {
  const auto id = Identifier(MomentKind::kZernike);
  int object = 0;
  for (const Shape shape : test::kAllShapes) {
    for (int view = 0; view < 3; ++view) {
      ASSERT_TRUE(id->Add(object, view, test::RotateScale(DrawShape(shape, 240, 150), 25.0 * view,
                                                          1.0 - 0.15 * view))
                      .ok());
    }
    ++object;
  }
  const cv::Mat query = test::RotateScale(DrawShape(Shape::kDelta, 240, 150), 40, 0.8);
  const std::vector<MomentMatch> ranked = id->Rank(query);
  ASSERT_EQ(ranked.size(), std::size(test::kAllShapes));
  const MomentMatch first = id->Identify(query);
  EXPECT_EQ(ranked[0].object_index, first.object_index);
  EXPECT_EQ(ranked[0].entry, first.entry);
  EXPECT_EQ(ranked[0].distance, first.distance);
  const std::vector<double> q = id->signature().Compute(query);
  std::vector<bool> seen(ranked.size(), false);
  for (size_t k = 0; k < ranked.size(); ++k) {
    if (k > 0) {
      EXPECT_LE(ranked[k - 1].distance, ranked[k].distance);
    }
    const int o = ranked[k].object_index;
    ASSERT_GE(o, 0);
    EXPECT_FALSE(seen[o]) << "object " << o << " twice";
    seen[o] = true;
    double nearest = 1e300;
    for (const MomentEntry& e : id->entries()) {
      if (e.object_index == o) nearest = std::min(nearest, SignatureDistance(q, e.signature));
    }
    EXPECT_DOUBLE_EQ(ranked[k].distance, nearest) << "object " << o;
  }
  EXPECT_TRUE(id->Rank(cv::Mat()).empty());
}

TEST(MomentIdentifier, NothingToFindAndBadInput) {
  const auto id = Identifier(MomentKind::kZernike);
  const cv::Mat shape = DrawShape(Shape::kDelta, 160, 100);
  EXPECT_FALSE(id->Identify(shape).found());  // empty database
  EXPECT_FALSE(id->Add(-1, 0, shape).ok());
  EXPECT_FALSE(id->Add(0, 0, cv::Mat::zeros(50, 50, CV_8UC1)).ok());
  cv::Mat one_pixel = cv::Mat::zeros(50, 50, CV_8UC1);
  one_pixel.at<uint8_t>(20, 30) = 255;
  EXPECT_FALSE(id->Add(0, 0, one_pixel).ok());
  cv::Mat colour;
  cv::cvtColor(shape, colour, cv::COLOR_GRAY2BGR);
  EXPECT_FALSE(id->Add(0, 0, colour).ok());
  ASSERT_TRUE(id->Add(0, 0, shape).ok());
  EXPECT_FALSE(id->Identify(cv::Mat()).found());
  EXPECT_EQ(id->entries().size(), 1u);
  EXPECT_EQ(id->entries()[0].signature.size(), id->signature().size());
  EXPECT_EQ(id->signature().size(), 36u);

  MomentIdentifierOptions bad;
  bad.signature.vector.zernike.max_order = 30;
  EXPECT_FALSE(CreateMomentIdentifier(bad).ok());
}

}  // namespace
}  // namespace uavtb::perception
