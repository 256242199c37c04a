#pragma once

#include <Eigen/Geometry>

#include "sim/frames.h"

namespace tgrsim::sim::testing {

// The render test room (scenes/test_room.xml): floor, four walls, a pillar, coloured boxes, spheres
// and capsule "people" all around the camera, lit by world-fixed lights.
inline constexpr const char* kTestRoomPath = TGRSIM_SCENES_DIR "/test_room.xml";

// The camera pose for the test scene: 1.3 m above the floor near the middle, looking along world
// +x turned 12 degrees to the left (optical frame before the turn: +Cz = +Wx, +Cx = -Wy,
// +Cy = -Wz). Off-centre and turned, so that no room corner falls on a cube-face border.
inline Eigen::Isometry3d TestCameraPose() {
  const Eigen::Matrix3d R_WC0 = ForwardLookingOpticalRotation();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(12.0 * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_WC0;
  X_WC.translation() = Eigen::Vector3d(-0.4, 0.3, 1.3);
  return X_WC;
}

}  // namespace tgrsim::sim::testing
