#include "sim/frames.h"

#include <gtest/gtest.h>

namespace tgrsim::sim {
namespace {

TEST(FramesTest, OpticalAxesMapToOpenGlAxes) {
  const Eigen::Matrix3d R_GC = OpticalToGlRotation();
  // optical forward (+Cz) is GL's -Gz, optical down (+Cy) is GL's -Gy, right stays right
  EXPECT_EQ(R_GC * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(R_GC * Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY());
  EXPECT_EQ(R_GC * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());
  EXPECT_DOUBLE_EQ(R_GC.determinant(), 1.0);
}

TEST(FramesTest, ForwardLookingCameraSeesAlongX) {
  const Eigen::Matrix3d R_XC = ForwardLookingOpticalRotation();
  EXPECT_EQ(R_XC * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());   // optical axis: forward
  EXPECT_EQ(R_XC * Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ());  // image down: world down
  EXPECT_EQ(R_XC * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY());  // image right: the body's right
  EXPECT_DOUBLE_EQ(R_XC.determinant(), 1.0);
}

TEST(FramesTest, QuaternionsKeepMujocosOrder) {
  const mjtNum wxyz[4] = {0.5, 0.5, -0.5, 0.5};
  const Eigen::Quaterniond q = QuaternionFromMujoco(wxyz);
  EXPECT_EQ(q.w(), 0.5);
  EXPECT_EQ(q.y(), -0.5);
  mjtNum back[4];
  QuaternionToMujoco(q, back);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(back[k], wxyz[k]);
  // MuJoCo's own rotation of a vector by that quaternion agrees with Eigen's
  const mjtNum v[3] = {1.0, 2.0, 3.0};
  mjtNum rotated[3];
  mju_rotVecQuat(rotated, v, wxyz);
  const Eigen::Vector3d eigen = q * Eigen::Vector3d(1.0, 2.0, 3.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rotated[k], eigen[k], 1e-12);
}

}  // namespace
}  // namespace tgrsim::sim
