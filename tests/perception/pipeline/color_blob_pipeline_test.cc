#include <gtest/gtest.h>

#include "support/flight_scenario.h"
#include "support/synthetic_scene.h"
#include "uavtb/perception/pipeline/pipeline.h"

namespace uavtb::perception {
namespace {

constexpr Tick kFramePeriod = 66'000;

// A hovering follower filming a hovering leader 20 m ahead; from t1 to t2 the
// camera is blacked out (all-zero frames), as the scenario's blackout event does.
class BlackoutTest : public ::testing::Test {
 protected:
  render::Frame FrameAt(Tick t, bool black) const {
    render::Frame f;
    f.stamp = t;
    f.camera = "follower/nose";
    f.camera_model = cam_;
    if (black) {
      f.image = cv::Mat::zeros(cam_.height(), cam_.width(), CV_8UC3);
      return f;
    }
    f.image = testing::SkyGroundImage(cam_.width(), cam_.height(), 300);
    const Vec4 ext = *testing::ProjectedExtent(leader_, cam_, ego_);
    testing::PaintQuadFromBehind(f.image, Vec2(0.5 * (ext[0] + ext[2]), 0.5 * (ext[1] + ext[3])),
                                 ext[2] - ext[0]);
    return f;
  }

  render::CameraModel cam_ = testing::FollowerCamera();
  VehicleState ego_ = [] {
    VehicleState s;
    s.p_world = Vec3(0, 0, 30);
    return s;
  }();
  testing::LeaderTruth leader_{Vec3(20, 0.5, 30.3), Vec3::Zero(), 0.0};
};

TEST_F(BlackoutTest, TrackedThenCoastingThenLostThenReacquired) {
  ColorBlobPipelineOptions opt;
  ASSERT_TRUE(opt.Validate().ok());
  auto pipeline = CreateColorBlobPipeline(opt);
  const Tick t1 = 30 * kFramePeriod, t2 = 60 * kFramePeriod;
  Tick last_tracked = -1, first_lost = -1;
  for (Tick t = 0; t < 80 * kFramePeriod; t += kFramePeriod) {
    const bool black = t >= t1 && t < t2;
    const LeaderEstimate est = pipeline->ProcessFrame(FrameAt(t, black), ego_);
    EXPECT_EQ(est.stamp, t);
    if (!black) {
      EXPECT_EQ(est.state, TrackState::kTracked) << ToSeconds(t);
      EXPECT_EQ(pipeline->last_detections().size(), 1u);
      if (t < t1) last_tracked = t;
      if (t > 5 * kFramePeriod) {
        EXPECT_LT((est.p_world - leader_.p_world).norm(), 1.0) << ToSeconds(t);
      }
      continue;
    }
    EXPECT_TRUE(pipeline->last_detections().empty());
    EXPECT_FALSE(est.has_measurement);
    if (t - last_tracked <= FromSeconds(opt.tracker.coast_s)) {
      EXPECT_EQ(est.state, TrackState::kCoasting) << ToSeconds(t);
    } else {
      EXPECT_EQ(est.state, TrackState::kLost) << ToSeconds(t);
      if (first_lost < 0) first_lost = t;
    }
  }
  // Lost on the first frame more than coast_s after the last detection.
  EXPECT_EQ(first_lost, last_tracked + 16 * kFramePeriod);
}

TEST_F(BlackoutTest, DroppedFrameCoasts) {
  auto pipeline = CreateColorBlobPipeline({});
  pipeline->ProcessFrame(FrameAt(0, false), ego_);
  render::Frame dropped = FrameAt(kFramePeriod, false);
  dropped.valid = false;
  EXPECT_EQ(pipeline->ProcessFrame(dropped, ego_).state, TrackState::kCoasting);
}

TEST(ColorBlobPipelineOptionsTest, ValidateChecksBothStages) {
  ColorBlobPipelineOptions opt;
  opt.detector.min_area_px = 0;
  EXPECT_NE(opt.Validate().message().find("min_area_px"), std::string::npos);
  opt = {};
  opt.tracker.accel_sigma = -1;
  EXPECT_NE(opt.Validate().message().find("accel_sigma"), std::string::npos);
}

}  // namespace
}  // namespace uavtb::perception
