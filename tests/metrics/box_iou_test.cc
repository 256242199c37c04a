#include "metrics/box_iou.h"

#include <gtest/gtest.h>

#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;

TEST(BoxIouTest, HandDerivedValues) {
  // identical boxes
  EXPECT_DOUBLE_EQ(BoxIou(Box(1, 1, 0, 0, 10, 10), Box(1, 2, 0, 0, 10, 10)), 1.0);
  // half overlap in x: intersection 50, union 150 (no +1 pixel convention)
  EXPECT_DOUBLE_EQ(BoxIou(Box(1, 1, 0, 0, 10, 10), Box(1, 2, 5, 0, 10, 10)), 50.0 / 150.0);
  // one box inside a box twice its size
  EXPECT_DOUBLE_EQ(BoxIou(Box(1, 1, 0, 0, 10, 10), Box(1, 2, 0, 0, 10, 20)), 0.5);
  // touching edges do not overlap
  EXPECT_DOUBLE_EQ(BoxIou(Box(1, 1, 0, 0, 10, 10), Box(1, 2, 10, 0, 10, 10)), 0.0);
  // a zero-area box never overlaps, even with itself
  EXPECT_DOUBLE_EQ(BoxIou(Box(1, 1, 5, 5, 0, 10), Box(1, 2, 5, 5, 0, 10)), 0.0);
}

TEST(BoxIouTest, MatrixIsRowMajorGtByTracker) {
  const auto a = Box(1, 1, 0, 0, 10, 10);
  const auto b = Box(1, 2, 100, 0, 10, 10);
  const auto c = Box(1, 3, 5, 0, 10, 10);
  const dataset::MotRow* gt[] = {&a, &b};
  const dataset::MotRow* tracker[] = {&c, &b, &a};
  std::vector<double> iou;
  ComputeBoxIou(gt, tracker, iou);
  ASSERT_EQ(iou.size(), 6u);
  EXPECT_DOUBLE_EQ(iou[0], 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(iou[1], 0.0);
  EXPECT_DOUBLE_EQ(iou[2], 1.0);
  EXPECT_DOUBLE_EQ(iou[4], 1.0);
}

}  // namespace
}  // namespace tgrsim::metrics
