#include "assignment/linear_assignment.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tgrsim::assignment {
namespace {

// Minimum total cost over every injective assignment of the smaller side, by enumeration.
double BruteForceMinimum(const std::vector<double>& cost, int rows, int cols) {
  const bool transpose = cols < rows;
  const int small = transpose ? cols : rows;
  const int large = transpose ? rows : cols;
  auto at = [&](int s, int l) {
    return transpose ? cost[static_cast<size_t>(l * cols + s)] : cost[static_cast<size_t>(s * cols + l)];
  };
  std::vector<int> choice(static_cast<size_t>(large));
  std::iota(choice.begin(), choice.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  // every permutation of the large side; its first `small` entries are an assignment
  do {
    double total = 0.0;
    for (int s = 0; s < small; ++s) total += at(s, choice[static_cast<size_t>(s)]);
    best = std::min(best, total);
  } while (std::next_permutation(choice.begin(), choice.end()));
  return best;
}

double TotalCost(const std::vector<double>& cost, int cols, const Assignment& a) {
  double total = 0.0;
  for (size_t k = 0; k < a.row_indices.size(); ++k) {
    total += cost[static_cast<size_t>(a.row_indices[k] * cols + a.col_indices[k])];
  }
  return total;
}

void ExpectValidAssignment(const Assignment& a, int rows, int cols) {
  ASSERT_EQ(a.row_indices.size(), static_cast<size_t>(std::min(rows, cols)));
  ASSERT_EQ(a.col_indices.size(), a.row_indices.size());
  std::vector<char> row_seen(static_cast<size_t>(rows), 0);
  std::vector<char> col_seen(static_cast<size_t>(cols), 0);
  for (size_t k = 0; k < a.row_indices.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(a.row_indices[k - 1], a.row_indices[k]) << "pairs must be sorted by row";
    }
    ASSERT_GE(a.row_indices[k], 0);
    ASSERT_LT(a.row_indices[k], rows);
    ASSERT_GE(a.col_indices[k], 0);
    ASSERT_LT(a.col_indices[k], cols);
    EXPECT_FALSE(row_seen[static_cast<size_t>(a.row_indices[k])]++);
    EXPECT_FALSE(col_seen[static_cast<size_t>(a.col_indices[k])]++);
  }
}

TEST(LinearAssignmentTest, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> size(1, 7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LinearAssignmentSolver solver;
  for (int trial = 0; trial < 1500; ++trial) {
    const int rows = size(rng);
    const int cols = size(rng);
    std::vector<double> cost(static_cast<size_t>(rows * cols));
    const int kind = trial % 4;
    for (double& value : cost) {
      if (kind == 0) value = unit(rng);                           // distinct reals
      if (kind == 1) value = std::floor(unit(rng) * 3.0);         // many ties
      if (kind == 2) value = unit(rng) < 0.6 ? 0.0 : -unit(rng);  // sparse, IoU-like
      if (kind == 3) value = 1e3 * unit(rng) - 500.0;             // wide range, negative
    }
    if (kind == 2 && rows > 1) std::fill(cost.begin(), cost.begin() + cols, 0.0);  // an all-zero row
    const Assignment& a = solver.Solve(cost, rows, cols);
    ExpectValidAssignment(a, rows, cols);
    EXPECT_NEAR(TotalCost(cost, cols, a), BruteForceMinimum(cost, rows, cols), 1e-9)
        << "trial " << trial << " (" << rows << " x " << cols << ")";
  }
}

TEST(LinearAssignmentTest, ReturnsTheSamePairsAsScipy) {
  std::ifstream stream(std::string(TGRSIM_TEST_DATA_DIR) + "/lsap/scipy_cases.json");
  ASSERT_TRUE(stream) << "fixture missing";
  const nlohmann::json fixture = nlohmann::json::parse(stream);
  LinearAssignmentSolver solver;
  int checked = 0;
  for (const auto& c : fixture.at("cases")) {
    const int rows = c.at("rows");
    const int cols = c.at("cols");
    const std::vector<double> cost = c.at("cost").get<std::vector<double>>();
    const Assignment& a = solver.Solve(cost, rows, cols);
    EXPECT_EQ(a.row_indices, c.at("row_ind").get<std::vector<int>>()) << "case " << checked << " " << c.at("kind");
    EXPECT_EQ(a.col_indices, c.at("col_ind").get<std::vector<int>>()) << "case " << checked << " " << c.at("kind");
    ++checked;
  }
  EXPECT_EQ(checked, 600);
}

TEST(LinearAssignmentTest, ConstantMatrixGivesTheIdentity) {
  // SciPy fills its column scan in reverse so that a constant matrix gives the identity
  const std::vector<double> zeros(12, 0.0);
  const Assignment wide = SolveLinearSumAssignment(zeros, 3, 4);
  EXPECT_EQ(wide.row_indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(wide.col_indices, (std::vector<int>{0, 1, 2}));
  const Assignment tall = SolveLinearSumAssignment(zeros, 4, 3);
  EXPECT_EQ(tall.row_indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(tall.col_indices, (std::vector<int>{0, 1, 2}));
}

TEST(LinearAssignmentTest, MaximizeNegatesTheCosts) {
  const std::vector<double> score = {1.0, 0.9, 0.95, 0.1};
  LinearAssignmentSolver solver;
  const Assignment& a = solver.SolveMaximize(score, 2, 2);
  EXPECT_EQ(a.col_indices, (std::vector<int>{1, 0}));  // 0.9 + 0.95 > 1.0 + 0.1
}

TEST(LinearAssignmentTest, EmptyMatrixGivesNoPairs) {
  EXPECT_TRUE(SolveLinearSumAssignment({}, 0, 5).row_indices.empty());
  EXPECT_TRUE(SolveLinearSumAssignment({}, 3, 0).row_indices.empty());
}

TEST(LinearAssignmentTest, InvalidMatricesAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SolveLinearSumAssignment(std::vector<double>{0.0, nan}, 1, 2), std::invalid_argument);
  EXPECT_THROW(SolveLinearSumAssignment(std::vector<double>{0.0, -inf}, 1, 2), std::invalid_argument);
  EXPECT_THROW(SolveLinearSumAssignment(std::vector<double>{inf, inf}, 1, 2), std::invalid_argument);
  EXPECT_THROW(SolveLinearSumAssignment(std::vector<double>{1.0, 2.0, 3.0}, 2, 2), std::invalid_argument);
  // +inf marks a forbidden pair; a feasible matrix still solves around it
  const Assignment a = SolveLinearSumAssignment(std::vector<double>{inf, 1.0, 2.0, inf}, 2, 2);
  EXPECT_EQ(a.col_indices, (std::vector<int>{1, 0}));
}

}  // namespace
}  // namespace tgrsim::assignment
