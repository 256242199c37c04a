// Runs `tgrsim scene` as users do: a small export on success; a bad period, a bad scenario file or an
// --out it may not replace give exit code 2, one message naming the value, and no file.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class SceneCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_scene_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    std::ofstream(root_ / "scenario.yaml") << tgrsim::testing::kSmall;
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs `tgrsim scene scenario.yaml --out tour.xml ARGS`; returns the exit code, fills err.
  int Scene(const std::string& args, std::string* err) const {
    return tgrsim::testing::RunTgrsim(
        "scene " + (root_ / "scenario.yaml").string() + " --out " + (root_ / "tour.xml").string() + " " + args, root_, err);
  }

  fs::path root_;
};

// The number of <key elements in an MJCF text.
long KeyCount(const std::string& mjcf) {
  long count = 0;
  for (size_t at = mjcf.find("<key "); at != std::string::npos; at = mjcf.find("<key ", at + 1)) ++count;
  return count;
}

TEST_F(SceneCommandTest, WritesTheTourWorldWithAKeyEverySoManySeconds) {
  std::string err;
  ASSERT_EQ(Scene("--duration 3 --keyframes-every 0.5", &err), 0) << err;
  const std::string mjcf = tgrsim::testing::Slurp(root_ / "tour.xml");
  EXPECT_THAT(mjcf, StartsWith("<mujoco model=\"tgrsim_tour\">"));
  // frames at 0, 0.04, ..., 2.96 s: a key at the first frame at or after 0, 0.5, ..., 2.5 s
  EXPECT_EQ(KeyCount(mjcf), 6);
  EXPECT_THAT(mjcf, HasSubstr("<key name=\"t0.0 greeting\" time=\"0\" qpos=\""));
  EXPECT_THAT(mjcf, HasSubstr("<key name=\"t0.52 greeting\""));
  EXPECT_THAT(mjcf, HasSubstr("<key name=\"t2.52 greeting\""));
  const std::string out = tgrsim::testing::Slurp(root_ / "out.txt");
  EXPECT_THAT(out, HasSubstr("6 keys, one every 0.5 s of tour from 0.00 to 2.52 s (75 frames, the last at 2.96 s)"));
  EXPECT_THAT(out, HasSubstr("mujoco-simulate " + (root_ / "tour.xml").string()));
  // an earlier export is replaced; the default period is 1 s
  ASSERT_EQ(Scene("--duration 3", &err), 0) << err;
  EXPECT_EQ(KeyCount(tgrsim::testing::Slurp(root_ / "tour.xml")), 3);
  // nothing but the file is left beside it
  long entries = std::distance(fs::directory_iterator(root_), fs::directory_iterator());
  EXPECT_EQ(entries, 4);  // scenario.yaml, tour.xml, out.txt, err.txt
}

TEST_F(SceneCommandTest, BadPeriodsExitTwoNamingTheValue) {
  std::string err;
  EXPECT_EQ(Scene("--duration 3 --keyframes-every 0", &err), 2);
  EXPECT_EQ(err, "tgrsim: scene: --keyframes-every must be a positive number of seconds, got 0\n");
  EXPECT_EQ(Scene("--duration 3 --keyframes-every=-0.5", &err), 2);
  EXPECT_EQ(err, "tgrsim: scene: --keyframes-every must be a positive number of seconds, got -0.5\n");
  EXPECT_EQ(Scene("--duration 3 --keyframes-every 0.01", &err), 2);
  EXPECT_THAT(err, HasSubstr("a keyframe every 0.01 s is more often than the frames (one every 0.04 s at frame_rate_hz 25)"));
  EXPECT_EQ(Scene("--duration 3 --keyframes-every abc", &err), 2);
  EXPECT_THAT(err, HasSubstr("--keyframes-every"));
  EXPECT_FALSE(fs::exists(root_ / "tour.xml"));
}

TEST_F(SceneCommandTest, BadScenarioFilesNameFileLineAndValue) {
  std::ofstream(root_ / "scenario.yaml") << "name: x\ngroup:\n  size: 9\n";
  std::string err;
  EXPECT_EQ(Scene("", &err), 2);
  EXPECT_EQ(err, "tgrsim: " + (root_ / "scenario.yaml").string() + ":3: group.size must be 5 or 6, got 9\n");
  EXPECT_FALSE(fs::exists(root_ / "tour.xml"));
}

TEST_F(SceneCommandTest, OtherFilesAndFoldersAreNotReplaced) {
  std::ofstream(root_ / "tour.xml") << "my notes\n";
  std::string err;
  EXPECT_EQ(Scene("--duration 1", &err), 2);
  EXPECT_THAT(err, HasSubstr("tour.xml exists and is not a scene tgrsim exported"));
  EXPECT_EQ(tgrsim::testing::Slurp(root_ / "tour.xml"), "my notes\n");
  fs::remove(root_ / "tour.xml");
  fs::create_directories(root_ / "tour.xml");
  EXPECT_EQ(Scene("--duration 1", &err), 2);
  EXPECT_THAT(err, HasSubstr("tour.xml is a folder"));
}

}  // namespace
