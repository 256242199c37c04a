#pragma once

#include <vector>

#include <Eigen/Core>

namespace tgrsim::tracker {

// An image box: left, top, width, height (px), as MOTChallenge writes it.
struct Tlwh {
  double left{0.0};
  double top{0.0};
  double width{0.0};
  double height{0.0};

  double Right() const { return left + width; }
  double Bottom() const { return top + height; }
  double Area() const { return width * height; }
  // deep_sort's measurement: centre x, y, aspect ratio w / h, height.
  Eigen::Vector4d ToXyah() const { return {left + 0.5 * width, top + 0.5 * height, width / height, height}; }
  static Tlwh FromXyah(const Eigen::Vector4d& xyah);
};

// Area of the intersection of two boxes (0 when they do not overlap).
double IntersectionArea(const Tlwh& a, const Tlwh& b);

// Intersection over union (deep_sort's iou: 0 for boxes without overlap).
double Iou(const Tlwh& a, const Tlwh& b);

// A feature as a unit vector in double (a zero vector stays zero: its cosine distance is 1 to
// everything).
Eigen::VectorXd UnitVector(const Eigen::VectorXf& feature);

// One detection given to a tracker: the whole-body box, its confidence and its appearance feature
// (for TGRMPT the fused [f_wb, f_hs] vector; empty for trackers without appearance).
struct Detection {
  Tlwh box;
  double confidence{1.0};
  Eigen::VectorXf feature;
};

}  // namespace tgrsim::tracker
