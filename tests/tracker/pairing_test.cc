#include "tracker/pairing.h"

#include <gtest/gtest.h>

namespace tgrsim::tracker {
namespace {

TEST(PairingTest, EachBodyTakesTheHeadShoulderBoxInsideIt) {
  const std::vector<Tlwh> wb = {{0, 0, 50, 150}, {100, 0, 50, 150}};
  const std::vector<Tlwh> hs = {{110, 0, 30, 40}, {10, 0, 30, 40}};
  EXPECT_EQ(PairWholeBodyHeadShoulder(wb, hs), (std::vector<int>{1, 0}));
}

TEST(PairingTest, TheCostIsIntersectionOverTheHeadShoulderArea) {
  // hs box 40 x 40 with 62.5% inside the wb box: cost 0.375, paired; 57.5% inside: cost 0.425, not
  const std::vector<Tlwh> wb = {{0, 0, 100, 200}};
  EXPECT_EQ(PairWholeBodyHeadShoulder(wb, {{75, 0, 40, 40}}), (std::vector<int>{0}));
  EXPECT_EQ(PairWholeBodyHeadShoulder(wb, {{77, 0, 40, 40}}), (std::vector<int>{-1}));
}

TEST(PairingTest, ABodyWithSeveralHeadShoulderBoxesKeepsTheLargest) {
  const std::vector<Tlwh> wb = {{0, 0, 100, 200}};
  const std::vector<Tlwh> hs = {{10, 0, 30, 30}, {50, 0, 40, 40}, {20, 50, 20, 20}};
  EXPECT_EQ(PairWholeBodyHeadShoulder(wb, hs), (std::vector<int>{1}));
}

TEST(PairingTest, AHeadShoulderBoxInSeveralBodiesGoesToTheSmallest) {
  // one hs box inside an overlapping large and small body; the large one gets nothing else
  const std::vector<Tlwh> wb = {{0, 0, 120, 240}, {20, 0, 50, 150}};
  const std::vector<Tlwh> hs = {{25, 0, 30, 40}};
  EXPECT_EQ(PairWholeBodyHeadShoulder(wb, hs), (std::vector<int>{-1, 0}));
}

TEST(PairingTest, UnmatchedHeadShoulderBoxesAreDroppedEmptyInputsPairNothing) {
  EXPECT_EQ(PairWholeBodyHeadShoulder({{0, 0, 50, 150}}, {{300, 0, 30, 40}}), (std::vector<int>{-1}));
  EXPECT_TRUE(PairWholeBodyHeadShoulder({}, {{300, 0, 30, 40}}).empty());
  EXPECT_EQ(PairWholeBodyHeadShoulder({{0, 0, 50, 150}}, {}), (std::vector<int>{-1}));
}

}  // namespace
}  // namespace tgrsim::tracker
