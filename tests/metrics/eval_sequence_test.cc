#include "metrics/eval_sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;
using ::testing::ElementsAre;
using ::testing::MatchesRegex;

TEST(PrepareSequenceTest, RelabelsIdsBySortedValueAndKeepsFileOrderInFrames) {
  const std::vector<dataset::MotRow> gt = {Box(2, 50, 0, 0, 10, 10), Box(1, 7, 0, 0, 10, 10), Box(2, 7, 20, 0, 10, 10)};
  const std::vector<dataset::MotRow> tracker = {Box(2, 9, 20, 0, 10, 10), Box(2, 3, 0, 0, 10, 10)};
  const EvalSequence s = testing::Prepare(gt, tracker, 3);
  EXPECT_EQ(s.num_frames, 3);
  EXPECT_THAT(s.frame_numbers, ElementsAre(1, 2));  // frame 3 holds no box: not stored
  EXPECT_EQ(s.num_gt_ids, 2);
  EXPECT_EQ(s.num_tracker_ids, 2);
  EXPECT_THAT(s.gt_original_ids, ElementsAre(7, 50));
  EXPECT_THAT(s.tracker_original_ids, ElementsAre(3, 9));
  EXPECT_THAT(std::vector<int>(s.Frame(0).gt_ids.begin(), s.Frame(0).gt_ids.end()), ElementsAre(0));
  const FrameView frame2 = s.Frame(1);
  EXPECT_THAT(std::vector<int>(frame2.gt_ids.begin(), frame2.gt_ids.end()), ElementsAre(1, 0));
  EXPECT_THAT(std::vector<int>(frame2.tracker_ids.begin(), frame2.tracker_ids.end()), ElementsAre(1, 0));
  EXPECT_DOUBLE_EQ(frame2.Similarity(0, 1), 1.0);  // gt 50 at (0,0) vs tracker 3 at (0,0)
  EXPECT_DOUBLE_EQ(frame2.Similarity(1, 0), 1.0);  // gt 7 at (20,0) vs tracker 9 at (20,0)
  EXPECT_EQ(s.NumStoredFrames(), 2);
}

// Ids and frames far apart (ranked by sorting) and close together (ranked through a table) must
// give the same sequence.
TEST(PrepareSequenceTest, SparseIdsAndFramesRankLikeDenseOnes) {
  constexpr int kFar = 1000000000;
  const std::vector<dataset::MotRow> gt_dense = {Box(1, 1, 0, 0, 10, 10), Box(1, 2, 20, 0, 10, 10), Box(3, 3, 0, 0, 10, 10)};
  const std::vector<dataset::MotRow> tracker_dense = {Box(1, 5, 0, 0, 10, 10), Box(3, 4, 1, 0, 10, 10)};
  const std::vector<dataset::MotRow> gt_sparse = {Box(1, -kFar, 0, 0, 10, 10), Box(1, 7, 20, 0, 10, 10),
                                                  Box(kFar, kFar, 0, 0, 10, 10)};
  const std::vector<dataset::MotRow> tracker_sparse = {Box(1, kFar, 0, 0, 10, 10), Box(kFar, -5, 1, 0, 10, 10)};
  const EvalSequence dense = testing::Prepare(gt_dense, tracker_dense, 3);
  const EvalSequence sparse = testing::Prepare(gt_sparse, tracker_sparse, kFar);
  EXPECT_THAT(sparse.frame_numbers, ElementsAre(1, kFar));
  EXPECT_THAT(sparse.gt_original_ids, ElementsAre(-kFar, 7, kFar));
  EXPECT_THAT(sparse.tracker_original_ids, ElementsAre(-5, kFar));
  EXPECT_EQ(sparse.gt_ids, dense.gt_ids);
  EXPECT_EQ(sparse.tracker_ids, dense.tracker_ids);
  EXPECT_EQ(sparse.similarity, dense.similarity);
  EXPECT_EQ(sparse.gt_begin, dense.gt_begin);
}

TEST(PrepareSequenceTest, DropsGroundTruthWithZeroConsiderFlag) {
  std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(1, 2, 50, 0, 10, 10)};
  gt[1].zero_marked = 0;
  const EvalSequence s = testing::Prepare(gt, {}, 1);
  EXPECT_EQ(s.NumGtDets(), 1);
  EXPECT_EQ(s.num_gt_ids, 1);
}

TEST(PrepareSequenceTest, PreprocessingRemovesTrackerBoxesOnDistractors) {
  std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(1, 2, 50, 0, 10, 10), Box(1, 3, 100, 0, 10, 10)};
  gt[1].class_id = 7;  // static person: a distractor
  gt[2].class_id = 9;  // occluder: dropped from gt, but not a distractor
  const std::vector<dataset::MotRow> tracker = {Box(1, 1, 0, 0, 10, 10), Box(1, 2, 51, 0, 10, 10), Box(1, 3, 100, 0, 10, 10)};
  PreprocConfig preproc{true, "MOT17"};
  const EvalSequence s = PrepareSequence(gt, tracker, 1, preproc, "gt", "tr");
  EXPECT_EQ(s.NumGtDets(), 1);
  EXPECT_THAT(s.tracker_original_ids, ElementsAre(1, 3));
  // without preprocessing every box stays
  const EvalSequence plain = testing::Prepare(gt, tracker, 1);
  EXPECT_EQ(plain.NumGtDets(), 3);
  EXPECT_EQ(plain.NumTrackerDets(), 3);
}

TEST(PrepareSequenceTest, TrackerClassOtherThanPedestrianIsRejected) {
  std::vector<dataset::MotRow> tracker = {Box(1, 1, 0, 0, 10, 10)};
  tracker[0].class_id = 3;
  tracker[0].line = 12;
  try {
    PrepareSequence({}, tracker, 1, PreprocConfig{}, "gt.txt", "data/seq.txt");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex("data/seq\\.txt:12: class 3 is not pedestrian.*"));
  }
}

TEST(PrepareSequenceTest, UnknownGtClassWithPreprocessingIsRejected) {
  std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 0, 0, 10, 10)};
  gt[0].class_id = -1;
  gt[0].line = 4;
  const std::vector<dataset::MotRow> tracker = {Box(1, 5, 0, 0, 10, 10)};
  try {
    PrepareSequence(gt, tracker, 2, PreprocConfig{true, "MOT17"}, "gt.txt", "t");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex("gt\\.txt:4: class -1 is not a MOTChallenge class.*"));
  }
  EXPECT_NO_THROW(PrepareSequence(gt, tracker, 2, PreprocConfig{true, "MOT15"}, "gt.txt", "t"));
  // as TrackEval: a frame without tracker boxes is not preprocessed, so its classes are not checked
  EXPECT_NO_THROW(PrepareSequence(gt, {}, 2, PreprocConfig{true, "MOT17"}, "gt.txt", "t"));
}

}  // namespace
}  // namespace tgrsim::metrics
