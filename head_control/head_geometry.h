#pragma once

// Image points and directions seen from the robot's base, through the camera model and the head's
// pan and tilt (the same chain as sim::FisheyeCameraPose, without the small offsets of the camera
// from the pan axis: directions, not positions).

#include <optional>

#include <Eigen/Core>

#include "camera_model/camera_model.h"
#include "head_control/head_controller.h"

namespace tgrsim::head_control {

// A direction in the base frame R (+x forward, +y left, +z up) as azimuth (+: left) and elevation.
struct Direction {
  double azimuth_rad{0.0};
  double elevation_rad{0.0};
};

// Returns the unit ray in R through pixel uv with the head at (pan, tilt), or nothing outside the
// camera's field of view.
std::optional<Eigen::Vector3d> PixelRay_R(const camera_model::CameraModel& camera, const Eigen::Vector2d& uv_px, double pan_rad,
                                          double tilt_rad);

// Returns the pixel a direction in R projects to with the head at (pan, tilt) (the inverse).
camera_model::Projection ProjectRay_R(const camera_model::CameraModel& camera, const Eigen::Vector3d& ray_R, double pan_rad,
                                      double tilt_rad);

// Returns the direction of a track's box centre, or nothing when the centre lies outside the field.
std::optional<Direction> TrackDirection(const camera_model::CameraModel& camera, const HeadTrack& track, double pan_rad,
                                        double tilt_rad);

// Returns angle wrapped into (-pi, pi].
double WrapAngle(double angle_rad);

}  // namespace tgrsim::head_control
