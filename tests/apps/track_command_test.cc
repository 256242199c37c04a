// Runs `tgrsim track` as users do, on a small generated sequence: a tracker file that the evaluator
// scores; a sequence without frames, or a bad option, gives exit code 2 and one message.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "dataset/mot_file.h"
#include "dataset/npy_file.h"
#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tgrsim::testing::Slurp;

class TrackCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each case in its own process, possibly at the same time: one folder per process
    root_ = new fs::path(fs::temp_directory_path() / ("tgrsim_track_cli_" + std::to_string(getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    std::ofstream(*root_ / "small.yaml") << tgrsim::testing::kSmall;
    // the two sequences are generated once per build and copied: the cases write into them
    for (const char* images : {"", "--no-images"}) {
      const std::string name = std::string(images).empty() ? "seq" : "seq_noimg";
      const fs::path cached = tgrsim::testing::CachedSequence("track_command/" + name, tgrsim::testing::kSmall,
                                                              std::string("--duration 5 ") + images);
      ASSERT_FALSE(cached.empty()) << "tgrsim generate failed for " << name;
      fs::copy(cached, *root_ / name, fs::copy_options::recursive);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }

  int Run(const std::string& args, std::string* err) const { return tgrsim::testing::RunTgrsim(args, *root_, err); }

  static fs::path* root_;
};

fs::path* TrackCommandTest::root_ = nullptr;

TEST_F(TrackCommandTest, PerfectDetectionsGiveTracksTheEvaluatorScoresHigh) {
  std::string err;
  const fs::path seq = *root_ / "seq";
  const fs::path out = *root_ / "tgrmpt.txt";
  ASSERT_EQ(Run("track " + seq.string() + " --out " + out.string() + " --detector perfect", &err), 0) << err;
  const auto rows = tgrsim::dataset::ReadMotFile(out, tgrsim::dataset::MotFileKind::kTracker, 200);
  EXPECT_GT(rows.size(), 250u);
  ASSERT_EQ(Run("eval --gt " + (seq / "gt" / "gt.txt").string() + " --pred " + out.string() + " --json " +
                    (*root_ / "scores.json").string(),
                &err),
            0)
      << err;
  // the greeting and the first leg: every person in view is tracked, boxes from the Kalman filter
  const std::string json = Slurp(*root_ / "scores.json");
  EXPECT_THAT(json, HasSubstr("\"MOTA\""));
  const size_t at = json.find("\"MOTA\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stod(json.substr(at + 7)), 0.7) << json.substr(at, 40);
}

TEST_F(TrackCommandTest, ExportedDetectionsReadBackGiveTheSameTracks) {
  std::string err;
  const fs::path seq = *root_ / "seq";
  ASSERT_EQ(
      Run("track " + seq.string() + " --out " + (*root_ / "a.txt").string() + " --export-detections " + (seq / "det").string(),
          &err),
      0)
      << err;
  EXPECT_TRUE(fs::exists(seq / "det" / "det_wb.txt"));
  ASSERT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "b.txt").string() + " --detections files", &err), 0) << err;
  EXPECT_EQ(Slurp(*root_ / "a.txt"), Slurp(*root_ / "b.txt"));
  fs::remove_all(seq / "det");
  EXPECT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "b.txt").string() + " --detections files", &err), 2);
  EXPECT_THAT(err, HasSubstr("det_wb.txt: no such file"));
}

TEST_F(TrackCommandTest, ExportedFeaturesAloneGiveTheSameTracksWithoutFrames) {
  std::string err;
  const fs::path features = *root_ / "features";
  ASSERT_EQ(Run("track " + (*root_ / "seq").string() + " --out " + (*root_ / "fa.txt").string() + " --export-features " +
                    features.string(),
                &err),
            0)
      << err;
  ASSERT_TRUE(fs::exists(features / "det_wb.npy"));
  // the features as the tracker fused them, each part of unit length (the learned models' raw
  // embeddings are not): a deep_sort tool that normalises the concatenated vector then measures
  // the distances tgrsim's trackers measure
  for (const char* file : {"det_wb.npy", "det_hs.npy"}) {
    const tgrsim::dataset::NpyMatrix npy = tgrsim::dataset::ParseNpy(Slurp(features / file), file);
    ASSERT_GT(npy.rows, 100) << file;
    ASSERT_GT(npy.cols, 10 + 64) << file;  // 10 MOTChallenge columns, then the feature
    for (int64_t r = 0; r < npy.rows; ++r) {
      double squares = 0.0;
      for (int64_t c = 10; c < npy.cols; ++c) squares += npy.values[r * npy.cols + c] * npy.values[r * npy.cols + c];
      ASSERT_NEAR(std::sqrt(squares), 1.0, 1e-6) << file << " row " << r;
    }
  }
  // the same scenario without images: the deep_sort files carry everything the tracker needs
  ASSERT_EQ(Run("track " + (*root_ / "seq_noimg").string() + " --out " + (*root_ / "fb.txt").string() +
                    " --detections features:" + (features / "det_wb.npy").string() + "," + (features / "det_hs.npy").string(),
                &err),
            0)
      << err;
  EXPECT_EQ(Slurp(*root_ / "fa.txt"), Slurp(*root_ / "fb.txt"));
  EXPECT_GT(Slurp(*root_ / "fa.txt").size(), 1000u);
  // a wb file whose features have another dimension than the hs file's
  std::ofstream(*root_ / "wb_short.txt") << "1,-1,10,20,30,60,0.9,-1,-1,-1,0.5,0.5\n";
  EXPECT_EQ(Run("track " + (*root_ / "seq_noimg").string() + " --out " + (*root_ / "fc.txt").string() +
                    " --detections features:" + (*root_ / "wb_short.txt").string() + "," + (features / "det_hs.npy").string(),
                &err),
            2);
  EXPECT_THAT(err, HasSubstr("det_hs.npy: features of dimension 128"));  // the learned hs model's
  EXPECT_FALSE(fs::exists(*root_ / "fc.txt"));
}

TEST_F(TrackCommandTest, MalformedDetectionRowsAreRejected) {
  std::string err;
  const fs::path seq = *root_ / "seq_noimg";
  fs::create_directories(seq / "det");
  std::ofstream(seq / "det" / "det_wb.txt") << "1,-1,10,20,30,60,0.9\n2,-1,10,20,thirty,60,0.9\n";
  EXPECT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "m.txt").string() + " --detections files --tracker sort", &err),
            2);
  EXPECT_THAT(err, HasSubstr("det_wb.txt:2:"));
  EXPECT_THAT(err, HasSubstr("thirty"));
  EXPECT_FALSE(fs::exists(*root_ / "m.txt"));
  fs::remove_all(seq / "det");
}

TEST_F(TrackCommandTest, OnnxEmbedderRunsAndAWrongOutputSizeIsRejected) {
  std::string err;
  const fs::path model = fs::path(TGRSIM_TEST_DATA_DIR) / "onnx" / "tiny_reid.onnx";
  const fs::path seq = *root_ / "seq";
  // the test model gives 8 values per crop; the default config expects 512
  EXPECT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "o.txt").string() + " --embedder onnx:" + model.string(), &err),
            2);
  EXPECT_THAT(err, HasSubstr("tiny_reid.onnx: the model gives 8 values per crop, embedder.output_dim is 512"));
  EXPECT_FALSE(fs::exists(*root_ / "o.txt"));
  std::ofstream(*root_ / "onnx.yaml") << "embedder:\n  type: onnx\n  model: " << model.string() << "\n  output_dim: 8\n";
  EXPECT_EQ(
      Run("track " + seq.string() + " --out " + (*root_ / "o.txt").string() + " --config " + (*root_ / "onnx.yaml").string(),
          &err),
      0)
      << err;
  EXPECT_GT(Slurp(*root_ / "o.txt").size(), 1000u);
}

TEST_F(TrackCommandTest, AConfigFileSetsWhatTheFlagsSet) {
  std::string err;
  const fs::path seq = *root_ / "seq";
  std::ofstream(*root_ / "ds.yaml") << "tracker:\n  type: deepsort\n  gallery_budget: 7\ndetector:\n  seed: 4\n";
  ASSERT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "c1.txt").string() + " --config " + (*root_ / "ds.yaml").string(),
                &err),
            0)
      << err;
  ASSERT_EQ(Run("track " + seq.string() + " --out " + (*root_ / "c2.txt").string() +
                    " --tracker deepsort --gallery 7 --detector-seed 4",
                &err),
            0)
      << err;
  EXPECT_EQ(Slurp(*root_ / "c1.txt"), Slurp(*root_ / "c2.txt"));
  std::ofstream(*root_ / "bad.yaml") << "tracker:\n  type: tgrmpt\n  galery_budget: 7\n";
  EXPECT_EQ(
      Run("track " + seq.string() + " --out " + (*root_ / "c3.txt").string() + " --config " + (*root_ / "bad.yaml").string(),
          &err),
      2);
  EXPECT_THAT(err, HasSubstr("bad.yaml:3: unknown key 'tracker.galery_budget'"));
  std::ofstream(*root_ / "bad2.yaml") << "tracker:\n  type: tgrmpt\n  max_cosine_distance: 3\n";
  EXPECT_EQ(
      Run("track " + seq.string() + " --out " + (*root_ / "c3.txt").string() + " --config " + (*root_ / "bad2.yaml").string(),
          &err),
      2);
  EXPECT_THAT(err, HasSubstr("bad2.yaml:3: tracker.max_cosine_distance must lie in [0, 2], got 3"));
  EXPECT_FALSE(fs::exists(*root_ / "c3.txt"));
}

TEST_F(TrackCommandTest, EveryTrackerAndPartRuns) {
  std::string err;
  for (const char* args : {"--tracker deepsort", "--tracker sort", "--tracker bytetrack", "--features wb", "--features hs",
                           "--detections hog --tracker deepsort", "--distance min --gallery 5 --tau 0.3 --max-age 10"}) {
    EXPECT_EQ(Run("track " + (*root_ / "seq").string() + " --out " + (*root_ / "t.txt").string() + " " + args, &err), 0)
        << args << ": " << err;
  }
}

TEST_F(TrackCommandTest, AFolderOfSequencesGoesIntoTrackEvalsLayoutAndEvaluates) {
  std::string err;
  const fs::path ds = *root_ / "ds";
  ASSERT_EQ(
      Run("dataset " + (*root_ / "small.yaml").string() + " --out " + ds.string() + " --groups 1 --duration 0.6 --no-images",
          &err),
      0)
      << err;
  const fs::path data = *root_ / "trackers" / "TGRSIM-train" / "sort" / "data";
  ASSERT_EQ(Run("track " + (ds / "TGRSIM-train").string() + " --out " + data.string() + " --tracker sort", &err), 0) << err;
  EXPECT_TRUE(fs::exists(data / "G01_original.txt"));
  ASSERT_EQ(Run("eval --gt-folder " + ds.string() + " --trackers-folder " + (*root_ / "trackers").string() +
                    " --benchmark TGRSIM --split train",
                &err),
            0)
      << err;
  EXPECT_THAT(Slurp(*root_ / "out.txt"), HasSubstr("G01_original"));
}

TEST_F(TrackCommandTest, BadInputExitsWithTwo) {
  std::string err;
  EXPECT_EQ(Run("track " + (*root_ / "seq_noimg").string() + " --out " + (*root_ / "t.txt").string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("no such image (or not readable); appearance features and HOG need the frames"));
  EXPECT_EQ(Run("track " + (*root_ / "seq").string() + " --out " + (*root_ / "t.txt").string() + " --tracker magic", &err), 2);
  EXPECT_THAT(err, HasSubstr("--tracker must be tgrmpt, deepsort, sort"));
  EXPECT_THAT(err, HasSubstr("got 'magic'"));
  EXPECT_EQ(Run("track " + (*root_ / "seq").string() + " --out " + (*root_ / "t.txt").string() + " --gallery 0", &err), 2);
  EXPECT_THAT(err, HasSubstr("tracker.gallery_budget must be at least 1, got 0"));
  EXPECT_EQ(Run("track " + (*root_ / "nowhere").string() + " --out " + (*root_ / "t.txt").string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("nowhere/seqinfo.ini: no such file"));
  // SORT needs no frames
  EXPECT_EQ(Run("track " + (*root_ / "seq_noimg").string() + " --out " + (*root_ / "t.txt").string() + " --tracker sort", &err),
            0)
      << err;
}

}  // namespace
