#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracker/detection.h"

namespace tgrsim::tracker {

// The ground truth of one person in one frame, as a detector model sees it.
struct TruthBox {
  int id{0};
  Tlwh wb;                 // whole-body box (the sequence's amodal box, clipped to the field of view)
  Tlwh hs;                 // head-shoulder box (width 0 when there is none)
  double visibility{1.0};  // whole body: the share of its silhouette inside the view and unoccluded
  double hs_visibility{1.0};
};

// A detector's output for one frame: whole-body and head-shoulder boxes with confidences, as the
// authors' two YOLOv5 detectors give them, and (once embedded, or read from deep_sort feature
// files) one appearance feature per box.
struct FrameDetections {
  std::vector<Tlwh> wb;
  std::vector<double> wb_confidence;
  std::vector<Tlwh> hs;
  std::vector<double> hs_confidence;
  std::vector<Eigen::VectorXf> wb_feature;  // empty, or one per wb box
  std::vector<Eigen::VectorXf> hs_feature;  // empty, or one per hs box
};

}  // namespace tgrsim::tracker
