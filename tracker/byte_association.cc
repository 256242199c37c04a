#include "tracker/byte_association.h"

#include <algorithm>

namespace tgrsim::tracker {

double ByteIou(const Tlwh& a, const Tlwh& b) {
  // tlbr with the +1 pixel convention of cython_bbox.bbox_overlaps
  const double iw = std::min(a.Right(), b.Right()) - std::max(a.left, b.left) + 1.0;
  if (iw <= 0.0) return 0.0;
  const double ih = std::min(a.Bottom(), b.Bottom()) - std::max(a.top, b.top) + 1.0;
  if (ih <= 0.0) return 0.0;
  const double area_a = (a.width + 1.0) * (a.height + 1.0);
  const double area_b = (b.width + 1.0) * (b.height + 1.0);
  return iw * ih / (area_a + area_b - iw * ih);
}

std::vector<std::pair<int, int>> LapjvPairs(assignment::LinearAssignmentSolver& solver, const std::vector<double>& cost, int rows,
                                            int cols, double limit) {
  std::vector<std::pair<int, int>> pairs;
  if (rows == 0 || cols == 0) return pairs;
  const int n = rows + cols;
  std::vector<double> extended(static_cast<size_t>(n) * static_cast<size_t>(n), limit / 2.0);
  for (int r = rows; r < n; ++r) {
    for (int c = cols; c < n; ++c) extended[static_cast<size_t>(r) * static_cast<size_t>(n) + static_cast<size_t>(c)] = 0.0;
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      extended[static_cast<size_t>(r) * static_cast<size_t>(n) + static_cast<size_t>(c)] =
          cost[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)];
    }
  }
  const assignment::Assignment& a = solver.Solve(extended, n, n);
  for (size_t k = 0; k < a.row_indices.size(); ++k) {
    if (a.row_indices[k] < rows && a.col_indices[k] < cols) pairs.emplace_back(a.row_indices[k], a.col_indices[k]);
  }
  return pairs;
}

}  // namespace tgrsim::tracker
