#include "metrics/box_iou.h"

#include <algorithm>
#include <limits>

namespace tgrsim::metrics {

double BoxIou(const dataset::MotRow& a, const dataset::MotRow& b) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double ax2 = a.x + a.width;
  const double ay2 = a.y + a.height;
  const double bx2 = b.x + b.width;
  const double by2 = b.y + b.height;
  const double inter_w = std::max(std::min(ax2, bx2) - std::max(a.x, b.x), 0.0);
  const double inter_h = std::max(std::min(ay2, by2) - std::max(a.y, b.y), 0.0);
  double intersection = inter_w * inter_h;
  const double area_a = (ax2 - a.x) * (ay2 - a.y);
  const double area_b = (bx2 - b.x) * (by2 - b.y);
  double union_area = area_a + area_b - intersection;
  if (area_a <= kEps || area_b <= kEps || union_area <= kEps) intersection = 0.0;
  if (union_area <= kEps) union_area = 1.0;
  return intersection / union_area;
}

void ComputeBoxIou(std::span<const dataset::MotRow* const> gt, std::span<const dataset::MotRow* const> tracker,
                   std::vector<double>& iou) {
  iou.resize(gt.size() * tracker.size());
  for (size_t i = 0; i < gt.size(); ++i) {
    for (size_t j = 0; j < tracker.size(); ++j) iou[i * tracker.size() + j] = BoxIou(*gt[i], *tracker[j]);
  }
}

}  // namespace tgrsim::metrics
