#pragma once

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// Rotation R_GC from the optical frame C (looks along +Cz, +Cy down, +Cx right) to the
// MuJoCo/OpenGL camera frame G (looks along -Gz, +Gy up, +Gx right): the one place the two meet.
Eigen::Matrix3d OpticalToGlRotation();

// Rotation R_XC from a body frame X with +Xx forward and +Xz up (robot head, world) to an optical
// frame C looking along +Xx: +Cz = +Xx, +Cx = -Xy (right), +Cy = -Xz (down).
Eigen::Matrix3d ForwardLookingOpticalRotation();

// Converts MuJoCo's (w, x, y, z) quaternion to Eigen's.
Eigen::Quaterniond QuaternionFromMujoco(const mjtNum wxyz[4]);

// Converts an Eigen quaternion to MuJoCo's (w, x, y, z) order.
void QuaternionToMujoco(const Eigen::Quaterniond& q, mjtNum wxyz[4]);

}  // namespace tgrsim::sim
