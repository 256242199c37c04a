#include "tracker/deep_sort_tracker.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

Eigen::VectorXf Feature(std::initializer_list<float> values) {
  Eigen::VectorXf f(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (const float v : values) f[k++] = v;
  return f;
}

Detection At(double left, const Eigen::VectorXf& feature = Feature({1, 0, 0})) {
  return {{left, 100.0, 40.0, 120.0}, 0.9, feature};
}

std::vector<int> Ids(const std::vector<TrackBox>& boxes) {
  std::vector<int> ids;
  for (const TrackBox& b : boxes) ids.push_back(b.id);
  return ids;
}

TEST(GalleryDistanceTest, MeanAndMinAsComputedDirectly) {
  const std::deque<Eigen::VectorXf> gallery = {Feature({1, 0}), Feature({0, 2}), Feature({1, 1})};
  const Eigen::VectorXf f = Feature({3, 0});
  // cosines 1, 0, 1/sqrt(2): distances 0, 1, 1 - 0.7071
  const double d3 = 1.0 - 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(GalleryCosineDistance(gallery, f, GalleryDistance::kMin), 0.0, 1e-7);
  EXPECT_NEAR(GalleryCosineDistance(gallery, f, GalleryDistance::kMean), (0.0 + 1.0 + d3) / 3.0, 1e-7);
  EXPECT_DOUBLE_EQ(GalleryCosineDistance({}, f, GalleryDistance::kMean), 1.0);
  EXPECT_DOUBLE_EQ(GalleryCosineDistance(gallery, Feature({0, 0}), GalleryDistance::kMin), 1.0);
}

TEST(DeepSortTrackerTest, ATrackIsBornTentativeAndConfirmedAfterThreeHits) {
  DeepSortTracker tracker(DeepSortConfig::Tgrmpt());
  EXPECT_TRUE(tracker.Update({At(100)}).empty());  // hit 1: tentative
  EXPECT_TRUE(tracker.Update({At(102)}).empty());  // hit 2
  const std::vector<TrackBox> third = tracker.Update({At(104)});
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(third[0].id, 1);
  EXPECT_NEAR(third[0].box.left, 104.0, 2.0);
}

TEST(DeepSortTrackerTest, ATentativeTrackDiesOnItsFirstMiss) {
  DeepSortTracker tracker(DeepSortConfig::Tgrmpt());
  tracker.Update({At(100)});
  tracker.Update({At(101)});
  tracker.Update({});  // missed while tentative: deleted
  EXPECT_EQ(tracker.NumTracks(), 0u);
  tracker.Update({At(102)});
  tracker.Update({At(103)});
  EXPECT_EQ(Ids(tracker.Update({At(104)})), (std::vector<int>{2}));  // a new id
}

TEST(DeepSortTrackerTest, LowConfidenceDetectionsAreIgnored) {
  DeepSortTracker tracker(DeepSortConfig::Tgrmpt());
  Detection weak = At(100);
  weak.confidence = 0.5;
  tracker.Update({weak});
  EXPECT_EQ(tracker.NumTracks(), 0u);
}

TEST(DeepSortTrackerTest, DeepSortDeletesAfterMaxAgeTgrmptReidentifiesByAppearance) {
  for (const bool tgrmpt : {false, true}) {
    DeepSortConfig config = tgrmpt ? DeepSortConfig::Tgrmpt() : DeepSortConfig::DeepSort();
    config.gating = false;  // the person comes back elsewhere: no motion gate
    DeepSortTracker tracker(config);
    for (int t = 0; t < 10; ++t) tracker.Update({At(100)});
    // a confirmed track missed for one frame is still reported (deep_sort_app's time_since_update <= 1)
    EXPECT_EQ(tracker.Update({}).size(), 1u);
    for (int t = 0; t < 40; ++t) EXPECT_TRUE(tracker.Update({}).empty());
    // back, 300 px away, same appearance
    for (int t = 0; t < 3; ++t) tracker.Update({At(400)});
    const std::vector<TrackBox> out = tracker.Update({At(400)});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, tgrmpt ? 1 : 2) << (tgrmpt ? "TGRMPT" : "DeepSORT");
  }
}

TEST(DeepSortTrackerTest, AppearanceSeparatesTwoPeopleWhoSwapPlaces) {
  // two people cross behind an occluder: absent for 20 frames, then back in each other's places;
  // TGRMPT follows the appearance, SORT the positions
  const Eigen::VectorXf a = Feature({1, 0, 0});
  const Eigen::VectorXf b = Feature({0, 1, 0});
  for (const bool appearance : {true, false}) {
    DeepSortConfig config = appearance ? DeepSortConfig::Tgrmpt() : DeepSortConfig::Sort();
    config.max_age = appearance ? 0 : 30;
    DeepSortTracker tracker(config);
    for (int t = 0; t < 5; ++t) tracker.Update({At(100, a), At(300, b)});
    for (int t = 0; t < 20; ++t) tracker.Update({});
    std::vector<TrackBox> out;
    for (int t = 0; t < 4; ++t) out = tracker.Update({At(300, a), At(100, b)});
    ASSERT_EQ(out.size(), 2u);
    const TrackBox& at300 = out[0].box.left > 200 ? out[0] : out[1];
    EXPECT_EQ(at300.id, appearance ? 1 : 3) << (appearance ? "TGRMPT" : "SORT");
  }
}

TEST(DeepSortTrackerTest, BadConfigurationsAreNamed) {
  DeepSortConfig config;
  config.gallery_budget = 0;
  try {
    DeepSortTracker tracker(config);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "tracker.gallery_budget must be at least 1, got 0");
  }
}

}  // namespace
}  // namespace tgrsim::tracker
