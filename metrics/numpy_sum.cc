#include "metrics/numpy_sum.h"

#include <algorithm>

namespace tgrsim::metrics {
namespace {
constexpr size_t kUnroll = 8;       // numpy's partial sums
constexpr size_t kBlockSize = 128;  // numpy's PW_BLOCKSIZE
// The sparse twin of NumpyPairwiseSum over positions [begin, begin + n): same tree, zeros skipped.
double SparseSum(std::span<const SparseEntry> entries, size_t begin, size_t n) {
  if (entries.empty()) return 0.0;
  if (n < kUnroll) {
    double sum = 0.0;
    for (const SparseEntry& e : entries) sum += e.value;
    return sum;
  }
  if (n <= kBlockSize) {
    // partial sum k collects positions begin + k (mod 8) below the last whole group of 8
    const size_t unrolled_end = begin + n - (n % kUnroll);
    double r[kUnroll] = {0, 0, 0, 0, 0, 0, 0, 0};
    size_t k = 0;
    for (; k < entries.size() && entries[k].index < unrolled_end; ++k)
      r[(entries[k].index - begin) % kUnroll] += entries[k].value;
    double sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; k < entries.size(); ++k) sum += entries[k].value;
    return sum;
  }
  size_t half = n / 2;
  half -= half % kUnroll;
  const auto split = std::lower_bound(entries.begin(), entries.end(), begin + half,
                                      [](const SparseEntry& e, size_t index) { return e.index < index; });
  const auto left = static_cast<size_t>(split - entries.begin());
  return SparseSum(entries.first(left), begin, half) + SparseSum(entries.subspan(left), begin + half, n - half);
}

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

double NumpyPairwiseSumSparse(std::span<const SparseEntry> entries, size_t n) { return SparseSum(entries, 0, n); }

}  // namespace tgrsim::metrics
