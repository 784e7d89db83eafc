// Range-from-size bias of detector + tracker on anti-aliased (area-sampled)
// silhouettes of known span, 10-40 m, at random sub-pixel positions, against
// the bright horizon sky, the blue upper sky and the ground.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/flight_scenario.h"
#include "support/synthetic_scene.h"
#include "uavtb/core/rng.h"
#include "uavtb/perception/detect/detector.h"
#include "uavtb/perception/track/leader_tracker.h"

namespace uavtb::perception {
namespace {

constexpr int kHorizon = 250;

enum class Shape { kDisc, kQuad };

// Mean relative depth error per range; returns the worst |mean| over ranges.
double WorstMeanBias(Shape shape, double v_centre, const char* label) {
  const render::CameraModel cam = testing::FollowerCamera();
  const cv::Mat backdrop = testing::SkyGroundImage(cam.width(), cam.height(), kHorizon);
  const LeaderTrackerOptions tracker_opt;
  auto detector = CreateColorBlobDetector({});
  Rng rng(11, "test.range_bias", label);
  double worst = 0;
  std::printf("%-22s", label);
  for (double range_m = 10; range_m <= 40.01; range_m += 5) {
    const double span_px = cam.fx() * tracker_opt.leader_span_m / range_m;
    constexpr int kTrials = 40;
    double sum = 0;
    for (int i = 0; i < kTrials; ++i) {
      render::Frame frame;
      frame.camera_model = cam;
      frame.image = backdrop.clone();
      const Vec2 centre(320 + rng.Uniform(-0.5, 0.5), v_centre + rng.Uniform(-0.5, 0.5));
      if (shape == Shape::kDisc) {
        testing::PaintDisc(frame.image, centre, span_px);
      } else {
        testing::PaintQuadFromBehind(frame.image, centre, span_px);
      }
      const Detections dets = detector->Detect(frame);
      EXPECT_EQ(dets.size(), 1u) << label << " at " << range_m << " m";
      if (dets.empty()) return 1.0;
      LeaderTracker tracker(tracker_opt);
      const LeaderEstimate est = tracker.Update(dets, cam, VehicleState{}, 0);
      sum += est.p_cam.z() / range_m - 1.0;
    }
    const double mean = sum / kTrials;
    std::printf(" %+5.1f%%", 100 * mean);
    worst = std::max(worst, std::abs(mean));
  }
  std::printf("\n");
  return worst;
}

TEST(RangeBiasTest, UnderThreePercentFromTenToFortyMetresAgainstSky) {
  std::printf("mean depth error at 10 15 20 25 30 35 40 m:\n");
  EXPECT_LT(WorstMeanBias(Shape::kDisc, kHorizon - 30, "disc, horizon sky"), 0.03);
  EXPECT_LT(WorstMeanBias(Shape::kDisc, 60, "disc, blue sky"), 0.03);
  EXPECT_LT(WorstMeanBias(Shape::kQuad, kHorizon - 30, "quad, horizon sky"), 0.03);
  EXPECT_LT(WorstMeanBias(Shape::kQuad, 60, "quad, blue sky"), 0.03);
}

// The synthetic ground is a hard case: checker squares of strongly different
// colours right behind a 6 px blob (the scenario's ground, seen near the
// horizon, is mip-mapped and hazy). A guard, not the accuracy target.
TEST(RangeBiasTest, BoundedAgainstCheckeredGround) {
  EXPECT_LT(WorstMeanBias(Shape::kDisc, kHorizon + 80, "disc, ground"), 0.08);
  EXPECT_LT(WorstMeanBias(Shape::kQuad, kHorizon + 80, "quad, ground"), 0.08);
}

}  // namespace
}  // namespace uavtb::perception
