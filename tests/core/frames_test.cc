#include "uavtb/core/frames.h"

#include <gtest/gtest.h>

namespace uavtb {
namespace {

TEST(FramesTest, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5 - 4 * kPi), 0.5, 1e-12);
}

TEST(FramesTest, RpyRoundTrip) {
  const Vec3 rpy(0.1, -0.3, 2.5);
  const Vec3 back = RpyFromQuat(QuatFromRpy(rpy.x(), rpy.y(), rpy.z()));
  EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-12);
  EXPECT_NEAR(YawOf(QuatFromRpy(0.2, 0.1, -1.0)), -1.0, 1e-12);
}

TEST(FramesTest, PitchUpRaisesNose) {
  // Positive pitch about body y (left) turns the forward axis downwards in ZYX
  // with z up; record the convention so later code does not guess.
  const Vec3 fwd = QuatFromRpy(0, DegToRad(10), 0) * Vec3::UnitX();
  EXPECT_LT(fwd.z(), 0.0);
}

}  // namespace
}  // namespace uavtb
