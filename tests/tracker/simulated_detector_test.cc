#include "tracker/simulated_detector.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

std::vector<TruthBox> Crowd(double visibility) {
  std::vector<TruthBox> truth;
  for (int k = 0; k < 6; ++k) {
    truth.push_back({k + 1, {100.0 + 120.0 * k, 300.0, 60.0, 180.0}, {110.0 + 120.0 * k, 300.0, 40.0, 45.0}, visibility,
                     visibility});
  }
  return truth;
}

TEST(SimulatedDetectorTest, PerfectSettingReproducesTheGroundTruth) {
  SimulatedDetector detector(SimulatedDetectorConfig::Perfect(), 1024, 1024);
  const std::vector<TruthBox> truth = Crowd(0.3);
  const FrameDetections d = detector.Detect(truth);
  ASSERT_EQ(d.wb.size(), truth.size());
  ASSERT_EQ(d.hs.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    EXPECT_DOUBLE_EQ(d.wb[k].left, truth[k].wb.left);
    EXPECT_DOUBLE_EQ(d.wb[k].height, truth[k].wb.height);
    EXPECT_DOUBLE_EQ(d.hs[k].top, truth[k].hs.top);
    EXPECT_DOUBLE_EQ(d.wb_confidence[k], 1.0);
  }
  EXPECT_TRUE(detector.Detect(Crowd(0.0)).wb.empty());  // nothing visible, nothing found
}

TEST(SimulatedDetectorTest, RecallFallsWithVisibilityAndIsSeeded) {
  SimulatedDetectorConfig config;
  config.false_positives = 0.0;
  auto found = [&](double visibility, uint64_t seed) {
    config.seed = seed;
    SimulatedDetector detector(config, 1024, 1024);
    size_t n = 0;
    for (int t = 0; t < 500; ++t) n += detector.Detect(Crowd(visibility)).wb.size();
    return static_cast<double>(n) / 3000.0;
  };
  // linear ramp between visibility 0.15 and 0.6, recall 0.95
  EXPECT_NEAR(found(1.0, 1), 0.95, 0.02);
  EXPECT_NEAR(found(0.375, 1), 0.95 * 0.5, 0.03);
  EXPECT_EQ(found(0.1, 1), 0.0);
  EXPECT_EQ(found(0.5, 7), found(0.5, 7));
}

TEST(SimulatedDetectorTest, JitterIsProportionalToTheBoxSize) {
  SimulatedDetectorConfig config = SimulatedDetectorConfig::Perfect();
  config.jitter = 0.05;
  SimulatedDetector detector(config, 4096, 4096);
  double sum_sq = 0.0;
  int n = 0;
  for (int t = 0; t < 400; ++t) {
    for (const Tlwh& box : detector.Detect(Crowd(1.0)).wb) {
      const double dh = box.height / 180.0 - 1.0;
      sum_sq += dh * dh;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.05, 0.005);
}

TEST(SimulatedDetectorTest, BadValuesAreNamed) {
  SimulatedDetectorConfig config;
  config.recall = 1.5;
  try {
    SimulatedDetector detector(config, 100, 100);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "detector.recall must lie in [0, 1], got 1.5");
  }
}

}  // namespace
}  // namespace tgrsim::tracker
