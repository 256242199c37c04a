#include "tracker/kalman_filter.h"

#include <gtest/gtest.h>

namespace tgrsim::tracker {
namespace {

// Hand-derived: with a diagonal start, each coordinate and its velocity form a 2 x 2 block.
TEST(KalmanFilterTest, InitiatePredictUpdateAsDerivedByHand) {
  const KalmanFilter kf;
  const BoxXyah z0(100.0, 200.0, 0.5, 80.0);
  const KalmanFilter::Gaussian s0 = kf.Initiate(z0);
  // std: 2 h / 20 = 8 px for x, y, h; 1e-2 for a; 10 h / 160 = 5 px/frame for velocities; 1e-5
  EXPECT_DOUBLE_EQ(s0.covariance(0, 0), 64.0);
  EXPECT_DOUBLE_EQ(s0.covariance(2, 2), 1e-4);
  EXPECT_DOUBLE_EQ(s0.covariance(4, 4), 25.0);
  EXPECT_DOUBLE_EQ(s0.covariance(6, 6), 1e-10);
  EXPECT_DOUBLE_EQ(s0.covariance(0, 4), 0.0);

  const KalmanFilter::Gaussian s1 = kf.Predict(s0);
  // P' = F P F^T + Q: var(x) = 64 + 25 + (80/20)^2, cov(x, vx) = 25, var(vx) = 25 + (80/160)^2
  EXPECT_DOUBLE_EQ(s1.covariance(0, 0), 105.0);
  EXPECT_DOUBLE_EQ(s1.covariance(0, 4), 25.0);
  EXPECT_DOUBLE_EQ(s1.covariance(4, 4), 25.25);
  EXPECT_DOUBLE_EQ(s1.mean[0], 100.0);

  // measurement 4 px to the right: S = 105 + 16, gain (105, 25) / 121
  const KalmanFilter::Gaussian s2 = kf.Update(s1, BoxXyah(104.0, 200.0, 0.5, 80.0));
  EXPECT_NEAR(s2.mean[0], 100.0 + 4.0 * 105.0 / 121.0, 1e-12);
  EXPECT_NEAR(s2.mean[4], 4.0 * 25.0 / 121.0, 1e-12);
  EXPECT_NEAR(s2.mean[1], 200.0, 1e-12);
  EXPECT_NEAR(s2.covariance(0, 0), 105.0 - 105.0 * 105.0 / 121.0, 1e-9);
  EXPECT_NEAR(s2.covariance(0, 4), 25.0 - 105.0 * 25.0 / 121.0, 1e-9);
  EXPECT_NEAR(s2.covariance(4, 4), 25.25 - 25.0 * 25.0 / 121.0, 1e-9);

  // gating: squared Mahalanobis distance, here one coordinate off by 11 px with S = 121: 1
  EXPECT_NEAR(kf.GatingDistance(s1, BoxXyah(111.0, 200.0, 0.5, 80.0)), 1.0, 1e-12);
}

TEST(KalmanFilterTest, ConstantVelocityIsLearned) {
  const KalmanFilter kf;
  KalmanFilter::Gaussian s = kf.Initiate(BoxXyah(0.0, 0.0, 0.4, 100.0));
  for (int t = 1; t <= 60; ++t) {
    s = kf.Predict(s);
    s = kf.Update(s, BoxXyah(3.0 * t, -1.0 * t, 0.4, 100.0));
  }
  EXPECT_NEAR(s.mean[4], 3.0, 0.05);
  EXPECT_NEAR(s.mean[5], -1.0, 0.05);
  const KalmanFilter::Gaussian next = kf.Predict(s);
  EXPECT_NEAR(next.mean[0], 183.0, 0.2);
}

}  // namespace
}  // namespace tgrsim::tracker
