#include "tracker/byte_tracker.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

Detection At(double left, double score) { return {{left, 100.0, 40.0, 120.0}, score, {}}; }

TEST(ByteIouTest, CountsPixelsInclusively) {
  // cython_bbox: boxes [0, 9] and [5, 14] in x (tlwh widths 9), same rows [0, 9]: 5 x 10 of 10 x 10 each
  EXPECT_NEAR(ByteIou({0, 0, 9, 9}, {5, 0, 9, 9}), 50.0 / 150.0, 1e-12);
  EXPECT_EQ(ByteIou({0, 0, 9, 9}, {20, 0, 9, 9}), 0.0);
}

TEST(ByteTrackerTest, FirstFrameTracksAreActiveLaterOnesNeedASecondHit) {
  ByteTracker tracker(ByteTrackConfig{});
  const auto first = tracker.Update({At(100, 0.9)});
  ASSERT_EQ(first.size(), 1u);  // frame 1: activated at once
  EXPECT_EQ(first[0].id, 1);
  EXPECT_EQ(tracker.Update({At(101, 0.9), At(400, 0.9)}).size(), 1u);  // the new one is unconfirmed
  const auto third = tracker.Update({At(102, 0.9), At(401, 0.9)});
  ASSERT_EQ(third.size(), 2u);
  EXPECT_EQ(third[1].id, 2);
}

TEST(ByteTrackerTest, LowScoreBoxesKeepATrackAndLowScoresStartNone) {
  ByteTracker tracker(ByteTrackConfig{});
  tracker.Update({At(100, 0.9)});
  for (int t = 0; t < 5; ++t) {
    const auto out = tracker.Update({At(100 + t, 0.3)});  // occluded: low score, second association
    ASSERT_EQ(out.size(), 1u) << t;
    EXPECT_EQ(out[0].id, 1);
  }
  ByteTracker fresh(ByteTrackConfig{});
  fresh.Update({});
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(fresh.Update({At(300, 0.55)}).empty());  // below 0.5 + 0.1: no track
}

TEST(ByteTrackerTest, LostTracksComeBackWithinTheBufferAndNotAfter) {
  for (const int gap : {10, 40}) {
    ByteTrackConfig config;
    config.frame_rate_hz = 30.0;  // buffer: 30 frames
    ByteTracker tracker(config);
    for (int t = 0; t < 5; ++t) tracker.Update({At(100, 0.9)});
    for (int t = 0; t < gap; ++t) EXPECT_TRUE(tracker.Update({}).empty());
    auto out = tracker.Update({At(100, 0.9)});
    if (gap == 10) {
      ASSERT_EQ(out.size(), 1u);
      EXPECT_EQ(out[0].id, 1);  // re-found: same id at once
    } else {
      EXPECT_TRUE(out.empty());  // removed; a new, unconfirmed track
      out = tracker.Update({At(100, 0.9)});
      ASSERT_EQ(out.size(), 1u);
      EXPECT_EQ(out[0].id, 2);
    }
  }
}

TEST(ByteTrackerTest, BadValuesAreNamed) {
  ByteTrackConfig config;
  config.match_thresh = 2.0;
  EXPECT_THROW(ByteTracker tracker(config), InputError);
}

}  // namespace
}  // namespace tgrsim::tracker
