#include "assignment/linear_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tgrsim::assignment {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

const Assignment& LinearAssignmentSolver::Solve(std::span<const double> cost, int num_rows, int num_cols) {
  return SolveImpl(cost, num_rows, num_cols, /*maximize=*/false);
}

const Assignment& LinearAssignmentSolver::SolveMaximize(std::span<const double> score, int num_rows, int num_cols) {
  return SolveImpl(score, num_rows, num_cols, /*maximize=*/true);
}

// One shortest augmenting path from `row` (Crouse 2016, algorithm 1 as SciPy implements it).
// Returns the sink column, or -1 when no finite path exists.
int LinearAssignmentSolver::AugmentingPath(int nc, const double* cost, int row) {
  double min_value = 0.0;
  int num_remaining = nc;
  // reverse order, so that a constant matrix gives the identity assignment (as SciPy)
  for (int it = 0; it < nc; ++it) remaining_[it] = nc - it - 1;
  std::fill(sr_.begin(), sr_.end(), 0);
  std::fill(sc_.begin(), sc_.end(), 0);
  std::fill(shortest_path_costs_.begin(), shortest_path_costs_.end(), kInfinity);

  int i = row;
  int sink = -1;
  while (sink == -1) {
    int index = -1;
    double lowest = kInfinity;
    sr_[i] = 1;
    const double* cost_row = cost + static_cast<size_t>(i) * static_cast<size_t>(nc);
    for (int it = 0; it < num_remaining; ++it) {
      const int j = remaining_[it];
      const double r = min_value + cost_row[j] - u_[i] - v_[j];
      if (r < shortest_path_costs_[j]) {
        path_[j] = i;
        shortest_path_costs_[j] = r;
      }
      // among equal costs prefer a column that ends the path (an unassigned one)
      if (shortest_path_costs_[j] < lowest || (shortest_path_costs_[j] == lowest && row4col_[j] == -1)) {
        lowest = shortest_path_costs_[j];
        index = it;
      }
    }
    min_value = lowest;
    if (min_value == kInfinity) return -1;
    const int j = remaining_[index];
    if (row4col_[j] == -1) {
      sink = j;
    } else {
      i = row4col_[j];
    }
    sc_[j] = 1;
    remaining_[index] = remaining_[--num_remaining];
  }
  min_value_ = min_value;
  return sink;
}

const Assignment& LinearAssignmentSolver::SolveImpl(std::span<const double> cost_in, int num_rows, int num_cols, bool maximize) {
  if (num_rows < 0 || num_cols < 0 || cost_in.size() != static_cast<size_t>(num_rows) * static_cast<size_t>(num_cols)) {
    throw std::invalid_argument("linear assignment: matrix of " + std::to_string(cost_in.size()) + " entries is not " +
                                std::to_string(num_rows) + " x " + std::to_string(num_cols));
  }
  result_.row_indices.clear();
  result_.col_indices.clear();
  if (num_rows == 0 || num_cols == 0) return result_;

  int nr = num_rows;
  int nc = num_cols;
  const bool transpose = nc < nr;
  const double* cost = cost_in.data();
  if (transpose || maximize) {
    transposed_.resize(cost_in.size());
    if (transpose) {
      for (int i = 0; i < nr; ++i) {
        for (int j = 0; j < nc; ++j) {
          transposed_[static_cast<size_t>(j) * nr + i] = cost_in[static_cast<size_t>(i) * nc + j];
        }
      }
      std::swap(nr, nc);
    } else {
      std::copy(cost_in.begin(), cost_in.end(), transposed_.begin());
    }
    if (maximize) {
      for (double& value : transposed_) value = -value;
    }
    cost = transposed_.data();
  }
  const size_t size = static_cast<size_t>(nr) * static_cast<size_t>(nc);
  for (size_t k = 0; k < size; ++k) {
    if (std::isnan(cost[k]) || cost[k] == -kInfinity) {
      throw std::invalid_argument("linear assignment: matrix contains NaN or -inf");
    }
  }

  u_.assign(nr, 0.0);
  v_.assign(nc, 0.0);
  shortest_path_costs_.assign(nc, kInfinity);
  path_.assign(nc, -1);
  col4row_.assign(nr, -1);
  row4col_.assign(nc, -1);
  sr_.assign(nr, 0);
  sc_.assign(nc, 0);
  remaining_.assign(nc, 0);

  for (int cur_row = 0; cur_row < nr; ++cur_row) {
    const int sink = AugmentingPath(nc, cost, cur_row);
    if (sink < 0) throw std::invalid_argument("linear assignment: cost matrix is infeasible");
    const double min_value = min_value_;

    // update the dual variables
    u_[cur_row] += min_value;
    for (int i = 0; i < nr; ++i) {
      if (sr_[i] && i != cur_row) u_[i] += min_value - shortest_path_costs_[col4row_[i]];
    }
    for (int j = 0; j < nc; ++j) {
      if (sc_[j]) v_[j] -= min_value - shortest_path_costs_[j];
    }

    // augment the previous solution along the path
    int j = sink;
    while (true) {
      const int i = path_[j];
      row4col_[j] = i;
      std::swap(col4row_[i], j);
      if (i == cur_row) break;
    }
  }

  result_.row_indices.resize(nr);
  result_.col_indices.resize(nr);
  if (transpose) {
    // pairs sorted by original row, which is the transposed problem's column
    order_.resize(nr);
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return col4row_[a] < col4row_[b]; });
    for (int k = 0; k < nr; ++k) {
      result_.row_indices[k] = col4row_[order_[k]];
      result_.col_indices[k] = order_[k];
    }
  } else {
    for (int i = 0; i < nr; ++i) {
      result_.row_indices[i] = i;
      result_.col_indices[i] = col4row_[i];
    }
  }
  return result_;
}

Assignment SolveLinearSumAssignment(std::span<const double> cost, int num_rows, int num_cols) {
  LinearAssignmentSolver solver;
  return solver.Solve(cost, num_rows, num_cols);
}

}  // namespace tgrsim::assignment
