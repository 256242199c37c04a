#include "sim/gait.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GaitTest, StandingBelowTheThresholdSpeed) {
  const GaitPose pose = GaitAngles(GaitConfig{}, 1.3, 0.01);
  EXPECT_EQ(pose.hip_left, 0.0);
  EXPECT_EQ(pose.knee_right, 0.0);
  EXPECT_EQ(PhaseAdvance(GaitConfig{}, 1.7, 0.01, 1.0), 0.0);
}

TEST(GaitTest, LegsAndArmsAlternate) {
  const GaitConfig config;
  for (double phase = 0.0; phase < 2 * kPi; phase += 0.1) {
    const GaitPose a = GaitAngles(config, phase, 1.2);
    const GaitPose b = GaitAngles(config, phase + kPi, 1.2);
    EXPECT_NEAR(a.hip_left, b.hip_right, 1e-12);  // half a stride later the other leg does the same
    EXPECT_NEAR(a.knee_left, b.knee_right, 1e-12);
    EXPECT_NEAR(a.shoulder_left, -a.shoulder_right, 1e-12);
    EXPECT_LE(a.shoulder_left * a.hip_left, 0.0);  // an arm swings against its own leg
    EXPECT_LE(a.knee_left, 0.0);                   // knees only bend backward
    EXPECT_GE(a.knee_left, -120.0 * kPi / 180.0);  // within the joint range of person.cc
    EXPECT_LE(std::fabs(a.hip_left), 45.0 * kPi / 180.0);
  }
}

TEST(GaitTest, OneStridePerStrideLength) {
  // walking one stride length advances the phase by one full cycle
  const GaitConfig config;
  const double stride = StrideLength(config, 1.75, 1.3);
  EXPECT_NEAR(stride, 2 * 0.415 * 1.75, 1e-12);  // at normal speed: two steps of 0.415 H
  EXPECT_NEAR(PhaseAdvance(config, 1.75, 1.3, stride), 2 * kPi, 1e-12);
  EXPECT_LT(StrideLength(config, 1.75, 0.6), stride);  // slower, shorter strides
}

TEST(GaitTest, BadConfigIsNamed) {
  GaitConfig config;
  config.normal_speed_mps = 0;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace tgrsim::sim
