// Runs `tgrsim det-data` and `tgrsim det-eval` as users do: a tiny frame set, the simulated
// detector's figures, its detections scored again from the COCO results file; bad input gives exit
// code 2 and one message naming the file, and nothing written.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tgrsim::testing::kSmall;
using tgrsim::testing::Slurp;

TEST(DetCommandTest, FramesFiguresResultsAndBadInput) {
  const fs::path root = fs::temp_directory_path() / ("tgrsim_det_cli_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "scenario.yaml") << kSmall;
  auto run = [&](const std::string& args, std::string* err) { return tgrsim::testing::RunTgrsim(args, root, err); };
  std::string err;
  const fs::path data = root / "data";
  ASSERT_EQ(
      run("det-data " + (root / "scenario.yaml").string() + " --out " + data.string() + " --groups 2 --duration 2 --every 10",
          &err),
      0)
      << err;
  ASSERT_TRUE(fs::is_regular_file(data / "annotations" / "test.json"));

  // the simulated detector on the test split; its detections written and scored again as a results file
  const fs::path figures = root / "figures.json";
  const fs::path detections = root / "detections.json";
  ASSERT_EQ(
      run("det-eval " + data.string() + " --detector sim --json " + figures.string() + " --detections " + detections.string(),
          &err),
      0)
      << err;
  const nlohmann::json first = nlohmann::json::parse(Slurp(figures));
  EXPECT_EQ(first.at("split"), "test");
  EXPECT_EQ(first.at("images").get<int>(), 25);  // 5 rounds x 5 frames of the test group
  for (const char* name : {"whole_body", "head_shoulder"}) {
    const nlohmann::json& c = first.at("classes").at(name);
    EXPECT_GT(c.at("positives").get<int>(), 0) << name;
    EXPECT_GT(c.at("AP50").get<double>(), 0.1) << name;  // it finds people (small frames: many hs boxes are tiny)
    EXPECT_LE(c.at("AP50").get<double>(), 1.0) << name;
    EXPECT_GE(c.at("AP50").get<double>(), c.at("AP50_95").get<double>()) << name;
  }
  const fs::path again = root / "again.json";
  ASSERT_EQ(run("det-eval " + data.string() + " --results " + detections.string() + " --json " + again.string(), &err), 0) << err;
  const nlohmann::json second = nlohmann::json::parse(Slurp(again));
  EXPECT_EQ(second.at("classes"), first.at("classes"));

  // bad input: exit 2, the file named, no output file
  const fs::path out = root / "never.json";
  EXPECT_EQ(run("det-eval " + (root / "missing").string() + " --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("annotations/test.json: no such file"));
  EXPECT_EQ(run("det-eval " + data.string() + " --model " + (root / "none.onnx").string() + " --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("none.onnx: no such model file"));
  const fs::path not_coco = root / "not_coco";
  fs::create_directories(not_coco / "annotations");
  std::ofstream(not_coco / "annotations" / "test.json") << "{\"images\": [], \"categories\": []}";
  EXPECT_EQ(run("det-eval " + not_coco.string() + " --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("test.json: not a COCO file (no 'annotations' list)"));
  std::ofstream(not_coco / "annotations" / "test.json") << "{\"images\": [\n{\"id\": 1,}]}";
  EXPECT_EQ(run("det-eval " + not_coco.string() + " --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("test.json: not JSON (parse error at line 2, column"));
  std::ofstream(detections) << "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [0, 0, -1, 2], \"score\": 0.5}]";
  EXPECT_EQ(run("det-eval " + data.string() + " --results " + detections.string() + " --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("detections.json: [0]: image_id 1 is not an image of the ground truth"));
  EXPECT_EQ(run("det-eval " + data.string() + " --detector files --json " + out.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("reads a sequence's files"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("det-data " + (root / "scenario.yaml").string() + " --out " + (root / "d2").string() + " --every 0", &err), 2);
  EXPECT_THAT(err, HasSubstr("--every must lie in 1..100000, got 0"));
  EXPECT_FALSE(fs::exists(root / "d2"));
  fs::remove_all(root);
}

}  // namespace
