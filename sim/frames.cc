#include "sim/frames.h"

namespace tgrsim::sim {

Eigen::Matrix3d OpticalToGlRotation() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

Eigen::Matrix3d ForwardLookingOpticalRotation() {
  Eigen::Matrix3d R_XC;
  R_XC.col(0) = Eigen::Vector3d(0, -1, 0);
  R_XC.col(1) = Eigen::Vector3d(0, 0, -1);
  R_XC.col(2) = Eigen::Vector3d(1, 0, 0);
  return R_XC;
}

Eigen::Quaterniond QuaternionFromMujoco(const mjtNum wxyz[4]) { return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }

void QuaternionToMujoco(const Eigen::Quaterniond& q, mjtNum wxyz[4]) {
  wxyz[0] = q.w();
  wxyz[1] = q.x();
  wxyz[2] = q.y();
  wxyz[3] = q.z();
}

}  // namespace tgrsim::sim
