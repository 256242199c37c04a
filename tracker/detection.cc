#include "tracker/detection.h"

#include <algorithm>

namespace tgrsim::tracker {

Tlwh Tlwh::FromXyah(const Eigen::Vector4d& xyah) {
  const double h = xyah[3];
  const double w = xyah[2] * h;
  return {xyah[0] - 0.5 * w, xyah[1] - 0.5 * h, w, h};
}

double IntersectionArea(const Tlwh& a, const Tlwh& b) {
  const double w = std::min(a.Right(), b.Right()) - std::max(a.left, b.left);
  const double h = std::min(a.Bottom(), b.Bottom()) - std::max(a.top, b.top);
  return std::max(0.0, w) * std::max(0.0, h);
}

double Iou(const Tlwh& a, const Tlwh& b) {
  const double intersection = IntersectionArea(a, b);
  const double union_area = a.Area() + b.Area() - intersection;
  return union_area > 0.0 ? intersection / union_area : 0.0;
}

Eigen::VectorXd UnitVector(const Eigen::VectorXf& feature) {
  Eigen::VectorXd v = feature.cast<double>();
  const double norm = v.norm();
  if (norm > 0.0) v /= norm;
  return v;
}

}  // namespace tgrsim::tracker
