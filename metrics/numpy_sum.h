#pragma once

#include <cstddef>

namespace tgrsim::metrics {

// Sums n doubles exactly as numpy.sum does along a contiguous axis (numpy's pairwise summation:
// a plain loop below 8 values, 8 partial sums up to 128, halves beyond), so results built on row
// sums match TrackEval bit for bit.
double NumpyPairwiseSum(const double* values, size_t n, size_t stride = 1);

}  // namespace tgrsim::metrics
