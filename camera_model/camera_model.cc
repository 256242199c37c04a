#include "camera_model/camera_model.h"

#include <cmath>

namespace tgrsim::camera_model {
namespace {
constexpr int kMaxNewtonIterations = 100;
constexpr double kNewtonTolerance = 1e-15;  // on theta (rad)
constexpr double kFovTolerance = 1e-12;     // rays this close to the fov edge count as inside (rad);
                                            // fov_deg >= 1 keeps it negligible
}  // namespace

double AngleFromAxis(const Eigen::Vector3d& ray_C) { return std::atan2(std::hypot(ray_C.x(), ray_C.y()), ray_C.z()); }

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  intrinsics_.ValidateOrThrow();
  max_theta_ = intrinsics_.MaxTheta();
  if (intrinsics_.model == ModelType::kKannalaBrandt) kb_max_radius_ = KbRadius(max_theta_);
}

double CameraModel::KbRadius(double theta) const {
  const auto& k = intrinsics_.kb;
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

double CameraModel::KbRadiusDerivative(double theta) const {
  const auto& k = intrinsics_.kb;
  const double t2 = theta * theta;
  return 1.0 + t2 * (3.0 * k[0] + t2 * (5.0 * k[1] + t2 * (7.0 * k[2] + t2 * 9.0 * k[3])));
}

Projection CameraModel::Project(const Eigen::Vector3d& p_CQ) const {
  const CameraIntrinsics& in = intrinsics_;
  Projection result;
  const double norm = p_CQ.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return result;
  const double x = p_CQ.x();
  const double y = p_CQ.y();
  const double z = p_CQ.z();
  const double r_xy = std::hypot(x, y);
  const double theta = std::atan2(r_xy, z);
  const bool in_fov = theta <= max_theta_ + kFovTolerance;  // the same edge as Unproject
  double mx = 0.0;                                          // normalised image coordinates before the focal length
  double my = 0.0;
  switch (in.model) {
    case ModelType::kPinhole:
      if (z <= 0.0) return result;
      mx = x / z;
      my = y / z;
      break;
    case ModelType::kEquidistant:
    case ModelType::kKannalaBrandt: {
      const double r = in.model == ModelType::kEquidistant ? theta : KbRadius(theta);
      if (r_xy > 0.0) {
        mx = r * x / r_xy;
        my = r * y / r_xy;
      }
      break;
    }
    case ModelType::kDoubleSphere: {
      const double d1 = norm;
      const double zs = in.xi * d1 + z;
      const double d2 = std::sqrt(x * x + y * y + zs * zs);
      const double denominator = in.alpha * d2 + (1.0 - in.alpha) * zs;
      if (!(denominator > 0.0)) return result;
      mx = x / denominator;
      my = y / denominator;
      break;
    }
  }
  result.uv_px = {in.fx_px * mx + in.cx_px, in.fy_px * my + in.cy_px};
  result.valid = in_fov;
  return result;
}

std::optional<Eigen::Vector3d> CameraModel::Unproject(const Eigen::Vector2d& uv_px) const {
  const CameraIntrinsics& in = intrinsics_;
  const double mx = (uv_px.x() - in.cx_px) / in.fx_px;
  const double my = (uv_px.y() - in.cy_px) / in.fy_px;
  const double r = std::hypot(mx, my);
  Eigen::Vector3d ray = Eigen::Vector3d::UnitZ();
  switch (in.model) {
    case ModelType::kPinhole: ray = Eigen::Vector3d(mx, my, 1.0).normalized(); break;
    case ModelType::kEquidistant:
    case ModelType::kKannalaBrandt: {
      double theta = r;
      if (in.model == ModelType::kKannalaBrandt) {
        if (r > kb_max_radius_ * (1.0 + kFovTolerance)) return std::nullopt;
        // r(theta) increases on [0, max_theta] (checked by ValidateOrThrow): bracketed Newton
        double lo = 0.0;
        double hi = max_theta_;
        theta = std::min(r, max_theta_);
        for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
          const double error = KbRadius(theta) - r;
          if (error > 0.0)
            hi = theta;
          else
            lo = theta;
          double next = theta - error / KbRadiusDerivative(theta);
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          if (std::fabs(next - theta) < kNewtonTolerance) {
            theta = next;
            break;
          }
          theta = next;
        }
      }
      if (theta > max_theta_ + kFovTolerance) return std::nullopt;
      const double s = r > 0.0 ? std::sin(theta) / r : 0.0;
      ray = Eigen::Vector3d(s * mx, s * my, std::cos(theta));
      break;
    }
    case ModelType::kDoubleSphere: {
      const double r2 = r * r;
      const double a = in.alpha;
      if (a > 0.5 && r2 > 1.0 / (2.0 * a - 1.0)) return std::nullopt;
      const double mz = (1.0 - a * a * r2) / (a * std::sqrt(1.0 - (2.0 * a - 1.0) * r2) + 1.0 - a);
      const double discriminant = mz * mz + (1.0 - in.xi * in.xi) * r2;
      if (discriminant < 0.0) return std::nullopt;
      const double scale = (mz * in.xi + std::sqrt(discriminant)) / (mz * mz + r2);
      ray = Eigen::Vector3d(scale * mx, scale * my, scale * mz - in.xi).normalized();
      break;
    }
  }
  if (AngleFromAxis(ray) > max_theta_ + kFovTolerance) return std::nullopt;
  return ray;
}

bool CameraModel::InImage(const Eigen::Vector2d& uv_px) const {
  return uv_px.x() >= -0.5 && uv_px.y() >= -0.5 && uv_px.x() < intrinsics_.width_px - 0.5 &&
         uv_px.y() < intrinsics_.height_px - 0.5;
}

}  // namespace tgrsim::camera_model
