#include "metrics/reid_metrics.h"

#include <gtest/gtest.h>

namespace tgrsim::metrics {
namespace {

ReidSample Sample(int identity, int camera, int frame, float x, float y) {
  ReidSample s;
  s.identity = identity;
  s.camera = camera;
  s.sequence = 1;
  s.frame = frame;
  s.feature = Eigen::Vector2f(x, y);
  return s;
}

// Distances and rankings worked out by hand (cosine distance of 2-d features).
TEST(ReidMetricsTest, CrossCameraProtocolByHand) {
  const std::vector<ReidSample> gallery = {
      Sample(1, 1, 1, 1.0f, 0.0f),   // A: same identity and camera as query 1: left out for it
      Sample(2, 2, 1, 0.9f, 0.1f),   // B
      Sample(1, 2, 1, 0.7f, 0.7f),   // C
      Sample(3, 2, 1, 0.0f, 1.0f)};  // D
  const std::vector<ReidSample> queries = {
      Sample(1, 1, 5, 1.0f, 0.0f),   // B (0.006), C (0.293), D (1): matches 0 1 0 -> AP 1/2, INP 1/2
      Sample(2, 1, 5, 0.0f, 1.0f),   // D (0), C (0.293), B (0.890), A (1): 0 0 1 0 -> AP 1/3, INP 1/3
      Sample(1, 3, 5, 1.0f, 0.0f),   // A (0), B, C, D: 1 0 1 0 -> AP (1 + 2/3) / 2, INP 2/3
      Sample(4, 1, 5, 1.0f, 1.0f)};  // no true match: not scored
  const ReidScores s = EvaluateCrossCamera(queries, gallery);
  EXPECT_EQ(s.queries, 3);
  EXPECT_NEAR(s.rank1, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.rank5, 1.0, 1e-12);
  EXPECT_NEAR(s.map, (0.5 + 1.0 / 3.0 + (1.0 + 2.0 / 3.0) / 2.0) / 3.0, 1e-9);
  EXPECT_NEAR(s.minp, (0.5 + 1.0 / 3.0 + 2.0 / 3.0) / 3.0, 1e-9);
}

TEST(ReidMetricsTest, WithinRoundProtocolByHand) {
  // group 1, round 1: frames 1 (gallery: 11 at (1, 0), 12 at (0, 1)) and 3 (queries)
  const std::vector<ReidSample> samples = {Sample(11, 1, 1, 1.0f, 0.0f), Sample(12, 1, 1, 0.0f, 1.0f),
                                           Sample(11, 1, 3, 0.9f, 0.2f),   // nearest 11: right
                                           Sample(12, 1, 3, 0.8f, 0.3f),   // nearest 11 (cos 0.94 vs 0.35): wrong
                                           Sample(21, 2, 1, 1.0f, 0.0f)};  // a round with one person: no ranking
  const ReidScores s = EvaluateWithinRound(samples);
  EXPECT_EQ(s.queries, 2);
  EXPECT_DOUBLE_EQ(s.rank1, 0.5);
  EXPECT_DOUBLE_EQ(s.rank5, 1.0);
  EXPECT_DOUBLE_EQ(s.map, 0.75);  // reciprocal ranks 1 and 1/2
}

TEST(ReidMetricsTest, WithinRoundDistancesByHand) {
  // gallery (frames before the middle, frame 7): 11 = {(1, 0), (0, 1)}, 12 = {(0, 1), (0, 1)}
  const std::vector<ReidSample> samples = {Sample(11, 1, 1, 1.0f, 0.0f), Sample(11, 1, 2, 0.0f, 2.0f),
                                           Sample(12, 1, 1, 0.0f, 1.0f), Sample(12, 1, 2, 0.0f, 1.0f),
                                           Sample(11, 1, 7, 1.0f, 0.0f),   // to 11: (0 + 1) / 2, to 12: 1
                                           Sample(12, 1, 8, 3.0f, 0.0f),   // to 11: 0.5, to 12: 1
                                           Sample(11, 1, 9, 1.0f, 0.0f),   // as frame 7
                                           Sample(12, 1, 9, 0.0f, 1.0f)};  // to 11: 0.5, to 12: 0
  const ReidDistances d = WithinRoundDistances(samples);
  ASSERT_EQ(d.same.size(), 4u);
  ASSERT_EQ(d.different.size(), 4u);
  const std::vector<double> same = {0.5, 1.0, 0.5, 0.0};
  const std::vector<double> different = {1.0, 0.5, 1.0, 0.5};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(d.same[k], same[k], 1e-7) << k;
    EXPECT_NEAR(d.different[k], different[k], 1e-7) << k;
  }
  // a gallery of one crop: 11 = {(1, 0)}
  EXPECT_NEAR(WithinRoundDistances(samples, 1).same[0], 0.0, 1e-7);
}

TEST(ReidMetricsTest, CosineDistance) {
  EXPECT_NEAR(CosineDistance(Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 2)), 1.0, 1e-12);
  EXPECT_NEAR(CosineDistance(Eigen::Vector2f(1, 1), Eigen::Vector2f(2, 2)), 0.0, 1e-7);
  EXPECT_EQ(CosineDistance(Eigen::Vector2f(0, 0), Eigen::Vector2f(2, 2)), 1.0);
}

}  // namespace
}  // namespace tgrsim::metrics
