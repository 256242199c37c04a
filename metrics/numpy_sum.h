#pragma once

#include <cstddef>
#include <span>

namespace tgrsim::metrics {

// Sums n doubles exactly as numpy.sum does along a contiguous axis (numpy's pairwise summation:
// a plain loop below 8 values, 8 partial sums up to 128, halves beyond), so results built on row
// sums match TrackEval bit for bit.
double NumpyPairwiseSum(const double* values, size_t n, size_t stride = 1);

// One non-zero entry of a sparse array.
struct SparseEntry {
  size_t index{0};
  double value{0.0};
};

// Returns what NumpyPairwiseSum would return for an array of n values that is zero except at the
// given entries (sorted by index, distinct, all indices < n): numpy.sum of a matrix built only to
// be summed, without building it. Adding an exact zero never changes a partial sum.
double NumpyPairwiseSumSparse(std::span<const SparseEntry> entries, size_t n);

}  // namespace tgrsim::metrics
