#include "dataset/trackeval_layout.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using ::testing::MatchesRegex;
namespace fs = std::filesystem;

// A private copy of the TUD fixture that a test may break.
class TrackEvalLayoutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_layout_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::copy(fs::path(TGRSIM_TEST_DATA_DIR) / "mot" / "tud", root_, fs::copy_options::recursive);
    config_.gt_folder = root_ / "gt";
    config_.trackers_folder = root_ / "trackers";
    config_.benchmark = "TUD";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string ResolveError() const {
    try {
      ResolveEvalPlan(config_);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }

  fs::path root_;
  EvalLayoutConfig config_;
};

TEST_F(TrackEvalLayoutTest, ResolvesTheTudFixture) {
  const EvalPlan plan = ResolveEvalPlan(config_);
  ASSERT_EQ(plan.sequences.size(), 2u);
  EXPECT_EQ(plan.sequences[0].name, "TUD-Campus");
  EXPECT_EQ(plan.sequences[0].seq_length, 71);
  EXPECT_EQ(plan.sequences[1].name, "TUD-Stadtmitte");
  EXPECT_EQ(plan.sequences[1].seq_length, 179);
  ASSERT_EQ(plan.trackers.size(), 1u);
  EXPECT_EQ(plan.trackers[0].name, "pymot_test");
  EXPECT_TRUE(fs::exists(EvalPlan::TrackerFile(plan.trackers[0], plan.sequences[1])));
}

TEST_F(TrackEvalLayoutTest, MissingSeqinfoIsNamed) {
  fs::remove(root_ / "gt" / "TUD-train" / "TUD-Campus" / "seqinfo.ini");
  EXPECT_THAT(ResolveError(), MatchesRegex(".*TUD-Campus/seqinfo\\.ini: seqinfo\\.ini of sequence 'TUD-Campus' does not exist"));
}

TEST_F(TrackEvalLayoutTest, SeqinfoWithoutLengthIsNamed) {
  std::ofstream(root_ / "gt" / "TUD-train" / "TUD-Campus" / "seqinfo.ini") << "[Sequence]\nname=TUD-Campus\n";
  EXPECT_THAT(ResolveError(), MatchesRegex(".*TUD-Campus/seqinfo\\.ini: \\[Sequence\\] has no seqLength"));
}

TEST_F(TrackEvalLayoutTest, SequenceWithoutTrackerFileIsNamed) {
  fs::remove(root_ / "trackers" / "TUD-train" / "pymot_test" / "data" / "TUD-Stadtmitte.txt");
  EXPECT_THAT(ResolveError(), MatchesRegex(".*TUD-Stadtmitte\\.txt: result of tracker 'pymot_test' for sequence "
                                           "'TUD-Stadtmitte' \\(listed in the seqmap\\) does not exist"));
}

TEST_F(TrackEvalLayoutTest, UnknownTrackerIsNamed) {
  config_.trackers = {"nobody"};
  EXPECT_THAT(ResolveError(), MatchesRegex(".*TUD-train/nobody: tracker 'nobody' folder does not exist"));
}

TEST_F(TrackEvalLayoutTest, MissingGtFileHonoursTheGtFileOption) {
  config_.gt_file = "gt/gt_body.txt";
  EXPECT_THAT(ResolveError(),
              MatchesRegex(".*TUD-Campus/gt/gt_body\\.txt: ground truth of sequence 'TUD-Campus' does not exist"));
  fs::copy(root_ / "gt" / "TUD-train" / "TUD-Campus" / "gt" / "gt.txt",
           root_ / "gt" / "TUD-train" / "TUD-Campus" / "gt" / "gt_body.txt");
  fs::copy(root_ / "gt" / "TUD-train" / "TUD-Stadtmitte" / "gt" / "gt.txt",
           root_ / "gt" / "TUD-train" / "TUD-Stadtmitte" / "gt" / "gt_body.txt");
  EXPECT_EQ(ResolveError(), "");
}

TEST_F(TrackEvalLayoutTest, SeqmapListingAMissingSequenceIsNamed) {
  std::ofstream(root_ / "gt" / "seqmaps" / "TUD-train.txt") << "name\nTUD-Campus\nTUD-Nowhere\n";
  EXPECT_THAT(ResolveError(), MatchesRegex(".*TUD-Nowhere: sequence 'TUD-Nowhere' \\(from .*\\) folder does not exist"));
}

TEST_F(TrackEvalLayoutTest, ExplicitSeqmapSelectsSequences) {
  std::ofstream(root_ / "one.txt") << "name\nTUD-Stadtmitte\n";
  config_.seqmap_file = root_ / "one.txt";
  const EvalPlan plan = ResolveEvalPlan(config_);
  ASSERT_EQ(plan.sequences.size(), 1u);
  EXPECT_EQ(plan.sequences[0].name, "TUD-Stadtmitte");
}

TEST_F(TrackEvalLayoutTest, UnreadableSeqmapIsNamed) {
  config_.seqmap_file = root_ / "missing.txt";
  EXPECT_THAT(ResolveError(), MatchesRegex(".*missing\\.txt: seqmap does not exist"));
}

TEST(ReadSeqmapTest, RejectsDuplicatesAndEmptyMaps) {
  const fs::path dir = fs::temp_directory_path() / "tgrsim_seqmap_test";
  fs::create_directories(dir);
  std::ofstream(dir / "dup.txt") << "name\na\nb\na\n";
  std::ofstream(dir / "empty.txt") << "name\n\n";
  try {
    ReadSeqmap(dir / "dup.txt");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex(".*dup\\.txt:4: sequence 'a' is listed twice"));
  }
  EXPECT_THROW(ReadSeqmap(dir / "empty.txt"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tgrsim::dataset
