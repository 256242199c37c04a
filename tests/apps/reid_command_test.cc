// Runs `tgrsim reid-data` and `tgrsim reid-eval` as users do: a tiny crop set, its figures as JSON;
// bad input gives exit code 2 and one message naming the file or folder, and nothing written.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tgrsim::testing::kSmall;
using tgrsim::testing::Slurp;

class ReidCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per process: ctest runs each case in a process of its own, in parallel
    root_ = new fs::path(fs::temp_directory_path() / ("tgrsim_reid_cli_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    std::ofstream(*root_ / "scenario.yaml") << kSmall;
    std::string err;
    data_status_ =
        tgrsim::testing::RunTgrsim("reid-data " + (*root_ / "scenario.yaml").string() + " --out " + (*root_ / "crops").string() +
                                       " --groups 2 --duration 2 --every 5 --min-visibility 0.2",
                                   *root_, &err);
    data_err_ = new std::string(err);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete data_err_;
  }
  int Run(const std::string& args, std::string* err) const { return tgrsim::testing::RunTgrsim(args, *root_, err); }
  void CheckFiguresForEveryPartAndRoundKind() const;
  void CheckBadFoldersAndNamesAreNamed() const;

  static fs::path* root_;
  static int data_status_;
  static std::string* data_err_;
};

fs::path* ReidCommandTest::root_ = nullptr;
int ReidCommandTest::data_status_ = -1;
std::string* ReidCommandTest::data_err_ = nullptr;

// One test, one crop set: each gtest case runs in its own process under ctest.
TEST_F(ReidCommandTest, CropsFiguresAndBadInput) {
  ASSERT_EQ(data_status_, 0) << *data_err_;
  {
    SCOPED_TRACE("CropsThenFiguresForEveryPartAndRoundKind");
    CheckFiguresForEveryPartAndRoundKind();
  }
  {
    SCOPED_TRACE("BadFoldersAndNamesAreNamed");
    CheckBadFoldersAndNamesAreNamed();
  }
}

void ReidCommandTest::CheckFiguresForEveryPartAndRoundKind() const {
  std::string err;
  const fs::path json = *root_ / "figures.json";
  const fs::path png = *root_ / "distances.png";
  ASSERT_EQ(Run("reid-eval " + (*root_ / "crops").string() + " --embedder builtin --json " + json.string() + " --histogram " +
                    png.string(),
                &err),
            0)
      << err;
  const cv::Mat histogram = cv::imread(png.string());
  EXPECT_GT(histogram.cols, 1000);  // two panels
  const nlohmann::json figures = nlohmann::json::parse(Slurp(json));
  for (const char* part : {"wb", "hs", "wb+hs"}) {
    for (const char* rounds : {"casual", "same_cloth"}) {
      const nlohmann::json& within = figures.at(part).at(rounds).at("within_round");
      EXPECT_GT(within.at("queries").get<int>(), 0) << part << " " << rounds;
      const double rank1 = within.at("rank1").get<double>();
      EXPECT_TRUE(rank1 >= 0.0 && rank1 <= 1.0);
    }
  }
}

void ReidCommandTest::CheckBadFoldersAndNamesAreNamed() const {
  std::string err;
  EXPECT_EQ(Run("reid-eval " + (*root_ / "nothing").string(), &err), 2);
  EXPECT_EQ(err, "tgrsim: " + (*root_ / "nothing" / "wb" / "query").string() +
                     ": no such folder (expected the Market-1501 layout of tgrsim reid-data)\n");
  // a copy with a stray file in the gallery
  fs::copy(*root_ / "crops", *root_ / "stray", fs::copy_options::recursive);
  std::ofstream(*root_ / "stray" / "hs" / "bounding_box_test" / "notes.jpg") << "x";
  const fs::path json = *root_ / "stray.json";
  EXPECT_EQ(Run("reid-eval " + (*root_ / "stray").string() + " --embedder builtin --json " + json.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("notes.jpg: not a Market-1501 crop name"));
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(*root_ / "stray" / "reid_distances_builtin.png"));
  // an empty split
  fs::remove_all(*root_ / "stray" / "wb" / "query");
  fs::create_directories(*root_ / "stray" / "wb" / "query");
  EXPECT_EQ(Run("reid-eval " + (*root_ / "stray").string() + " --embedder builtin", &err), 2);
  EXPECT_THAT(err, HasSubstr("query: no crops (an empty split)"));
  EXPECT_EQ(Run("reid-eval " + (*root_ / "crops").string() + " --embedder histogram", &err), 2);
  EXPECT_THAT(err, HasSubstr("--embedder must be builtin, learned or onnx:PATH, got 'histogram'"));
  EXPECT_FALSE(fs::exists(*root_ / "crops" / "reid_distances_histogram.png"));
  EXPECT_EQ(Run("reid-eval " + (*root_ / "crops").string() + " --embedder onnx:" + (*root_ / "none.onnx").string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("none.onnx"));
  // reid-data: bad values named, nothing written
  EXPECT_EQ(Run("reid-data " + (*root_ / "scenario.yaml").string() + " --out " + (*root_ / "bad").string() + " --every 0", &err),
            2);
  EXPECT_EQ(err, "tgrsim: reid-data: --every must lie in 1..100000, got 0\n");
  EXPECT_FALSE(fs::exists(*root_ / "bad"));
}

}  // namespace
