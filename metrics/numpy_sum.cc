#include "metrics/numpy_sum.h"

namespace tgrsim::metrics {
namespace {
constexpr size_t kUnroll = 8;        // numpy's partial sums
constexpr size_t kBlockSize = 128;   // numpy's PW_BLOCKSIZE
}  // namespace

double NumpyPairwiseSum(const double* values, size_t n, size_t stride) {
  auto at = [&](size_t i) { return values[i * stride]; };
  if (n < kUnroll) {
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) sum += at(i);
    return sum;
  }
  if (n <= kBlockSize) {
    double r[kUnroll];
    for (size_t k = 0; k < kUnroll; ++k) r[k] = at(k);
    size_t i = kUnroll;
    for (; i < n - (n % kUnroll); i += kUnroll) {
      for (size_t k = 0; k < kUnroll; ++k) r[k] += at(i + k);
    }
    double sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) sum += at(i);
    return sum;
  }
  size_t half = n / 2;
  half -= half % kUnroll;
  return NumpyPairwiseSum(values, half, stride) + NumpyPairwiseSum(values + half * stride, n - half, stride);
}

}  // namespace tgrsim::metrics
