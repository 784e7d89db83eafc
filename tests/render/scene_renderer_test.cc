// SceneRenderer on a tiny MJCF scene: a camera rig (the carrier), a small red
// ball, a blue plate and a red screen on mocap bodies, over a grey ground.
#include "scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "mj_test_util.h"
#include "uavtb/core/frames.h"

namespace uavtb::render::internal {
namespace {

using testing::LoadModelFromString;

constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <statistic extent="2" center="0 0 0"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <asset>
    <material name="red" rgba="1 0 0 1" specular="0" shininess="0"/>
    <material name="blue" rgba="0 0 1 1" specular="0" shininess="0"/>
    <material name="grey" rgba="0.5 0.5 0.5 1" specular="0"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 10" dir="0 0 -1" castshadow="false"/>
    <geom name="ground" type="plane" size="50 50 1" pos="0 0 -3" material="grey"/>
    <body name="rig" mocap="true">
      <camera name="rig/cam" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
      <geom name="rig/hull" type="box" size="0.05 0.05 0.05" pos="-0.2 0 0" rgba="0 1 0 1"/>
    </body>
    <body name="ball" mocap="true">
      <geom name="ball" type="sphere" size="0.08" material="red"/>
    </body>
    <body name="plate" mocap="true">
      <geom name="plate" type="box" size="0.01 0.5 0.5" material="blue"/>
    </body>
    <body name="screen" mocap="true">
      <geom name="screen" type="box" size="0.01 0.5 1" material="red"/>
    </body>
  </worldbody>
</mujoco>
)";

constexpr int kRig = 1, kBall = 2, kPlate = 3, kScreen = 4;  // label ids
const Vec3 kParked(0, 0, 200);                               // out of every view the tests use

class SceneRendererTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    std::string error;
    model_ = LoadModelFromString(kSceneXml, &error);
    ASSERT_TRUE(model_) << error;
    data_.reset(mj_makeData(model_.get()));
    objects_ = {Object("rig", kRig, "vehicle"), Object("ball", kBall, "actor"),
                Object("plate", kPlate, "actor"), Object("screen", kScreen, "actor")};
    StatusOr<std::unique_ptr<SceneRenderer>> renderer =
        SceneRenderer::Create(model_.get(), objects_);
    ASSERT_TRUE(renderer.ok()) << renderer.status().message();
    renderer_ = std::move(renderer).value();
    visible_.assign(objects_.size(), true);
    view_.cam_id = mj_name2id(model_.get(), mjOBJ_CAMERA, "rig/cam");
    view_.width = 640;
    view_.height = 480;
    view_.carrier_label_id = kRig;
    ASSERT_GE(view_.cam_id, 0);
    for (const char* name : {"ball", "plate", "screen"}) Place(name, kParked);
  }

  sim::ObjectInfo Object(const char* body, int label_id, const char* kind) const {
    sim::ObjectInfo info;
    info.label_id = label_id;
    info.name = body;
    info.kind = kind;
    info.body_id = mj_name2id(model_.get(), mjOBJ_BODY, body);
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_bodyid[g] == info.body_id) info.geom_ids.push_back(g);
    }
    return info;
  }

  void Place(const char* body, const Vec3& p_world, const Quat& q_world = Quat::Identity()) {
    const int mocap = model_->body_mocapid[mj_name2id(model_.get(), mjOBJ_BODY, body)];
    for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * mocap + i] = p_world[i];
    data_->mocap_quat[4 * mocap + 0] = q_world.w();
    data_->mocap_quat[4 * mocap + 1] = q_world.x();
    data_->mocap_quat[4 * mocap + 2] = q_world.y();
    data_->mocap_quat[4 * mocap + 3] = q_world.z();
  }

  // Poses the rig and mounts the camera with MountRotation(rpy_deg): the
  // MuJoCo camera quaternion is R_body_cvcam * diag(1, -1, -1).
  void SetRig(const Vec3& p_world_body, const Quat& q_world_body, const Vec3& rpy_deg) {
    Place("rig", p_world_body, q_world_body);
    const Quat q_body_mjcam(MountRotation(rpy_deg) * Vec3(1, -1, -1).asDiagonal());
    double* q = model_->cam_quat + 4 * view_.cam_id;
    q[0] = q_body_mjcam.w();
    q[1] = q_body_mjcam.x();
    q[2] = q_body_mjcam.y();
    q[3] = q_body_mjcam.z();
    R_world_cam_ = q_world_body.toRotationMatrix() * MountRotation(rpy_deg);
    p_world_cam_ = p_world_body;  // camera at the rig's origin
  }

  Vec3 WorldFromCam(const Vec3& p_cam) const { return p_world_cam_ + R_world_cam_ * p_cam; }

  Status Render(const RenderRequest& request, GroundTruth* truth) {
    mj_forward(model_.get(), data_.get());
    return renderer_->Render(data_.get(), view_, visible_, request, &bgr_, truth, &timings_);
  }

  static RenderRequest Everything() {
    RenderRequest request;
    request.depth = request.segmentation = request.labels = request.visibility = true;
    return request;
  }

  static const ObjectLabel* Find(const GroundTruth& truth, int label_id) {
    for (const ObjectLabel& label : truth.labels) {
      if (label.label_id == label_id) return &label;
    }
    return nullptr;
  }

  // Centroid (u, v) of the pixels of one label.
  static Vec2 Centroid(const cv::Mat& object_id, int label_id, int* count) {
    Vec2 sum = Vec2::Zero();
    *count = 0;
    for (int v = 0; v < object_id.rows; ++v) {
      for (int u = 0; u < object_id.cols; ++u) {
        if (object_id.at<std::uint16_t>(v, u) == label_id) {
          sum += Vec2(u, v);
          ++*count;
        }
      }
    }
    return *count > 0 ? Vec2(sum / *count) : sum;
  }

  CameraModel Camera() const { return renderer_->Intrinsics(view_.cam_id, 640, 480); }

  testing::ModelPtr model_;
  testing::DataPtr data_;
  std::vector<sim::ObjectInfo> objects_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::vector<bool> visible_;
  CameraView view_;
  Mat3 R_world_cam_ = MountRotation(Vec3::Zero());
  Vec3 p_world_cam_ = Vec3::Zero();
  cv::Mat bgr_;
  RenderTimings timings_;
};

TEST_F(SceneRendererTest, MjcfCameraMatchesZeroMount) {
  // xyaxes="0 -1 0 0 0 1" is the zero mount of sim::CameraMount.
  const double* q = model_->cam_quat + 4 * view_.cam_id;
  const Mat3 R_body_mjcam = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
  EXPECT_NEAR((R_body_mjcam * Vec3(1, -1, -1).asDiagonal() - MountRotation(Vec3::Zero())).norm(),
              0.0, 1e-9);
}

TEST_F(SceneRendererTest, ImageIsTopDownWithLeftOnTheLeft) {
  // MJCF camera as written: looks along world +x. A ball up and to the left.
  Place("ball", Vec3(4.0, 0.6, 0.5));
  GroundTruth truth;
  RenderRequest request;
  request.segmentation = true;
  ASSERT_TRUE(Render(request, &truth).ok());
  int count = 0;
  const Vec2 c = Centroid(truth.object_id, kBall, &count);
  ASSERT_GT(count, 0);
  EXPECT_LT(c.x(), 319.5 - 20);
  EXPECT_LT(c.y(), 239.5 - 20);
}

struct ProjectionCase {
  Vec3 rpy_deg;  // mount
  double body_yaw_deg;
  Vec3 p_cam;  // ball centre in the camera frame
};

TEST_F(SceneRendererTest, BallAppearsWhereTheCameraModelProjectsIt) {
  const std::vector<ProjectionCase> cases = {
      {Vec3(0, 0, 0), 0, Vec3(0, 0, 4)},
      {Vec3(0, 0, 0), 0, Vec3(0.6, -0.4, 4)},
      {Vec3(0, 20, 0), 30, Vec3(-0.8, 0.5, 5)},
      {Vec3(0, -30, 15), -60, Vec3(0.9, 0.6, 3.5)},
      {Vec3(25, 10, -20), 120, Vec3(-0.5, -0.7, 4.5)},
  };
  for (const ProjectionCase& c : cases) {
    SCOPED_TRACE(::testing::Message()
                 << "rpy " << c.rpy_deg.transpose() << " p_cam " << c.p_cam.transpose());
    SetRig(Vec3(1, -2, 0.5), Quat(Eigen::AngleAxisd(DegToRad(c.body_yaw_deg), Vec3::UnitZ())),
           c.rpy_deg);
    Place("ball", WorldFromCam(c.p_cam));
    GroundTruth truth;
    RenderRequest request;
    request.segmentation = true;
    ASSERT_TRUE(Render(request, &truth).ok());
    int count = 0;
    const Vec2 centroid = Centroid(truth.object_id, kBall, &count);
    const Vec2 uv = *Camera().Project(c.p_cam);
    ASSERT_GT(count, 50);
    EXPECT_LT((centroid - uv).norm(), 0.5)
        << "centroid " << centroid.transpose() << " projected " << uv.transpose();
    // The label's pose is the ball's in the OpenCV camera frame.
    const ObjectLabel* ball = Find(truth, kBall);
    ASSERT_NE(ball, nullptr);
    EXPECT_NEAR((ball->p_cam_obj - c.p_cam).norm(), 0.0, 1e-6);
    EXPECT_TRUE(ball->in_view);
    EXPECT_EQ(ball->visible_px, count);
  }
}

TEST_F(SceneRendererTest, DepthIsDistanceAlongTheOpticalAxis) {
  const Vec3 p_cam_ball(0.3, -0.2, 4.0);
  const double radius = 0.08;
  Place("ball", WorldFromCam(p_cam_ball));
  Place("plate", WorldFromCam(Vec3(-1.0, 0, 6.0)));  // faces the camera (unrotated)
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  ASSERT_EQ(truth.depth_m.type(), CV_32FC1);
  ASSERT_EQ(truth.depth_m.size(), cv::Size(640, 480));

  // Ball: the pixel nearest its projected centre; the ray through that pixel
  // hits the sphere at z = s, |s * ray_z1 - c| = r (smallest root).
  const CameraModel camera = Camera();
  const Vec2 uv = *camera.Project(p_cam_ball);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  const Vec3 ray = camera.Unproject(Vec2(u, v), 1.0);
  const double b = ray.dot(p_cam_ball), a = ray.squaredNorm();
  const double z_true =
      (b - std::sqrt(b * b - a * (p_cam_ball.squaredNorm() - radius * radius))) / a;
  EXPECT_NEAR(truth.depth_m.at<float>(v, u), z_true, 0.01);

  // Plate: its front face is flat at z = 6 - 0.01 in the camera frame.
  const Vec2 uv_plate = *camera.Project(Vec3(-1.0, 0.2, 5.99));
  EXPECT_NEAR(
      truth.depth_m.at<float>(static_cast<int>(uv_plate.y()), static_cast<int>(uv_plate.x())), 5.99,
      0.002);
  // Nothing drawn above the horizon (no skybox geometry): the far plane.
  EXPECT_NEAR(truth.depth_m.at<float>(5, 5), 50.0 * 2.0, 0.5);
}

TEST_F(SceneRendererTest, HalfHiddenObjectHasHalfItsPixelsVisible) {
  // The screen covers world y in [0, 1] at x = 3: exactly the left half
  // (world +y) of the plate at x = 6 as seen from the origin.
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  const ObjectLabel* plate = Find(truth, kPlate);
  const ObjectLabel* screen = Find(truth, kScreen);
  ASSERT_NE(plate, nullptr);
  ASSERT_NE(screen, nullptr);
  EXPECT_NEAR(plate->visible_fraction, 0.5, 0.05);
  EXPECT_NEAR(screen->visible_fraction, 1.0, 1e-9);
  // Unoccluded, the plate's front face (1 m square at 5.99 m) covers (f/5.99)^2.
  const double side_px = Camera().fy() / 5.99;
  EXPECT_NEAR(plate->unoccluded_px, side_px * side_px, 0.03 * side_px * side_px);
  // Its box is the visible (right) half only.
  EXPECT_NEAR(plate->box.x, 319.5, 1.0);
  EXPECT_NEAR(plate->box.width, side_px / 2, 2.0);
  EXPECT_NEAR(plate->box.height, side_px, 2.0);
  EXPECT_NEAR(plate->range_m, 6.0, 1e-9);
  EXPECT_NEAR(plate->azimuth_rad, 0.0, 1e-9);
  // Screen: left of and nearer than the plate.
  EXPECT_LT(screen->azimuth_rad, 0.0);
  EXPECT_NEAR(screen->elevation_rad, 0.0, 1e-9);

  // The segmentation holds only known labels (no multisample blends).
  std::set<int> seen;
  for (int v = 0; v < truth.object_id.rows; ++v) {
    for (int u = 0; u < truth.object_id.cols; ++u) seen.insert(truth.object_id.at<uint16_t>(v, u));
  }
  EXPECT_EQ(seen, (std::set<int>{0, kPlate, kScreen}));
}

TEST_F(SceneRendererTest, LabelsWithoutSegmentationMatchTheFullImage) {
  // Labels alone draw and read only the labelled objects' rectangle; the
  // numbers must be those of the full segmentation.
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  Place("ball", Vec3(5, -0.6, 0.3));
  GroundTruth full, labels_only;
  ASSERT_TRUE(Render(Everything(), &full).ok());
  RenderRequest request;  // labels and visibility, no segmentation image
  ASSERT_TRUE(Render(request, &labels_only).ok());
  EXPECT_TRUE(labels_only.object_id.empty());
  ASSERT_EQ(full.labels.size(), labels_only.labels.size());
  for (size_t i = 0; i < full.labels.size(); ++i) {
    const ObjectLabel& a = full.labels[i];
    const ObjectLabel& b = labels_only.labels[i];
    EXPECT_EQ(a.label_id, b.label_id);
    EXPECT_EQ(a.visible_px, b.visible_px) << a.name;
    EXPECT_EQ(a.box, b.box) << a.name;
    EXPECT_EQ(a.unoccluded_px, b.unoccluded_px) << a.name;
  }
  EXPECT_GT(Find(labels_only, kBall)->visible_px, 0);
}

TEST_F(SceneRendererTest, GroundPlaneOccludesWhatIsBelowIt) {
  // Camera tilted down at a plate sunk halfway into the ground (z = -3): the
  // ground hides the lower half in both segmentation paths.
  SetRig(Vec3::Zero(), Quat::Identity(), Vec3(0, -25, 0));
  Place("plate", Vec3(6, 0, -3));
  GroundTruth full, labels_only;
  ASSERT_TRUE(Render(Everything(), &full).ok());
  ASSERT_TRUE(Render(RenderRequest{}, &labels_only).ok());
  const ObjectLabel* a = Find(full, kPlate);
  const ObjectLabel* b = Find(labels_only, kPlate);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_GT(a->visible_fraction, 0.4);
  EXPECT_LT(a->visible_fraction, 0.6);
  EXPECT_EQ(a->visible_px, b->visible_px);
  EXPECT_EQ(a->box, b->box);
}

TEST_F(SceneRendererTest, NoLabelledObjectInViewSkipsTheSegmentationDraw) {
  GroundTruth truth;
  ASSERT_TRUE(Render(RenderRequest{}, &truth).ok());
  EXPECT_EQ(truth.labels.size(), 3u);
  for (const ObjectLabel& label : truth.labels) EXPECT_FALSE(label.in_view);
  EXPECT_EQ(timings_.drawn_geoms, 1);  // the ground
  EXPECT_EQ(timings_.draw_calls, 1);   // the colour pass only
}

TEST_F(SceneRendererTest, HiddenObjectsVanishFromEveryOutput) {
  Place("plate", Vec3(6, 0, 0));
  Place("screen", Vec3(3, 0.5, 0));
  visible_[3] = false;  // the screen
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  const ObjectLabel* plate = Find(truth, kPlate);
  const ObjectLabel* screen = Find(truth, kScreen);
  ASSERT_NE(plate, nullptr);
  ASSERT_NE(screen, nullptr);
  EXPECT_FALSE(screen->in_view);
  EXPECT_EQ(screen->visible_px, 0);
  EXPECT_EQ(screen->unoccluded_px, 0);
  EXPECT_GT(plate->visible_fraction, 0.98);
  EXPECT_EQ(cv::countNonZero(truth.object_id == kScreen), 0);
  // Where the screen was, the plate shows: blue in colour, 5.99 m in depth.
  const int u = 300, v = 240;
  ASSERT_EQ(truth.object_id.at<uint16_t>(v, u), kPlate);
  const cv::Vec3b bgr = bgr_.at<cv::Vec3b>(v, u);
  EXPECT_GT(bgr[0], 60);
  EXPECT_LT(bgr[2], bgr[0] / 3);
  EXPECT_NEAR(truth.depth_m.at<float>(v, u), 5.99, 0.002);
}

TEST_F(SceneRendererTest, ColourImageIsBgrWithTheObjectsColours) {
  Place("ball", Vec3(4, 0, 0));
  Place("plate", Vec3(6, -1, 0));
  GroundTruth truth;
  RenderRequest request;
  request.segmentation = true;
  ASSERT_TRUE(Render(request, &truth).ok());
  ASSERT_EQ(bgr_.type(), CV_8UC3);
  ASSERT_EQ(bgr_.size(), cv::Size(640, 480));
  EXPECT_GT(cv::mean(bgr_)[1], 10.0);  // not black: the grey ground fills the lower half
  const cv::Vec3b ball = bgr_.at<cv::Vec3b>(240, 320);
  ASSERT_EQ(truth.object_id.at<uint16_t>(240, 320), kBall);
  EXPECT_GT(ball[2], 60);  // red is the third channel
  EXPECT_LT(ball[0], ball[2] / 3);
  EXPECT_LT(ball[1], ball[2] / 3);
  const Vec2 uv = *Camera().Project(Vec3(1, 0, 6));
  const int u = static_cast<int>(uv.x()), v = static_cast<int>(uv.y());
  ASSERT_EQ(truth.object_id.at<uint16_t>(v, u), kPlate);
  const cv::Vec3b plate = bgr_.at<cv::Vec3b>(v, u);
  EXPECT_GT(plate[0], 60);  // blue is the first channel
  EXPECT_LT(plate[2], plate[0] / 3);
  EXPECT_LT(plate[1], plate[0] / 3);
}

TEST_F(SceneRendererTest, LabelsCoverEveryObjectButTheCarrier) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  ASSERT_EQ(truth.labels.size(), 3u);
  EXPECT_EQ(Find(truth, kRig), nullptr);
  const ObjectLabel* plate = Find(truth, kPlate);  // parked overhead: out of view
  ASSERT_NE(plate, nullptr);
  EXPECT_FALSE(plate->in_view);
  EXPECT_EQ(plate->unoccluded_px, 0);
  EXPECT_NEAR(plate->elevation_rad, DegToRad(90.0), 1e-9);
  EXPECT_EQ(plate->name, "plate");
  // Only the ball needed an unoccluded pass; the parked objects and the rig's
  // hull (behind the camera) were culled: ground and ball were drawn.
  EXPECT_EQ(timings_.unoccluded_passes, 1);
  EXPECT_EQ(timings_.draw_calls, 3);  // colour, segmentation, the ball alone
  EXPECT_EQ(timings_.drawn_geoms, 2);
  EXPECT_NEAR(Find(truth, kBall)->visible_fraction, 1.0, 1e-9);
}

TEST_F(SceneRendererTest, OnlyWhatWasAskedForIsFilled) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  ASSERT_TRUE(Render(Everything(), &truth).ok());
  RenderRequest request;
  request.labels = false;
  ASSERT_TRUE(Render(request, &truth).ok());
  EXPECT_TRUE(truth.depth_m.empty());
  EXPECT_TRUE(truth.object_id.empty());
  EXPECT_TRUE(truth.labels.empty());
  EXPECT_EQ(timings_.segmentation_ms, 0.0);
  ASSERT_TRUE(Render(Everything(), nullptr).ok());  // no truth: colour only
  EXPECT_FALSE(bgr_.empty());
  EXPECT_EQ(timings_.segmentation_ms, 0.0);
}

TEST_F(SceneRendererTest, VisibilityOffSkipsUnoccludedPasses) {
  Place("ball", Vec3(4, 0, 0));
  GroundTruth truth;
  RenderRequest request;
  request.visibility = false;
  ASSERT_TRUE(Render(request, &truth).ok());
  const ObjectLabel* ball = Find(truth, kBall);
  ASSERT_NE(ball, nullptr);
  EXPECT_GT(ball->visible_px, 0);
  EXPECT_EQ(ball->unoccluded_px, 0);
  EXPECT_EQ(timings_.unoccluded_passes, 0);
}

TEST_F(SceneRendererTest, CameraLargerThanTheOffscreenBufferIsAnError) {
  view_.width = 1280;
  view_.height = 720;
  const Status status = Render(RenderRequest{}, nullptr);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("off-screen buffer is 640x480"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("rig/cam"), std::string::npos);
}

TEST_F(SceneRendererTest, BadInputsAreErrors) {
  view_.cam_id = 7;
  EXPECT_FALSE(Render(RenderRequest{}, nullptr).ok());
  view_.cam_id = 0;
  visible_.pop_back();
  EXPECT_FALSE(Render(RenderRequest{}, nullptr).ok());
  std::vector<sim::ObjectInfo> bad = objects_;
  bad[1].geom_ids.push_back(99);
  EXPECT_FALSE(SceneRenderer::Create(model_.get(), bad).ok());
}

TEST(PoseLabelTest, RelativePoseAndAngles) {
  // Camera at (1, 2, 3) with the zero mount on an unrotated body: looks along
  // world +x, image right = world -y, image down = world -z.
  const Mat3 R_world_cam = MountRotation(Vec3::Zero());
  const Quat q_world_obj(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const ObjectLabel label = PoseLabel(Vec3(1, 2, 3), R_world_cam, Vec3(11, 3, 5), q_world_obj);
  EXPECT_NEAR((label.p_cam_obj - Vec3(-1, -2, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(label.range_m, std::sqrt(105.0), 1e-12);
  EXPECT_NEAR(label.azimuth_rad, std::atan2(-1.0, 10.0), 1e-12);  // left: negative
  EXPECT_NEAR(label.elevation_rad, std::atan2(2.0, std::hypot(1.0, 10.0)), 1e-12);  // up
  const Mat3 R_cam_obj = R_world_cam.transpose() * q_world_obj.toRotationMatrix();
  EXPECT_NEAR((label.q_cam_obj.toRotationMatrix() - R_cam_obj).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace uavtb::render::internal
