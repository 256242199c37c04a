#pragma once

#include <string>

#include <Eigen/Geometry>

namespace tgrsim::sim {

// The tour-guide robot: a round mobile base, a column, and a pan-tilt head at about chest-to-head
// height carrying the fisheye camera, looking forward along the head's +x.
struct RobotConfig {
  double base_radius_m{0.30};
  double base_height_m{0.35};
  double column_radius_m{0.09};
  double pan_height_m{1.10};      // pan axis height above the floor (vertical axis)
  double tilt_offset_m{0.12};     // tilt axis above the pan joint (horizontal axis, head's y)
  double camera_forward_m{0.12};  // camera centre ahead of the tilt axis
  double camera_up_m{0.05};       // camera centre above the tilt axis
  double pan_limit_deg{170.0};    // |pan| limit
  double tilt_limit_deg{35.0};    // |tilt| limit

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// Names of the robot's MJCF elements.
inline constexpr const char* kRobotBaseBody = "robot";
inline constexpr const char* kRobotPanJoint = "robot/pan";
inline constexpr const char* kRobotTiltJoint = "robot/tilt";
inline constexpr const char* kRobotCamera = "robot/fisheye";

// Returns the robot as an MJCF <body> (a mocap body moved by the tour script, with hinge joints
// pan about +z and tilt about +y, positive tilt looking down) and a MuJoCo <camera> at the
// fisheye's pose.
std::string RobotBodyXml(const RobotConfig& config);

// Pose of the fisheye's optical frame C (+Cz forward, +Cy down) in the world for base pose X_WR
// (R: base on the floor, +Rx forward, +Rz up), pan and tilt (rad): X_WC = X_WR * X_RH(pan, tilt) * X_HC.
Eigen::Isometry3d FisheyeCameraPose(const RobotConfig& config, const Eigen::Isometry3d& X_WR, double pan_rad, double tilt_rad);

// Returns the base pose for a position on the floor and a heading (rad, about +z from world +x).
Eigen::Isometry3d BasePose(const Eigen::Vector2d& p_W, double heading_rad);

}  // namespace tgrsim::sim
