#include "sim/robot.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/input_error.h"
#include "sim/frames.h"

namespace tgrsim::sim {
namespace {

std::string Num(double value) { return ShortestText(value); }

}  // namespace

void RobotConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> positive[] = {{"base_radius_m", base_radius_m},     {"base_height_m", base_height_m},
                                                     {"column_radius_m", column_radius_m}, {"pan_height_m", pan_height_m},
                                                     {"tilt_offset_m", tilt_offset_m},     {"camera_forward_m", camera_forward_m},
                                                     {"pan_limit_deg", pan_limit_deg},     {"tilt_limit_deg", tilt_limit_deg}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string("robot.") + name + " must be positive, got " + ShortestText(value));
    }
  }
  if (!std::isfinite(camera_up_m)) throw FieldError(camera_up_m, "robot.camera_up_m must be finite");
  if (pan_height_m <= base_height_m) {
    throw FieldError(pan_height_m, "robot.pan_height_m " + ShortestText(pan_height_m) + " must be above the base (" +
                     ShortestText(base_height_m) + ")");
  }
  if (pan_limit_deg > 180.0 || tilt_limit_deg > 90.0) {
    throw FieldError(pan_limit_deg, "robot.pan_limit_deg must be <= 180 and robot.tilt_limit_deg <= 90");
  }
}

Eigen::Isometry3d BasePose(const Eigen::Vector2d& p_W, double heading_rad) {
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.linear() = Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WR.translation() = Eigen::Vector3d(p_W.x(), p_W.y(), 0.0);
  return X_WR;
}

Eigen::Isometry3d FisheyeCameraPose(const RobotConfig& c, const Eigen::Isometry3d& X_WR, double pan_rad, double tilt_rad) {
  // pan about the base's +z at the pan height, then tilt about the panned +y above it
  Eigen::Isometry3d X_RP = Eigen::Isometry3d::Identity();
  X_RP.translation() = Eigen::Vector3d(0.0, 0.0, c.pan_height_m);
  X_RP.linear() = Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d X_PH = Eigen::Isometry3d::Identity();
  X_PH.translation() = Eigen::Vector3d(0.0, 0.0, c.tilt_offset_m);
  X_PH.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d X_HC = Eigen::Isometry3d::Identity();
  X_HC.translation() = Eigen::Vector3d(c.camera_forward_m, 0.0, c.camera_up_m);
  X_HC.linear() = ForwardLookingOpticalRotation();
  return X_WR * X_RP * X_PH * X_HC;
}

std::string RobotBodyXml(const RobotConfig& c) {
  c.ValidateOrThrow();
  // MuJoCo's camera looks along its -z with +y up: xyaxes = (+x right, +y up) in the head frame
  // for a camera looking along the head's +x: right = -Hy, up = +Hz
  std::ostringstream xml;
  xml << "<body name=\"" << kRobotBaseBody << "\" mocap=\"true\">\n"
      << "  <geom name=\"robot/base\" type=\"cylinder\" pos=\"0 0 " << Num(0.5 * c.base_height_m) << "\" size=\""
      << Num(c.base_radius_m) << " " << Num(0.5 * c.base_height_m) << "\" rgba=\"0.85 0.85 0.88 1\"/>\n"
      << "  <geom name=\"robot/column\" type=\"cylinder\" pos=\"0 0 " << Num(0.5 * (c.base_height_m + c.pan_height_m))
      << "\" size=\"" << Num(c.column_radius_m) << " " << Num(0.5 * (c.pan_height_m - c.base_height_m))
      << "\" rgba=\"0.3 0.3 0.35 1\"/>\n"
      << "  <body name=\"robot/neck\" pos=\"0 0 " << Num(c.pan_height_m) << "\">\n"
      << "    <joint name=\"" << kRobotPanJoint << "\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"-"
      << Num(c.pan_limit_deg) << " " << Num(c.pan_limit_deg) << "\"/>\n"
      << "    <geom name=\"robot/neck\" type=\"cylinder\" pos=\"0 0 " << Num(0.5 * c.tilt_offset_m) << "\" size=\"0.04 "
      << Num(0.5 * c.tilt_offset_m) << "\" rgba=\"0.3 0.3 0.35 1\"/>\n"
      << "    <body name=\"robot/head\" pos=\"0 0 " << Num(c.tilt_offset_m) << "\">\n"
      << "      <joint name=\"" << kRobotTiltJoint << "\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" range=\"-"
      << Num(c.tilt_limit_deg) << " " << Num(c.tilt_limit_deg) << "\"/>\n"
      << "      <geom name=\"robot/head\" type=\"box\" pos=\"0.02 0 0.04\" size=\"0.09 0.12 0.08\" rgba=\"0.9 0.9 0.92 1\"/>\n"
      << "      <camera name=\"" << kRobotCamera << "\" pos=\"" << Num(c.camera_forward_m) << " 0 " << Num(c.camera_up_m)
      << "\" xyaxes=\"0 -1 0 0 0 1\"/>\n"
      << "    </body>\n"
      << "  </body>\n"
      << "</body>\n";
  return xml.str();
}

}  // namespace tgrsim::sim
