#include "tracker/simulated_detector.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

std::vector<TruthBox> Crowd(double visibility) {
  std::vector<TruthBox> truth;
  for (int k = 0; k < 6; ++k) {
    truth.push_back(
        {k + 1, {100.0 + 120.0 * k, 300.0, 60.0, 180.0}, {110.0 + 120.0 * k, 300.0, 40.0, 45.0}, visibility, visibility});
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
  // linear ramp between visibility 0.15 and 0.65, recall 0.95
  EXPECT_NEAR(found(1.0, 1), 0.95, 0.02);
  EXPECT_NEAR(found(0.4, 1), 0.95 * 0.5, 0.03);
  EXPECT_EQ(found(0.1, 1), 0.0);
  EXPECT_EQ(found(0.5, 7), found(0.5, 7));
}

// One person per frame, many frames: detection rate and mean confidence.
struct Rates {
  double recall{0.0};
  double mean_confidence{0.0};
  double above_08{0.0};  // share of detections TGRMPT's wb threshold keeps
};

Rates Measure(const TruthBox& person, uint64_t seed = 3) {
  SimulatedDetectorConfig config;
  config.false_positives = 0.0;
  config.jitter = 0.0;
  config.seed = seed;
  SimulatedDetector detector(config, 1024, 1024);
  constexpr int kFrames = 4000;
  Rates r;
  int n = 0;
  for (int t = 0; t < kFrames; ++t) {
    const FrameDetections d = detector.Detect({person});
    for (const double c : d.wb_confidence) {
      ++n;
      r.mean_confidence += c;
      r.above_08 += c >= 0.8 ? 1.0 : 0.0;
    }
  }
  r.recall = static_cast<double>(n) / kFrames;
  if (n > 0) {
    r.mean_confidence /= n;
    r.above_08 /= n;
  }
  return r;
}

TEST(SimulatedDetectorTest, RecallAndConfidenceFallWithTruncationOcclusionAndSize) {
  // quality q = ramp(visibility; 0.15, 0.65) x ramp(height; 16, 48) x ramp(width; 4, 16);
  // recall 0.95 q, confidence 0.9 (0.6 + 0.4 q) + N(0, 0.05)
  const Rates whole = Measure({1, {500.0, 300.0, 60.0, 180.0}, {}, 1.0, 1.0});
  EXPECT_NEAR(whole.recall, 0.95, 0.015);
  EXPECT_NEAR(whole.mean_confidence, 0.9, 0.005);
  EXPECT_GT(whole.above_08, 0.95);
  // half cut off by the image border: the box covers the part inside, visibility 0.5, q = 0.7
  const Rates half = Measure({1, {0.0, 300.0, 30.0, 180.0}, {}, 0.5, 0.5});
  EXPECT_NEAR(half.recall, 0.95 * 0.7, 0.025);
  EXPECT_NEAR(half.mean_confidence, 0.9 * (0.6 + 0.4 * 0.7), 0.005);
  // a narrow box, fully visible: width 10 px, q = 0.5
  const Rates narrow = Measure({1, {500.0, 300.0, 10.0, 180.0}, {}, 1.0, 1.0});
  EXPECT_NEAR(narrow.recall, 0.95 * 0.5, 0.025);
  EXPECT_NEAR(narrow.mean_confidence, 0.9 * 0.8, 0.005);
  // a small (far) person: 32 px high, q = 0.5
  const Rates small = Measure({1, {500.0, 300.0, 16.0, 32.0}, {}, 1.0, 1.0});
  EXPECT_NEAR(small.recall, 0.95 * 0.5, 0.025);
  // a sliver at the border (visibility under visibility_zero, 6 px wide): never found
  EXPECT_EQ(Measure({1, {1018.0, 300.0, 6.0, 120.0}, {}, 0.08, 0.0}).recall, 0.0);
  // mostly cut off (visibility 0.3, q = 0.3): found now and then, and almost never above 0.8
  const Rates cut = Measure({1, {0.0, 300.0, 18.0, 180.0}, {}, 0.3, 0.3});
  EXPECT_NEAR(cut.recall, 0.95 * 0.3, 0.025);
  EXPECT_LT(cut.above_08, 0.01);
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
