#include "sim/mujoco_guard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace tgrsim::sim {
namespace {

using ::testing::HasSubstr;

TEST(MujocoGuardTest, ErrorsBecomeExceptionsInsteadOfWaitingOnStdin) {
  try {
    GuardMujoco("a test call", [] { mju_error("something broke"); });
    FAIL() << "no exception";
  } catch (const MujocoError& error) {
    EXPECT_THAT(error.what(), HasSubstr("MuJoCo error in a test call: something broke"));
  }
  // the guard is reusable after an error
  int calls = 0;
  GuardMujoco("a second call", [&] { ++calls; });
  EXPECT_EQ(calls, 1);
}

TEST(MujocoGuardTest, WarningsBecomeExceptionsAfterTheCall) {
  bool finished = false;
  try {
    GuardMujoco("a warning call", [&] {
      mju_warning("suspicious value");
      finished = true;
    });
    FAIL() << "no exception";
  } catch (const MujocoError& error) {
    EXPECT_THAT(error.what(), HasSubstr("MuJoCo warning in a warning call: suspicious value"));
  }
  EXPECT_TRUE(finished);  // a warning does not interrupt MuJoCo
}

}  // namespace
}  // namespace tgrsim::sim
