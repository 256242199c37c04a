#include "metrics/numpy_sum.h"

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tgrsim::metrics {
namespace {

double FromHex(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

TEST(NumpyPairwiseSumTest, EqualsNumpyBitForBit) {
  std::ifstream stream(std::string(TGRSIM_TEST_DATA_DIR) + "/numpy/row_sums.json");
  ASSERT_TRUE(stream) << "fixture missing";
  const nlohmann::json fixture = nlohmann::json::parse(stream);
  int differs_from_loop = 0;
  for (const auto& c : fixture.at("cases")) {
    std::vector<double> values;
    for (const auto& v : c.at("values")) values.push_back(FromHex(v.get<std::string>()));
    const double expected = FromHex(c.at("sum").get<std::string>());
    EXPECT_EQ(NumpyPairwiseSum(values.data(), values.size()), expected) << values.size() << " values";
    double loop = 0.0;
    for (const double v : values) loop += v;
    differs_from_loop += loop != expected;
  }
  EXPECT_GT(differs_from_loop, 0) << "the fixture should show where a plain loop differs";
}

TEST(NumpyPairwiseSumTest, SparseFormEqualsTheDenseSum) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const size_t n = 1 + static_cast<size_t>(unit(rng) * (trial < 150 ? 300 : 5000));
    const double density = unit(rng);
    std::vector<double> dense(n, 0.0);
    std::vector<SparseEntry> sparse;
    for (size_t i = 0; i < n; ++i) {
      if (unit(rng) < density) {
        dense[i] = unit(rng) * 100.0;
        sparse.push_back({i, dense[i]});
      }
    }
    EXPECT_EQ(NumpyPairwiseSumSparse(sparse, n), NumpyPairwiseSum(dense.data(), n)) << "n " << n;
  }
}

TEST(NumpyPairwiseSumTest, HonoursStride) {
  const double values[] = {1.0, 100.0, 2.0, 100.0, 3.0, 100.0};
  EXPECT_EQ(NumpyPairwiseSum(values, 3, 2), 6.0);
}

}  // namespace
}  // namespace tgrsim::metrics
