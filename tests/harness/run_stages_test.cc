// The stages of `tgrsim run` that need no rendering, against figures derived by hand.
#include "harness/run_stages.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "dataset/mot_file.h"

namespace tgrsim::harness {
namespace {

using ::testing::HasSubstr;

dataset::MotRow Row(int frame, int id, double x) {
  dataset::MotRow r;
  r.frame_index = frame;
  r.id = id;
  r.x = x;
  r.y = 100.0;
  r.width = 50.0;
  r.height = 120.0;
  return r;
}

TEST(RunStagesTest, ScoreRunCountsAnIdSwitchByHand) {
  // two people far apart for 40 frames, tracked exactly; the tracker swaps person 1's id from 7 to
  // 9 at frame 21: 80 true positives, 1 id switch, MOTA = 1 - 1/80; person 1 is half with each id
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracks;
  for (int f = 1; f <= 40; ++f) {
    gt.push_back(Row(f, 1, 100.0));
    gt.push_back(Row(f, 2, 600.0));
    tracks.push_back(Row(f, f <= 20 ? 7 : 9, 100.0));
    tracks.push_back(Row(f, 8, 600.0));
  }
  const RunScores s = ScoreRun(gt, tracks, 40, metrics::IdEventConfig{}, "t");
  EXPECT_EQ(s.figures.at("IDSW"), 1.0);
  EXPECT_DOUBLE_EQ(s.figures.at("MOTA"), 1.0 - 1.0 / 80.0);
  EXPECT_EQ(s.figures.at("CLR_TP"), 80.0);
  // IDF1: person 2 all 40 frames, person 1 the better half (20): IDTP 60 of 80 on both sides
  EXPECT_DOUBLE_EQ(s.figures.at("IDF1"), 60.0 / 80.0);
  EXPECT_EQ(s.figures.at("EVENT_IDSW"), 1.0);
  EXPECT_EQ(s.figures.at("REAPPEARANCES"), 0.0);
  EXPECT_TRUE(std::isnan(s.figures.at("REAPPEAR_SAME_ID")));  // no re-appearance: not a number
  EXPECT_EQ(s.figures.at("SETTLED_IDSW") + s.figures.at("ENTRY_EXIT_IDSW"), 1.0);
}

// Every tracker output the fuzzer found (tests/data/fuzz_regressions/tracker_output/): scored, or
// refused with an InputError naming the tracker file and the row's line.
TEST(RunStagesTest, FuzzFoundTrackerOutputsScoreOrNameTheirFile) {
  std::vector<dataset::MotRow> gt;
  for (int f = 1; f <= 200; ++f) gt.push_back(Row(f, 1, 100.0));
  const std::filesystem::path dir = std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "fuzz_regressions" / "tracker_output";
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++inputs;
    try {
      const std::vector<dataset::MotRow> tracks =
          dataset::ParseMotText(ReadTextFile(entry.path()), "found.txt", dataset::MotFileKind::kTracker, 200);
      ScoreRun(gt, tracks, 200, metrics::IdEventConfig{}, "found.txt");
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), ::testing::StartsWith("found.txt:")) << entry.path();
    }
  }
  EXPECT_GE(inputs, 1);
  // the first finding: a row of class 120 at line 11, named by the tracker file (it named the tracker)
  const std::vector<dataset::MotRow> tracks =
      dataset::ParseMotText(ReadTextFile(dir / "class_120_row.txt"), "found.txt", dataset::MotFileKind::kTracker, 200);
  try {
    ScoreRun(gt, tracks, 200, metrics::IdEventConfig{}, "found.txt");
    ADD_FAILURE() << "a class-120 row was scored";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ::testing::StartsWith("found.txt:11: class 120"));
  }
}

TEST(RunStagesTest, MetricsJsonHoldsCriteriaFiguresAndNullForNan) {
  Scenario scenario;
  scenario.name = "demo";
  RunResult result;
  result.tracker_name = "ocsort";
  result.figures = {{"HOTA", 0.5}, {"REAPPEAR_SAME_ID", std::nan("")}};
  result.verdicts = Judge({ParseCriterion("HOTA >= 0.4"), ParseCriterion("REAPPEAR_SAME_ID >= 0.5")}, result.figures);
  result.passed = false;
  result.timings.frames = 10;
  result.timings.total_s = 2.0;
  const nlohmann::json json = nlohmann::json::parse(FormatMetricsJson(scenario, result));
  EXPECT_EQ(json["scenario"], "demo");
  EXPECT_EQ(json["tracker"], "ocsort");
  EXPECT_EQ(json["frames"], 10);
  EXPECT_EQ(json["metrics"]["HOTA"], 0.5);
  EXPECT_TRUE(json["metrics"]["REAPPEAR_SAME_ID"].is_null());
  ASSERT_EQ(json["criteria"].size(), 2u);
  EXPECT_EQ(json["criteria"][0]["passed"], true);
  EXPECT_EQ(json["criteria"][1]["passed"], false);
  EXPECT_TRUE(json["criteria"][1]["value"].is_null());
  EXPECT_DOUBLE_EQ(json["fps"].get<double>(), 5.0);
}

TEST(RunStagesTest, CheckRunInputRefusesWhatCannotRun) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "tgrsim_run_stages_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "not_a_report");
  { std::ofstream(root / "not_a_report" / "x.txt") << "x"; }
  Scenario scenario;
  RunOptions options;
  options.report_dir = root / "report";
  options.tracker_output = root / "missing.txt";
  EXPECT_THROW(
      {
        try {
          CheckRunInput(scenario, options);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("missing.txt: no such tracker output file"));
          throw;
        }
      },
      InputError);
  options.tracker_command = "true";
  EXPECT_THROW(CheckRunInput(scenario, options), InputError);
  options = RunOptions{};
  options.report_dir = root / "not_a_report";
  try {
    CheckRunInput(scenario, options);
    ADD_FAILURE() << "a folder that is not a report was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a tgrsim run report (no metrics.json and scenario.yaml)"));
  }
  scenario.tracking.detector = tracker::MakeDetectionSourceSpec("files");
  options.report_dir = root / "report";
  try {
    CheckRunInput(scenario, options);
    ADD_FAILURE() << "a file source was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("detector.source files reads a sequence's files"));
  }
  // head-shoulder tracks: a scenario's criteria score whole bodies
  scenario.tracking.detector = tracker::MakeDetectionSourceSpec("sim");
  scenario.tracking.boxes = tracker::TrackedBoxes::kHeadShoulder;
  try {
    CheckRunInput(scenario, options);
    ADD_FAILURE() << "head-shoulder tracks were accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("run: tracker.boxes hs: a scenario's criteria score whole-body tracks"));
  }
  std::filesystem::remove_all(root);
}

TEST(RunStagesTest, PathsFollowTrackEvalsLayout) {
  const RunPaths p = RunPaths::Of("/r", "tour");
  EXPECT_EQ(p.sequence_dir, std::filesystem::path("/r/gt/TGRSIM-test/tour"));
  EXPECT_EQ(p.input_dir, std::filesystem::path("/r/tracker_input/tour"));
}

}  // namespace
}  // namespace tgrsim::harness
