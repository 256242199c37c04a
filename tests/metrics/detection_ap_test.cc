// COCO AP on cases worked out by hand (pycocotools' COCOeval on real files is the reference check
// in scripts/reference_checks/coco_ap.py).
#include "metrics/detection_ap.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::metrics {
namespace {

ApTruth Truth(long id, long image, CocoBox box, bool crowd = false, int category = 1) {
  return {id, image, category, box, box.width * box.height, crowd};
}

ApDetection Det(long image, CocoBox box, double score, int category = 1) { return {image, category, box, score}; }

TEST(CocoIouTest, IntersectionOverUnionOrOverTheDetectionForACrowd) {
  const CocoBox a{0, 0, 10, 10};
  const CocoBox b{5, 0, 10, 10};  // overlap 5 x 10 = 50
  EXPECT_DOUBLE_EQ(CocoIou(a, b, false), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(CocoIou(a, b, true), 50.0 / 100.0);
  const CocoBox small{2, 2, 2, 2};  // inside a crowd box: all of it
  EXPECT_DOUBLE_EQ(CocoIou(small, a, true), 1.0);
  EXPECT_DOUBLE_EQ(CocoIou(a, CocoBox{10, 0, 5, 5}, false), 0.0);  // touching edges
}

TEST(CocoApTest, PerfectDetectionsScoreOne) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 20}), Truth(2, 1, {30, 0, 10, 20}), Truth(3, 2, {5, 5, 8, 8})};
  std::vector<ApDetection> dets;
  for (const ApTruth& t : truths) dets.push_back(Det(t.image_id, t.box, 0.9));
  const std::vector<CocoApResult> r = EvaluateCocoAp({1, 2}, {1}, truths, dets);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].defined);
  EXPECT_EQ(r[0].positives, 3);
  EXPECT_DOUBLE_EQ(r[0].ap, 1.0);
  EXPECT_DOUBLE_EQ(r[0].ap50, 1.0);
  EXPECT_DOUBLE_EQ(r[0].ap75, 1.0);
  EXPECT_DOUBLE_EQ(r[0].recall, 1.0);
}

// IoU 0.64 counts at the thresholds 0.50, 0.55 and 0.60 of ten: AP 0.3, AP50 1, AP75 0.
TEST(CocoApTest, OneBoxCountsAtTheThresholdsItsIouReaches) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10})};
  const std::vector<ApDetection> dets = {Det(1, {0, 0, 10, 6.4}, 0.5)};  // IoU 64 / 100
  const CocoApResult r = EvaluateCocoAp({1}, {1}, truths, dets)[0];
  EXPECT_NEAR(r.ap, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(r.ap50, 1.0);
  EXPECT_DOUBLE_EQ(r.ap75, 0.0);
  EXPECT_NEAR(r.recall, 0.3, 1e-12);
}

// Two people, three detections: 0.9 hit, 0.8 miss, 0.7 hit. Recall 1/2, 1/2, 1; precision 1, 1/2,
// 2/3, interpolated 1, 2/3, 2/3: the recall points 0.00..0.50 (51) read 1, 0.51..1.00 (50) read 2/3.
TEST(CocoApTest, PrecisionIsInterpolatedFromTheRightAtOneHundredAndOneRecallPoints) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}), Truth(2, 1, {50, 0, 10, 10})};
  const std::vector<ApDetection> dets = {Det(1, {0, 0, 10, 10}, 0.9), Det(1, {100, 0, 10, 10}, 0.8),
                                         Det(1, {50, 0, 10, 10}, 0.7)};
  const CocoApResult r = EvaluateCocoAp({1}, {1}, truths, dets)[0];
  EXPECT_NEAR(r.ap50, (51.0 + 50.0 * 2.0 / 3.0) / 101.0, 1e-12);
  EXPECT_NEAR(r.ap, r.ap50, 1e-12);  // exact boxes: the same at every threshold
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  // the same detections in another order of the list: the same figures (sorted by score)
  const std::vector<ApDetection> shuffled = {dets[2], dets[0], dets[1]};
  EXPECT_DOUBLE_EQ(EvaluateCocoAp({1}, {1}, truths, shuffled)[0].ap50, r.ap50);
}

// A crowd box is no positive; detections on it are neither hits nor false positives, however many.
TEST(CocoApTest, CrowdBoxesAreIgnoreRegions) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}), Truth(2, 1, {100, 0, 40, 40}, /*crowd=*/true)};
  const std::vector<ApDetection> dets = {Det(1, {100, 0, 10, 10}, 0.95), Det(1, {120, 20, 10, 10}, 0.9),
                                         Det(1, {0, 0, 10, 10}, 0.5)};
  const CocoApResult r = EvaluateCocoAp({1}, {1}, truths, dets)[0];
  EXPECT_EQ(r.positives, 1);
  EXPECT_DOUBLE_EQ(r.ap, 1.0);  // without the crowd flag the two would be false positives ranked first
  std::vector<ApTruth> not_crowd = truths;
  not_crowd[1].crowd = false;
  EXPECT_LT(EvaluateCocoAp({1}, {1}, not_crowd, dets)[0].ap50, 0.5);
}

// A detection that reaches a real box and, better, a crowd box is matched to the real one.
TEST(CocoApTest, ARealBoxIsMatchedBeforeACrowdBox) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}), Truth(2, 1, {0, 0, 12, 12}, true)};
  const std::vector<ApDetection> dets = {Det(1, {0, 0, 10, 8.2}, 0.9)};  // IoU 0.82 with the person, 1.0 with the crowd
  const CocoApResult r = EvaluateCocoAp({1}, {1}, truths, dets)[0];
  EXPECT_DOUBLE_EQ(r.ap50, 1.0);
  EXPECT_NEAR(r.ap, 0.7, 1e-12);  // thresholds 0.50 .. 0.80 (7 of 10); above, the crowd takes it
}

TEST(CocoApTest, AtMostMaxDetectionsPerImageByScore) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10})};
  const std::vector<ApDetection> dets = {Det(1, {50, 0, 10, 10}, 0.9), Det(1, {80, 0, 10, 10}, 0.8), Det(1, {0, 0, 10, 10}, 0.7)};
  CocoApParams params;
  params.max_detections = 2;
  EXPECT_DOUBLE_EQ(EvaluateCocoAp({1}, {1}, truths, dets, params)[0].ap50, 0.0);  // the hit is third
  params.max_detections = 3;
  EXPECT_NEAR(EvaluateCocoAp({1}, {1}, truths, dets, params)[0].ap50, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(EvaluateCocoAp({1}, {1}, truths, dets, params)[0].detections, 3);
  params.max_detections = 0;
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
}

// Images are merged by score: a false positive of image 2 outranks image 1's hit.
TEST(CocoApTest, DetectionsOfAllImagesAreRankedTogether) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}), Truth(2, 2, {0, 0, 10, 10})};
  const std::vector<ApDetection> dets = {Det(1, {0, 0, 10, 10}, 0.6), Det(2, {40, 40, 10, 10}, 0.9), Det(2, {0, 0, 10, 10}, 0.3)};
  // ranked: FP (0.9), hit (0.6), hit (0.3): precision 0, 1/2, 2/3 -> interpolated 2/3 everywhere
  const CocoApResult r = EvaluateCocoAp({1, 2}, {1}, truths, dets)[0];
  EXPECT_NEAR(r.ap50, 2.0 / 3.0, 1e-12);
  // an image not listed is not evaluated
  EXPECT_DOUBLE_EQ(EvaluateCocoAp({1}, {1}, truths, dets)[0].ap50, 1.0);
}

TEST(CocoApTest, ACategoryWithoutPositivesIsUndefined) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}, false, 1)};
  const std::vector<ApDetection> dets = {Det(1, {0, 0, 10, 10}, 0.9, 2)};
  const std::vector<CocoApResult> r = EvaluateCocoAp({1}, {1, 2}, truths, dets);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].defined);
  EXPECT_DOUBLE_EQ(r[0].ap50, 0.0);  // its only truth missed
  EXPECT_FALSE(r[1].defined);
  EXPECT_EQ(r[1].detections, 1);
}

TEST(FoundTruthsTest, GreedyByScoreAtTheOperatingPoint) {
  const std::vector<ApTruth> truths = {Truth(1, 1, {0, 0, 10, 10}), Truth(2, 1, {6, 0, 10, 10}), Truth(3, 2, {0, 0, 10, 10})};
  // one box between the first two (IoU 0.67 with truth 1, 0.43 with truth 2), one low-score hit on image 2
  const std::vector<ApDetection> dets = {Det(1, {2, 0, 10, 10}, 0.9), Det(2, {0, 0, 10, 10}, 0.2)};
  EXPECT_EQ(FoundTruths(truths, dets, 0.5, 0.3), (std::vector<char>{1, 0, 0}));
  EXPECT_EQ(FoundTruths(truths, dets, 0.5, 0.1), (std::vector<char>{1, 0, 1}));
  EXPECT_EQ(FoundTruths(truths, dets, 0.7, 0.1), (std::vector<char>{0, 0, 1}));
}

}  // namespace
}  // namespace tgrsim::metrics
