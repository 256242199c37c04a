#pragma once

#include <span>
#include <vector>

#include "dataset/mot_file.h"

namespace tgrsim::metrics {

// Fills `iou` (row-major, gt x tracker) with the IoU of (x, y, w, h) boxes exactly as TrackEval's
// _calculate_box_ious computes it: corners x2 = x + w, areas from the corners, zero where an area
// or the union is not above machine epsilon.
void ComputeBoxIou(std::span<const dataset::MotRow* const> gt, std::span<const dataset::MotRow* const> tracker,
                   std::vector<double>& iou);

// IoU of two boxes, as ComputeBoxIou computes each entry.
double BoxIou(const dataset::MotRow& a, const dataset::MotRow& b);

}  // namespace tgrsim::metrics
