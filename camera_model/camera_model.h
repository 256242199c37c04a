#pragma once

#include <optional>

#include <Eigen/Core>

#include "camera_model/camera_intrinsics.h"

namespace tgrsim::camera_model {

// A pixel a point projects to, and whether the point is inside the camera's field of view.
struct Projection {
  Eigen::Vector2d uv_px{0.0, 0.0};  // pixel coordinates (OpenCV convention)
  bool valid{false};                // the ray is within fov / 2 and inside the model's domain
};

// Projects and unprojects through one of the models, exactly over the whole field of view.
class CameraModel {
 public:
  // Validates the intrinsics (ValidateOrThrow) and keeps them.
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  // Projects a point given in the optical frame C (+z forward, +y down).
  Projection Project(const Eigen::Vector3d& p_CQ) const;

  // Returns the unit ray (in C) through a pixel, or nothing when no ray of the field of view
  // maps there. Closed form for every model but Kannala-Brandt, which inverts r(theta) by
  // bracketed Newton iterations.
  std::optional<Eigen::Vector3d> Unproject(const Eigen::Vector2d& uv_px) const;

  // Returns whether a pixel position lies inside the image (pixel centres at integers).
  bool InImage(const Eigen::Vector2d& uv_px) const;

  // Returns the intrinsics.
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  // Kannala-Brandt radius polynomial r(theta) / f and its derivative.
  double KbRadius(double theta) const;
  double KbRadiusDerivative(double theta) const;

  CameraIntrinsics intrinsics_;
  double max_theta_{0.0};      // fov / 2 (rad)
  double kb_max_radius_{0.0};  // KbRadius(max_theta_)
};

// Returns the angle (rad) between a ray and the optical axis +Cz.
double AngleFromAxis(const Eigen::Vector3d& ray_C);

}  // namespace tgrsim::camera_model
