#include "experiment/experiment.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::experiment {
namespace {

namespace fs = std::filesystem;
using ::testing::MatchesRegex;

const std::string kHead =
    "scenario: ../scenarios/tour_default.yaml\n"
    "scales:\n"
    "  - {name: ci, groups: 2, rounds: [0, 1], duration_s: 45, image_px: 512}\n";

// The error of parsing text as an experiment ("" when it parses).
std::string ParseError(const std::string& text) {
  try {
    ParseExperimentYaml(text, "e.yaml", ".");
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

TEST(ExperimentTest, PaperFileExpandsItsSweeps) {
  const Experiment e = ReadExperimentFile(fs::path(TGRSIM_SOURCE_DIR) / "experiments" / "paper.yaml");
  EXPECT_EQ(e.default_scale, "ci");
  EXPECT_EQ(e.scales.size(), 3u);
  EXPECT_EQ(e.scales.at("paper").groups, 18);
  EXPECT_EQ(e.scales.at("paper").image_px, 1024);
  // Table II: 4; Fig. 4: 10 taus x 2 distances; Table III: 3; Table V: 6
  EXPECT_EQ(e.variants.size(), 4u + 20u + 3u + 6u);
  int fig4 = 0;
  for (const ExperimentVariant& v : e.variants) {
    if (v.table != "fig4") continue;
    ++fig4;
    ASSERT_TRUE(v.tau && v.distance);
    EXPECT_EQ(v.name, "fig4_tau" + ShortestText(*v.tau) + "_" + *v.distance);
    EXPECT_EQ(v.sweep.at("tau"), *v.tau);
  }
  EXPECT_EQ(fig4, 20);
  EXPECT_EQ(e.variants.front().name, "alpha_30");
  EXPECT_EQ(e.variants.front().paper.at("casual").at("HOTA"), 33.6);
  EXPECT_FALSE(e.checks.empty());
}

TEST(ExperimentTest, TwoListsGiveEveryCombination) {
  const Experiment e =
      ParseExperimentYaml(kHead + "variants:\n  - {name: s, table: x, tau: [0.5, 0.7], max_age: [0, 30, 100]}\n", "e.yaml", ".");
  ASSERT_EQ(e.variants.size(), 6u);
  EXPECT_EQ(e.variants[0].name, "s_tau0.5_max_age0");
  EXPECT_EQ(e.variants[5].name, "s_tau0.7_max_age100");
  EXPECT_EQ(*e.variants[5].max_age, 100);
}

TEST(ExperimentTest, BadFilesNameFileAndLine) {
  EXPECT_THAT(ParseError(kHead + "variants:\n  - name: a\n    table: x\n    alpha: 3\n"),
              MatchesRegex("e\\.yaml:7: unknown key 'variants\\[0\\]\\.alpha'"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - name: a\n    table: x\n    tau: []\n"),
              MatchesRegex("e\\.yaml:7: variants\\[0\\]\\.tau is a sweep with no values"));
  EXPECT_THAT(ParseError(kHead + "scale: huge\nvariants: []\n"), MatchesRegex("e\\.yaml:4: scale must be one of ci, got 'huge'"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - {name: a, table: x, tracker: nope}\n"),
              MatchesRegex("e\\.yaml:5: variant a: tracker must be one of .*, got 'nope'"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - {name: a, table: x}\n  - {name: a, table: y}\n"),
              MatchesRegex("e\\.yaml:6: variant name 'a' is given twice"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - {name: a, table: x}\nchecks:\n  - {check: a.HOTA > b.HOTA}\n"),
              MatchesRegex("e\\.yaml:7: check 'a\\.HOTA > b\\.HOTA' names variant 'b', which no variant is"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - {name: a, table: x}\nchecks:\n  - {check: a.SPEED > a.HOTA}\n"),
              MatchesRegex("e\\.yaml:7: check .* names metric 'SPEED'.*"));
  EXPECT_THAT(ParseError(kHead + "variants:\n  - {name: a, table: x, boxes: feet}\n"),
              MatchesRegex("e\\.yaml:5: variant a: boxes must be one of wb or hs, got 'feet'"));
  EXPECT_THAT(ParseError("scales: []\nvariants: []\n"), MatchesRegex("e\\.yaml:1: missing key 'scenario'"));
  EXPECT_THAT(ParseError("scenario: s.yaml\nscales:\n  - {name: ci, groups: 0}\nvariants: []\n"),
              MatchesRegex("e\\.yaml:3: scale ci: groups must be at least 1, got 0"));
}

TEST(ExperimentTest, TheHeadShoulderRowTracksHeadShoulders) {
  const Experiment e = ReadExperimentFile(fs::path(TGRSIM_SOURCE_DIR) / "experiments" / "paper.yaml");
  const auto hs =
      std::find_if(e.variants.begin(), e.variants.end(), [](const ExperimentVariant& v) { return v.name == "parts_hs"; });
  ASSERT_NE(hs, e.variants.end());
  EXPECT_EQ(hs->boxes.value_or(""), "hs");
  EXPECT_EQ(hs->features.value_or(""), "hs");
}

// A detection source that reads a sequence's files, or one that is not registered: refused before
// anything is written.
TEST(ExperimentTest, DetectionsThatCannotRunWriteNothing) {
  const Experiment e = ParseExperimentYaml(kHead + "variants: []\n", "e.yaml", fs::path(TGRSIM_SOURCE_DIR) / "experiments");
  const fs::path out = fs::temp_directory_path() / "tgrsim_experiment_bad_detections";
  fs::remove_all(out);
  ExperimentOptions options;
  options.out = out;
  auto error_of = [&](const std::string& detections) {
    options.detections = detections;
    try {
      RunExperiment(e, options);
      return std::string("no error");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
  };
  EXPECT_THAT(error_of("yolo"), MatchesRegex("--detections must be one of .*learned.*, got 'yolo'"));
  EXPECT_THAT(error_of("files"), MatchesRegex("experiment: detection source files reads a sequence's files; .*"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(ExperimentTest, UnknownScaleWritesNothing) {
  const Experiment e = ParseExperimentYaml(kHead + "variants: []\n", "e.yaml", ".");
  const fs::path out = fs::temp_directory_path() / "tgrsim_experiment_unknown_scale";
  fs::remove_all(out);
  ExperimentOptions options;
  options.scale = "paper";
  options.out = out;
  try {
    RunExperiment(e, options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex("--scale must be one of ci \\(the scales of e\\.yaml\\), got 'paper'"));
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace tgrsim::experiment
