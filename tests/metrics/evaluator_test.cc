#include "metrics/evaluator.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "metrics/report.h"
#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

namespace fs = std::filesystem;
using ::testing::MatchesRegex;

const std::vector<std::string> kCountFields = {"CLR_FN", "CLR_FP", "Frag", "IDFN", "IDFP", "IDSW", "IDTP", "ML", "MT", "PT"};

// Evaluates one fixture case and checks every field of its expected.json.
void CheckFixture(const std::string& name, const std::string& benchmark, const std::string& tracker) {
  const fs::path root = fs::path(TGRSIM_TEST_DATA_DIR) / "mot" / name;
  dataset::EvalLayoutConfig layout;
  layout.gt_folder = root / "gt";
  layout.trackers_folder = root / "trackers";
  layout.benchmark = benchmark;
  const nlohmann::json got = ToJson(EvaluatePlan(dataset::ResolveEvalPlan(layout), EvalOptions{})).at(tracker);
  std::ifstream stream(root / "expected.json");
  const nlohmann::json expected = nlohmann::json::parse(stream);
  int checked = 0;
  for (const auto& [sequence, fields] : expected.items()) {
    ASSERT_TRUE(got.contains(sequence)) << sequence;
    for (const auto& [field, value] : fields.items()) {
      ASSERT_TRUE(got.at(sequence).contains(field)) << sequence << " " << field;
      const nlohmann::json& actual = got.at(sequence).at(field);
      if (std::find(kCountFields.begin(), kCountFields.end(), field) != kCountFields.end()) {
        EXPECT_TRUE(actual.is_number_integer()) << field;
        EXPECT_EQ(actual.get<long long>(), static_cast<long long>(value.get<double>())) << sequence << " " << field;
      } else {
        // the requirement is 1e-9; the sums follow numpy's order, so the figures agree to the last bits
        EXPECT_NEAR(actual.get<double>(), value.get<double>(), 1e-9) << sequence << " " << field;
        EXPECT_DOUBLE_EQ(actual.get<double>(), value.get<double>()) << sequence << " " << field;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * 24);
}

TEST(EvaluatorFixtureTest, TudMatchesTheReferenceEvaluators) { CheckFixture("tud", "TUD", "pymot_test"); }

TEST(EvaluatorFixtureTest, ToyMatchesTheReferenceEvaluators) { CheckFixture("toy", "TOY", "toytracker"); }

// Summary fields flattened, for whole-result comparisons.
std::vector<std::pair<std::string, double>> Flatten(const SequenceScores& scores) {
  std::vector<std::pair<std::string, double>> out;
  for (const FieldGroup& group : SummaryFields(scores)) {
    for (const NamedValue& field : group.fields) out.emplace_back(field.name, field.value);
  }
  return out;
}

SequenceScores ScoreRows(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int length) {
  return ScoreSequence(testing::Prepare(gt, tracker, length), MetricSelection{});
}

TEST(EvaluatorPropertyTest, PerfectTrackerScoresOneEverywhere) {
  const testing::RandomCase c = testing::MakeRandomCase(21, 6, 300);
  std::vector<dataset::MotRow> perfect = c.gt;
  for (auto& row : perfect) row.id = row.id * 3 + 5;
  const SequenceScores s = ScoreRows(c.gt, perfect, c.seq_length);
  int checked = 0;
  for (const FieldGroup& group : SummaryFields(s)) {
    for (const NamedValue& field : group.fields) {
      if (field.is_count) continue;
      EXPECT_DOUBLE_EQ(field.value, field.name == "PTR" || field.name == "MLR" ? 0.0 : 1.0) << field.name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12 * 3 + 9 + 3);
  EXPECT_EQ(s.clear->idsw, 0);
  EXPECT_EQ(s.identity->idtp, static_cast<int>(c.gt.size()));
}

TEST(EvaluatorPropertyTest, RelabellingTrackerIdsChangesNothing) {
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const testing::RandomCase c = testing::MakeRandomCase(40 + seed, 6, 250);
    std::vector<dataset::MotRow> relabelled = c.tracker;
    // a permutation that reverses the id order, so the contiguous relabelling changes too
    for (auto& row : relabelled) row.id = 100000 - row.id * 7;
    const auto a = Flatten(ScoreRows(c.gt, c.tracker, c.seq_length));
    const auto b = Flatten(ScoreRows(c.gt, relabelled, c.seq_length));
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k].second, b[k].second, 1e-12) << a[k].first;
  }
}

TEST(EvaluatorPropertyTest, FrameOrderInTheFileChangesNothing) {
  const testing::RandomCase c = testing::MakeRandomCase(50, 6, 250);
  // shuffle whole frames (rows of one frame keep their order, as TrackEval reads them)
  std::vector<int> frame_order(static_cast<size_t>(c.seq_length));
  for (int t = 0; t < c.seq_length; ++t) frame_order[static_cast<size_t>(t)] = t + 1;
  std::mt19937_64 rng(5);
  std::shuffle(frame_order.begin(), frame_order.end(), rng);
  auto shuffled = [&](const std::vector<dataset::MotRow>& rows) {
    std::vector<dataset::MotRow> out;
    for (const int frame : frame_order) {
      for (const auto& row : rows) {
        if (row.frame_index == frame) out.push_back(row);
      }
    }
    return out;
  };
  const auto a = Flatten(ScoreRows(c.gt, c.tracker, c.seq_length));
  const auto b = Flatten(ScoreRows(shuffled(c.gt), shuffled(c.tracker), c.seq_length));
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].second, b[k].second) << a[k].first;
}

TEST(EvaluatorPropertyTest, EmptyTrackerFileScoresZeroWithoutFailing) {
  const testing::RandomCase c = testing::MakeRandomCase(60, 5, 100);
  const SequenceScores s = ScoreRows(c.gt, {}, c.seq_length);
  for (const auto& [name, value] : Flatten(s)) {
    if (name == "LocA" || name == "LocA(0)" || name == "TGR_LocA" || name == "TGR_LocA(0)" || name == "TGRP_LocA" ||
        name == "TGRP_LocA(0)" || name == "MLR" || name == "CLR_FN" || name == "ML" || name == "IDFN" || name == "GT_Dets" ||
        name == "GT_IDs") {
      continue;
    }
    EXPECT_EQ(value, 0.0) << name;
  }
  EXPECT_EQ(s.clear->clr_fn, static_cast<int>(c.gt.size()));
}

TEST(EvaluatorTest, OneSequenceFormInfersLengthFromTheFiles) {
  const fs::path dir = fs::temp_directory_path() / "tgrsim_evaluator_files";
  fs::create_directories(dir);
  std::ofstream(dir / "gt.txt") << "1,1,0,0,10,10,1,1,1\n3,1,0,0,10,10,1,1,1\n";
  std::ofstream(dir / "pred.txt") << "1,5,0,0,10,10,1,-1,-1,-1\n4,5,0,0,10,10,1,-1,-1,-1\n";
  const SequenceScores s = EvaluateFiles(dir / "gt.txt", dir / "pred.txt", std::nullopt, EvalOptions{});
  EXPECT_EQ(s.clear->clr_frames, 4);
  EXPECT_EQ(s.clear->clr_tp, 1);
  EXPECT_THROW(EvaluateFiles(dir / "gt.txt", dir / "pred.txt", 3, EvalOptions{}), InputError);
  fs::remove_all(dir);
}

TEST(MetricSelectionTest, ParsesNamesCaseInsensitively) {
  const MetricSelection s = MetricSelection::Parse("hota, Identity,TGR_HOTA");
  EXPECT_TRUE(s.hota);
  EXPECT_TRUE(s.identity);
  EXPECT_TRUE(s.tgr_hota);
  EXPECT_FALSE(s.clear);
  EXPECT_FALSE(s.tgrp_hota);
  try {
    MetricSelection::Parse("HOTA,MOTX");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex("--metrics: unknown metric 'MOTX'.*"));
  }
}

}  // namespace
}  // namespace tgrsim::metrics
