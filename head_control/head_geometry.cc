#include "head_control/head_geometry.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace tgrsim::head_control {
namespace {

// Head frame H (+x forward, +y left, +z up) to base R: pan about +z, then tilt about the panned +y.
Eigen::Matrix3d R_RH(double pan_rad, double tilt_rad) {
  return (Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

// The optical frame C (+x right, +y down, +z forward) in H: right = -Hy, down = -Hz, forward = +Hx.
Eigen::Vector3d HeadOfOptical(const Eigen::Vector3d& d_C) { return {d_C.z(), -d_C.x(), -d_C.y()}; }
Eigen::Vector3d OpticalOfHead(const Eigen::Vector3d& d_H) { return {-d_H.y(), -d_H.z(), d_H.x()}; }

}  // namespace

std::optional<Eigen::Vector3d> PixelRay_R(const camera_model::CameraModel& camera, const Eigen::Vector2d& uv_px, double pan_rad,
                                          double tilt_rad) {
  const std::optional<Eigen::Vector3d> ray_C = camera.Unproject(uv_px);
  if (!ray_C) return std::nullopt;
  return R_RH(pan_rad, tilt_rad) * HeadOfOptical(*ray_C);
}

camera_model::Projection ProjectRay_R(const camera_model::CameraModel& camera, const Eigen::Vector3d& ray_R, double pan_rad,
                                      double tilt_rad) {
  return camera.Project(OpticalOfHead(R_RH(pan_rad, tilt_rad).transpose() * ray_R));
}

std::optional<Direction> TrackDirection(const camera_model::CameraModel& camera, const HeadTrack& track, double pan_rad,
                                        double tilt_rad) {
  const Eigen::Vector2d centre(track.left_px + 0.5 * track.width_px, track.top_px + 0.5 * track.height_px);
  const std::optional<Eigen::Vector3d> ray = PixelRay_R(camera, centre, pan_rad, tilt_rad);
  if (!ray) return std::nullopt;
  const Eigen::Vector3d d = ray->normalized();
  return Direction{std::atan2(d.y(), d.x()), std::asin(std::clamp(d.z(), -1.0, 1.0))};
}

double WrapAngle(double angle_rad) {
  const double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2.0 * std::numbers::pi : wrapped;
}

}  // namespace tgrsim::head_control
