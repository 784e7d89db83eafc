// Test fixture for SceneRenderer: a tiny MJCF scene with a camera rig (the
// carrier), a small red ball, a blue plate and a red screen on mocap bodies,
// over a grey ground.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/mujoco.h"
#include "uavtb/core/frames.h"
#include "uavtb/render/scene_renderer.h"

namespace uavtb::render::internal {

inline constexpr char kSceneXml[] = R"(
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

inline constexpr int kRig = 1, kBall = 2, kPlate = 3, kScreen = 4;  // label ids
inline const Vec3 kParked(0, 0, 200);  // out of every view the tests use

class SceneRendererTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    std::string error;
    model_ = testing::LoadModelFromString(kSceneXml, &error);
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

}  // namespace uavtb::render::internal
