#pragma once

#include <span>
#include <vector>

namespace tgrsim::assignment {

// Pairs of a rectangular assignment, sorted by row: row_indices[k] is matched to col_indices[k].
struct Assignment {
  std::vector<int> row_indices;
  std::vector<int> col_indices;
};

// Rectangular linear-sum assignment that reproduces scipy.optimize.linear_sum_assignment
// (SciPy's shortest augmenting path solver after Crouse 2016), pair for pair, including which of
// several tied optima it returns: same scan order, same tie rules, same floating-point operations.
// Keeps its work buffers between calls, so one solver per thread is cheap for many small matrices.
class LinearAssignmentSolver {
 public:
  // Minimises the total cost over min(num_rows, num_cols) pairs of a row-major matrix.
  // Throws std::invalid_argument for NaN or -inf entries, a size mismatch, or no finite solution.
  const Assignment& Solve(std::span<const double> cost, int num_rows, int num_cols);

  // As Solve, but maximises the total (SciPy's maximize=True: the costs are negated first).
  const Assignment& SolveMaximize(std::span<const double> score, int num_rows, int num_cols);

 private:
  const Assignment& SolveImpl(std::span<const double> cost, int num_rows, int num_cols, bool maximize);
  int AugmentingPath(int nc, const double* cost, int row);

  Assignment result_;
  std::vector<double> transposed_;
  std::vector<double> u_, v_, shortest_path_costs_;
  std::vector<int> path_, col4row_, row4col_, remaining_, order_;
  std::vector<char> sr_, sc_;
  double min_value_{0.0};
};

// Convenience form of LinearAssignmentSolver::Solve for one-off problems.
Assignment SolveLinearSumAssignment(std::span<const double> cost, int num_rows, int num_cols);

}  // namespace tgrsim::assignment
