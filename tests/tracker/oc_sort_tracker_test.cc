#include "tracker/oc_sort_tracker.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace tgrsim::tracker {
namespace {

Detection OcBox(double left, double top, double width = 40.0, double height = 100.0, double score = 0.9) {
  return {{left, top, width, height}, score, {}};
}

// The id reported for a box starting at `left` (or -1).
int IdAt(const std::vector<TrackBox>& tracks, double left) {
  for (const TrackBox& t : tracks) {
    if (std::abs(t.box.left - left) < 1e-9) return t.id;
  }
  return -1;
}

TEST(OcSortTrackerTest, ReportsTheObservedBoxAfterMinHits) {
  OcSortTracker tracker(OcSortConfig{});
  // the first min_hits frames report every updated track; later a new track needs min_hits hits
  for (int t = 0; t < 4; ++t) EXPECT_EQ(tracker.Update({OcBox(100.0 + 3 * t, 50)}).size(), 1u);
  EXPECT_EQ(tracker.Update({OcBox(112, 50), OcBox(600, 50)}).size(), 1u);  // the new one: hit streak 0
  EXPECT_EQ(tracker.Update({OcBox(115, 50), OcBox(601, 50)}).size(), 1u);  // 1
  EXPECT_EQ(tracker.Update({OcBox(118, 50), OcBox(602, 50)}).size(), 1u);  // 2
  const std::vector<TrackBox> out = tracker.Update({OcBox(121, 50), OcBox(603.25, 50)});
  ASSERT_EQ(out.size(), 2u);
  // the box is the detection itself, not the filter's estimate
  EXPECT_EQ(IdAt(out, 603.25), 2);
  EXPECT_EQ(IdAt(out, 121), 1);
  EXPECT_DOUBLE_EQ(out[0].box.width, 40.0);
  // detections at or below det_thresh (0.6) start nothing
  OcSortTracker weak(OcSortConfig{});
  EXPECT_TRUE(weak.Update({OcBox(100, 50, 40, 100, 0.6)}).empty());
}

TEST(OcSortTrackerTest, MomentumPicksTheDetectionAlongTheTracksDirection) {
  // a track moving right 10 px a frame; then two detections overlap its prediction equally, 12 px
  // ahead and 12 px behind. IoU cannot choose; the direction term (from the observation delta_t = 1
  // frame back) adds +0.5 x inertia x score for the one ahead and -0.5 x ... for the one behind.
  for (bool ahead_first : {true, false}) {
    OcSortConfig config;
    config.delta_t = 1;
    OcSortTracker tracker(config);
    for (int t = 0; t < 6; ++t) tracker.Update({OcBox(100.0 + 10 * t, 50, 100, 200)});
    const double predicted = 160.0;
    const Detection ahead = OcBox(predicted + 12, 50, 100, 200);
    const Detection behind = OcBox(predicted - 12, 50, 100, 200);
    const std::vector<TrackBox> out = tracker.Update(ahead_first ? std::vector{ahead, behind} : std::vector{behind, ahead});
    EXPECT_EQ(IdAt(out, predicted + 12), 1) << "ahead first: " << ahead_first;
  }
}

TEST(OcSortTrackerTest, RecoveryMatchesALostTrackAtItsLastObservation) {
  // a person walks right 20 px a frame, is missed 3 frames and found again where last seen: the
  // filter's prediction has run 80 px on (no overlap with a 40 px box), the last observation
  // overlaps fully, so the recovery round gives the old id back
  OcSortTracker tracker(OcSortConfig{});
  for (int t = 0; t < 6; ++t) tracker.Update({OcBox(100.0 + 20 * t, 50)});
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(tracker.Update({}).empty());
  const std::vector<TrackBox> found = tracker.Update({OcBox(200, 50)});
  ASSERT_EQ(found.size(), 0u);  // matched, but its hit streak restarted: not reported yet
  tracker.Update({OcBox(200, 50)});
  const std::vector<TrackBox> later = tracker.Update({OcBox(200, 50)});
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].id, 1);
}

// The textbook Kalman filter over (x, y, s, r, vx, vy, vs), written out here independently.
struct TextbookFilter {
  Eigen::Matrix<double, 7, 1> x;
  Eigen::Matrix<double, 7, 7> P;
  void Predict() {
    Eigen::Matrix<double, 7, 7> F = Eigen::Matrix<double, 7, 7>::Identity();
    F(0, 4) = F(1, 5) = F(2, 6) = 1.0;
    Eigen::Matrix<double, 7, 1> q;
    q << 1, 1, 1, 1, 0.01, 0.01, 0.0001;
    x = F * x;
    P = F * P * F.transpose() + Eigen::Matrix<double, 7, 7>(q.asDiagonal());
  }
  void Correct(const Eigen::Vector4d& z) {
    Eigen::Matrix<double, 4, 7> H = Eigen::Matrix<double, 4, 7>::Zero();
    H.leftCols<4>().setIdentity();
    const Eigen::Matrix4d R = Eigen::Vector4d(1, 1, 10, 10).asDiagonal();
    const Eigen::Matrix<double, 7, 4> K = P * H.transpose() * (H * P * H.transpose() + R).inverse();
    x += K * (z - H * x);
    const Eigen::Matrix<double, 7, 7> A = Eigen::Matrix<double, 7, 7>::Identity() - K * H;
    P = A * P * A.transpose() + K * R * K.transpose();
  }
};

Eigen::Vector4d Z(double cx, double cy, double w, double h) { return {cx, cy, w * h, w / h}; }

TEST(OcSortTrackerTest, ReUpdateRunsTheFilterAlongTheVirtualTrajectory) {
  // observed at t = 0, 1, 2, missed at 3, 4, 5, observed at 6: ORU goes back to the state saved at
  // the first miss (t = 3, predicted) and updates on the straight line from the t = 2 observation to
  // the t = 6 one (t = 3, 4, 5, 6), then the t = 6 observation is applied once more
  const std::vector<Eigen::Vector4d> seen = {Z(100, 100, 40, 100), Z(104, 101, 40, 100), Z(108, 102, 40, 100)};
  const Eigen::Vector4d again = Z(140, 110, 44, 110);
  OcSortTracker::Observation first;
  first << 80, 50, 120, 150, 0.9;
  OcSortTracker::Filter filter(first);
  TextbookFilter book{filter.x(), {}};
  book.P = Eigen::Matrix<double, 7, 7>::Identity() * 10.0;
  book.P.bottomRightCorner<3, 3>() *= 1000.0;
  for (const Eigen::Vector4d& z : seen) {
    filter.Predict();
    filter.Update(z);
    book.Predict();
    book.Correct(z);
  }
  for (int k = 0; k < 3; ++k) {
    filter.Predict();
    filter.Update(std::nullopt);
  }
  filter.Predict();
  filter.Update(again);
  // the textbook run: predict into t = 3, then the virtual observations
  book.Predict();
  const Eigen::Vector4d& last = seen.back();
  const double w1 = std::sqrt(last[2] * last[3]), h1 = std::sqrt(last[2] / last[3]);
  const double w2 = std::sqrt(again[2] * again[3]), h2 = std::sqrt(again[2] / again[3]);
  for (int i = 1; i <= 4; ++i) {
    const double w = w1 + i * (w2 - w1) / 4.0, h = h1 + i * (h2 - h1) / 4.0;
    book.Correct({last[0] + i * (again[0] - last[0]) / 4.0, last[1] + i * (again[1] - last[1]) / 4.0, w * h, w / h});
    if (i != 4) book.Predict();
  }
  book.Correct(again);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(filter.x()[k], book.x[k], 1e-9 * (1.0 + std::abs(book.x[k]))) << k;
  // the velocity is the gap's (8 px a frame in x), not what the blind predictions made of it
  EXPECT_NEAR(filter.x()[4], 8.0, 1.5);
}

}  // namespace
}  // namespace tgrsim::tracker
