#include "tracker/pairing.h"

#include "assignment/linear_assignment.h"

namespace tgrsim::tracker {

std::vector<int> PairWholeBodyHeadShoulder(const std::vector<Tlwh>& wb, const std::vector<Tlwh>& hs, double max_cost) {
  const int rows = static_cast<int>(wb.size());
  const int cols = static_cast<int>(hs.size());
  std::vector<int> partner(wb.size(), -1);
  if (rows == 0 || cols == 0) return partner;
  std::vector<double> cost(static_cast<size_t>(rows) * static_cast<size_t>(cols));
  auto at = [&](int i, int j) -> double& {
    return cost[static_cast<size_t>(i) * static_cast<size_t>(cols) + static_cast<size_t>(j)];
  };
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double area = hs[static_cast<size_t>(j)].Area();
      at(i, j) = area > 0.0 ? 1.0 - IntersectionArea(wb[static_cast<size_t>(i)], hs[static_cast<size_t>(j)]) / area : 1.0;
    }
  }
  const double demoted = max_cost + 0.01;
  // a wb box with several candidate hs boxes: only the largest keeps its cost
  for (int i = 0; i < rows; ++i) {
    int best = -1;
    int candidates = 0;
    for (int j = 0; j < cols; ++j) {
      if (at(i, j) > max_cost) continue;
      ++candidates;
      if (best < 0 || hs[static_cast<size_t>(j)].Area() > hs[static_cast<size_t>(best)].Area()) best = j;
    }
    if (candidates < 2) continue;
    for (int j = 0; j < cols; ++j) {
      if (j != best && at(i, j) <= max_cost) at(i, j) = demoted;
    }
  }
  // an hs box with several candidate wb boxes: only the smallest keeps its cost
  for (int j = 0; j < cols; ++j) {
    int best = -1;
    int candidates = 0;
    for (int i = 0; i < rows; ++i) {
      if (at(i, j) > max_cost) continue;
      ++candidates;
      if (best < 0 || wb[static_cast<size_t>(i)].Area() < wb[static_cast<size_t>(best)].Area()) best = i;
    }
    if (candidates < 2) continue;
    for (int i = 0; i < rows; ++i) {
      if (i != best && at(i, j) <= max_cost) at(i, j) = demoted;
    }
  }
  const assignment::Assignment pairs = assignment::SolveLinearSumAssignment(cost, rows, cols);
  for (size_t k = 0; k < pairs.row_indices.size(); ++k) {
    const int i = pairs.row_indices[k];
    const int j = pairs.col_indices[k];
    if (at(i, j) <= max_cost) partner[static_cast<size_t>(i)] = j;
  }
  return partner;
}

}  // namespace tgrsim::tracker
