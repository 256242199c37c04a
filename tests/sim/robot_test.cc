#include "sim/robot.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/input_error.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

// The chain X_WR * X_RH * X_HC written with Eigen must put the camera where MuJoCo's own
// kinematics put the robot's <camera> (converted from MuJoCo's camera frame G to the optical frame).
TEST(RobotTest, FisheyePoseMatchesMujocosCameraKinematics) {
  const RobotConfig config;
  const std::string xml =
      "<mujoco><worldbody><geom type='plane' size='5 5 0.1'/>" + RobotBodyXml(config) + "</worldbody></mujoco>";
  const ModelPtr model = LoadModelFromXml(xml, "robot.xml");
  const DataPtr data = MakeData(*model);
  const int body = mj_name2id(model.get(), mjOBJ_BODY, kRobotBaseBody);
  const int mocap = model->body_mocapid[body];
  const int pan = model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT, kRobotPanJoint)];
  const int tilt = model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT, kRobotTiltJoint)];
  const int camera = mj_name2id(model.get(), mjOBJ_CAMERA, kRobotCamera);
  ASSERT_GE(mocap, 0);
  ASSERT_GE(camera, 0);

  const double poses[][5] = {{0.0, 0.0, 0.0, 0.0, 0.0}, {1.5, -2.0, 0.7, 0.4, 0.2}, {-3.0, 1.0, -2.5, -1.2, -0.5}};
  for (const auto& pose : poses) {
    const Eigen::Isometry3d X_WR = BasePose(Eigen::Vector2d(pose[0], pose[1]), pose[2]);
    for (int k = 0; k < 3; ++k) data->mocap_pos[3 * mocap + k] = X_WR.translation()[k];
    QuaternionToMujoco(Eigen::Quaterniond(X_WR.rotation()), &data->mocap_quat[4 * mocap]);
    data->qpos[pan] = pose[3];
    data->qpos[tilt] = pose[4];
    mj_forward(model.get(), data.get());

    const Eigen::Isometry3d X_WC = FisheyeCameraPose(config, X_WR, pose[3], pose[4]);
    const Eigen::Vector3d p_WG(data->cam_xpos[3 * camera], data->cam_xpos[3 * camera + 1], data->cam_xpos[3 * camera + 2]);
    Eigen::Matrix3d R_WG;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R_WG(r, c) = data->cam_xmat[9 * camera + 3 * r + c];
    }
    EXPECT_LT((X_WC.translation() - p_WG).norm(), 1e-12);
    EXPECT_LT((X_WC.rotation() - R_WG * OpticalToGlRotation()).norm(), 1e-12);
  }
}

TEST(RobotTest, PositiveTiltLooksDown) {
  const RobotConfig config;
  const Eigen::Isometry3d X_WC = FisheyeCameraPose(config, BasePose({0, 0}, 0.0), 0.0, 0.3);
  const Eigen::Vector3d forward_W = X_WC.rotation().col(2);
  EXPECT_NEAR(forward_W.z(), -std::sin(0.3), 1e-12);
  EXPECT_NEAR(forward_W.x(), std::cos(0.3), 1e-12);
}

TEST(RobotTest, BadConfigIsNamed) {
  RobotConfig config;
  config.pan_height_m = 0.2;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
  config = RobotConfig{};
  config.tilt_limit_deg = -5;
  try {
    config.ValidateOrThrow();
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "robot.tilt_limit_deg must be positive, got -5");
  }
}

}  // namespace
}  // namespace tgrsim::sim
