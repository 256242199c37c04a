#include "tracker/bot_sort_tracker.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tracker/camera_motion.h"

namespace tgrsim::tracker {
namespace {

using Affine = Eigen::Matrix<double, 2, 3>;

Detection Box(double left, double top, double score = 0.9, Eigen::VectorXf feature = {}, double width = 40.0) {
  return {{left, top, width, 100.0}, score, std::move(feature)};
}

// A 100 x 100 box: two of them 30 px apart overlap one between them by IoU 0.74 each (1 - IoU
// 0.26, inside the 0.5 proximity gate).
Detection Wide(double left, Eigen::VectorXf feature) { return Box(left, 50, 0.9, std::move(feature), 100.0); }

Eigen::VectorXf Feature(float a, float b) {
  Eigen::VectorXf f(2);
  f << a, b;
  return f;
}

TEST(BotSortTrackerTest, WarpMovesTheCentreAndTurnsEveryPair) {
  // a quarter turn (x, y) -> (-y, x) plus a shift (10, 20): the centre moves, the (w, h) pair and the
  // velocities turn as BoT-SORT's kron(I4, R) turns them
  KalmanFilter::Gaussian state;
  state.mean << 100, 50, 40, 80, 1, 2, 3, 4;
  state.covariance = StateCov::Identity();
  state.covariance(0, 0) = 4.0;
  Affine warp;
  warp << 0, -1, 10, 1, 0, 20;
  const KalmanFilter::Gaussian out = BotSortTracker::Warp(state, warp);
  StateMean expected;
  expected << -50 + 10, 100 + 20, -80, 40, -2, 1, -4, 3;
  EXPECT_TRUE(out.mean.isApprox(expected)) << out.mean.transpose();
  // the variance of x (4) moves to y
  EXPECT_DOUBLE_EQ(out.covariance(1, 1), 4.0);
  EXPECT_DOUBLE_EQ(out.covariance(0, 0), 1.0);
}

TEST(BotSortTrackerTest, XywhFilterScalesTheXTermsWithTheWidth) {
  const KalmanFilter filter(KalmanBox::kXywh);
  const KalmanFilter::Gaussian s = filter.Initiate({100, 50, 40, 80});
  // std: 2 / 20 * w for x and w, 2 / 20 * h for y and h, 10 / 160 * w or h for the velocities
  EXPECT_DOUBLE_EQ(s.covariance(0, 0), std::pow(2.0 / 20.0 * 40.0, 2));
  EXPECT_DOUBLE_EQ(s.covariance(1, 1), std::pow(2.0 / 20.0 * 80.0, 2));
  EXPECT_DOUBLE_EQ(s.covariance(2, 2), std::pow(2.0 / 20.0 * 40.0, 2));
  EXPECT_DOUBLE_EQ(s.covariance(7, 7), std::pow(10.0 / 160.0 * 80.0, 2));
}

TEST(BotSortTrackerTest, CameraMotionFindsAKnownShift) {
  // a textured frame, then the same frame shifted by (+6, -4) px: the map is that translation
  cv::Mat first(240, 320, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(first, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(first, first, cv::Size(7, 7), 2.0);
  cv::Mat second;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 6, 0, 1, -4);
  cv::warpAffine(first, second, shift, first.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  CameraMotion motion;
  EXPECT_TRUE(motion.Apply(first).isApprox(Affine::Identity()));
  const Affine H = motion.Apply(second);
  EXPECT_NEAR(H(0, 2), 6.0, 0.3);
  EXPECT_NEAR(H(1, 2), -4.0, 0.3);
  EXPECT_NEAR(H(0, 0), 1.0, 0.01);
  EXPECT_NEAR(H(0, 1), 0.0, 0.01);
}

TEST(BotSortTrackerTest, NewTracksNeedTheNewTrackScoreAndAreReportedAtOnce) {
  BotSortConfig config;
  config.with_reid = false;
  config.camera_motion = CameraMotionMethod::kNone;
  BotSortTracker tracker(config);
  const Affine I = Affine::Identity();
  EXPECT_EQ(tracker.Update({Box(100, 50, 0.65)}, I).size(), 0u);  // above 0.6, below 0.7: no track
  // born in frame 2: not activated, yet reported (BoT-SORT reports every tracked track)
  const std::vector<TrackBox> born = tracker.Update({Box(100, 50, 0.9)}, I);
  ASSERT_EQ(born.size(), 1u);
  EXPECT_EQ(born[0].id, 1);
  // a box wider than 1.6 x its height is not reported
  BotSortTracker wide(config);
  EXPECT_TRUE(wide.Update({{{100, 50, 170, 100}, 0.9, {}}}, I).empty());
}

TEST(BotSortTrackerTest, AppearanceDecidesBetweenOverlappingTracksButNotFarAway) {
  // two tracks side by side with features (1, 0) and (0, 1); one detection between them overlaps
  // both alike (score-fused IoU cost 0.33 each). Its feature (0, 1) picks the second track: cosine
  // distance 0 / 2 against 1 / 2 (gated to 1 above 0.25).
  BotSortConfig config;
  config.camera_motion = CameraMotionMethod::kNone;
  const Affine I = Affine::Identity();
  BotSortTracker tracker(config);
  for (int t = 0; t < 3; ++t) tracker.Update({Wide(100, Feature(1, 0)), Wide(130, Feature(0, 1))}, I);
  const std::vector<TrackBox> out = tracker.Update({Wide(115, Feature(0, 1))}, I);
  ASSERT_EQ(out.size(), 1u);  // the first track, unmatched, is lost
  EXPECT_EQ(out[0].id, 2);
  // with the features the other way round, the first track takes it
  BotSortTracker swapped(config);
  for (int t = 0; t < 3; ++t) swapped.Update({Wide(100, Feature(1, 0)), Wide(130, Feature(0, 1))}, I);
  const std::vector<TrackBox> other = swapped.Update({Wide(115, Feature(1, 0))}, I);
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].id, 1);
  // far away (1 - IoU above 0.5) the same feature gives no match: a new track
  BotSortTracker far(config);
  for (int t = 0; t < 3; ++t) far.Update({Box(100, 50, 0.9, Feature(0, 1))}, I);
  const std::vector<TrackBox> jumped = far.Update({Box(300, 50, 0.9, Feature(0, 1))}, I);
  ASSERT_EQ(jumped.size(), 1u);
  EXPECT_EQ(jumped[0].id, 2);
}

}  // namespace
}  // namespace tgrsim::tracker
