// Runs `tgrsim generate`, `tgrsim dataset` and `tgrsim draw` as users do: a small sequence on
// success; bad scenario files give exit code 2, one message naming file, line and key, and no
// output folder.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "dataset/mot_file.h"
#include "dataset/seqinfo.h"
#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tgrsim::testing::kSmall;
using tgrsim::testing::Slurp;

class GenerateCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_generate_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs tgrsim with arguments, stdin closed and a time limit; returns the exit code, fills err.
  int Run(const std::string& args, std::string* err) const { return tgrsim::testing::RunTgrsim(args, root_, err); }

  fs::path Scenario(const std::string& text) const {
    std::ofstream(root_ / "scenario.yaml") << text;
    return root_ / "scenario.yaml";
  }

  void ExpectBadScenario(const std::string& text, const std::string& message) const {
    std::string err;
    EXPECT_EQ(Run("generate " + Scenario(text).string() + " --out " + (root_ / "seq").string(), &err), 2) << err;
    EXPECT_EQ(err, "tgrsim: " + (root_ / "scenario.yaml").string() + message + "\n");
    EXPECT_FALSE(fs::exists(root_ / "seq"));
  }

  fs::path root_;
};

TEST_F(GenerateCommandTest, WritesAMotChallengeSequenceThatReadsBack) {
  std::string err;
  const fs::path seq = root_ / "seq";
  ASSERT_EQ(Run("generate " + Scenario(kSmall).string() + " --out " + seq.string() + " --duration 2 --overlay", &err), 0) << err;
  const tgrsim::dataset::SeqInfo info = tgrsim::dataset::ReadSeqInfo(seq / "seqinfo.ini");
  EXPECT_EQ(info.seq_length, 50);
  EXPECT_EQ(info.image_width_px, 256);
  EXPECT_TRUE(fs::exists(seq / "img1" / "000050.jpg"));
  EXPECT_FALSE(fs::exists(seq / "img1" / "000051.jpg"));
  EXPECT_TRUE(fs::exists(seq / "overlay.mp4"));
  EXPECT_TRUE(fs::exists(seq / "camera.yaml"));
  // the ground truth passes the evaluator's own strict reader
  const auto gt = tgrsim::dataset::ReadMotFile(seq / "gt" / "gt.txt", tgrsim::dataset::MotFileKind::kGroundTruth, 50);
  EXPECT_GT(gt.size(), 100u);  // the greeting: most of 5 people in view in 50 frames
  EXPECT_EQ(Slurp(seq / "gt" / "gt.txt"), Slurp(seq / "gt" / "gt_body.txt"));
  // and scores perfectly against itself
  ASSERT_EQ(
      Run("eval --gt " + (seq / "gt" / "gt.txt").string() + " --pred " + (seq / "gt" / "gt.txt").string() + " --seq-length 50",
          &err),
      0)
      << err;
  EXPECT_THAT(Slurp(root_ / "out.txt"), HasSubstr("100"));
  ASSERT_EQ(Run("draw " + seq.string() + " --frame 10 --out " + (root_ / "frame.png").string(), &err), 0) << err;
  EXPECT_TRUE(fs::exists(root_ / "frame.png"));
}

TEST_F(GenerateCommandTest, BadScenarioFilesNameFileLineAndKey) {
  ExpectBadScenario("name: x\ngroup:\n  size: 9\n", ":3: group.size must be 5 or 6, got 9");
  ExpectBadScenario("tour:\n  dwel_s: 3\n", ":2: unknown key 'tour.dwel_s'");
  ExpectBadScenario("tour:\n  dwell_s: soon\n", ":2: tour.dwell_s must be a number, got 'soon'");
  ExpectBadScenario("duration_s: -1\n", ":1: duration_s must be >= 0 (0: the whole tour), got -1");
  ExpectBadScenario(
      "hall:\n  exhibits:\n    - {position: [6, 12.5]}\n    - {position: [15, 12.5]}\n    - {position: [0.1, 3]}\n"
      "    - {position: [7, 2.5]}\n",
      ":5: exhibit E3 at (0.1, 3) is inside a wall or outside the 20 x 15 m hall");
}

TEST_F(GenerateCommandTest, MissingFilesAndBadFlagsExitWithTwo) {
  std::string err;
  EXPECT_EQ(Run("generate " + (root_ / "none.yaml").string() + " --out " + (root_ / "seq").string(), &err), 2);
  EXPECT_EQ(err, "tgrsim: " + (root_ / "none.yaml").string() + ": no such file\n");
  EXPECT_EQ(Run("generate " + Scenario(kSmall).string() + " --out " + (root_ / "seq").string() + " --duration -3", &err), 2);
  EXPECT_THAT(err, HasSubstr("--duration must be positive"));
  EXPECT_EQ(Run("generate " + Scenario(kSmall).string() + " --out " + (root_ / "seq").string() + " --no-images --overlay", &err),
            2);
  EXPECT_THAT(err, HasSubstr("videos need the images"));
  EXPECT_EQ(Run("dataset " + Scenario(kSmall).string() + " --out " + (root_ / "ds").string() + " --shard 3/2", &err), 2);
  EXPECT_THAT(err, HasSubstr("shard must be i/N"));
  EXPECT_FALSE(fs::exists(root_ / "seq"));
}

TEST_F(GenerateCommandTest, DatasetShardWritesTrackEvalLayout) {
  std::string err;
  ASSERT_EQ(Run("dataset " + Scenario(kSmall).string() + " --out " + (root_ / "ds").string() +
                    " --groups 2 --shard 4/5 --duration 0.4 --no-images",
                &err),
            0)
      << err;
  // 2 groups x 5 rounds; shard 4 of 5 holds sequences 3 and 8: G01_<3rd outfit>, G02_<3rd outfit>
  EXPECT_EQ(Slurp(root_ / "ds" / "seqmaps" / "TGRSIM-train.txt").substr(0, 17), "name\nG01_original");
  EXPECT_THAT(Slurp(root_ / "ds" / "seqmaps" / "TGRSIM-test.txt"), HasSubstr("G02_original"));
  int sequences = 0;
  for (const char* split : {"TGRSIM-train", "TGRSIM-test"}) {
    if (!fs::exists(root_ / "ds" / split)) continue;
    for (const auto& entry : fs::directory_iterator(root_ / "ds" / split)) {
      ++sequences;
      EXPECT_TRUE(fs::exists(entry.path() / "gt" / "gt.txt")) << entry.path();
    }
  }
  EXPECT_EQ(sequences, 2);
}

}  // namespace
