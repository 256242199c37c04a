// SequenceTracker on detection files: a frame with head-shoulder boxes and no whole-body box (what
// a learned detector gives for a person whose body it misses) is embedded and tracked, not refused.
#include "tracker/sequence_tracking.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tracker/registry.h"

namespace tgrsim::tracker {
namespace {

namespace fs = std::filesystem;

TEST(SequenceTrackerTest, AFrameWithHeadShoulderBoxesOnlyIsTracked) {
  const fs::path dir = fs::temp_directory_path() / ("tgrsim_seq_tracking_" + std::to_string(::getpid()));
  fs::create_directories(dir / "det");
  // frame 1: a person with both boxes; frame 2: only its head-shoulder box; frame 3: both again
  std::ofstream(dir / "det" / "det_wb.txt") << "1,-1,101,51,40,120,0.95,-1,-1,-1\n3,-1,103,51,40,120,0.95,-1,-1,-1\n";
  std::ofstream(dir / "det" / "det_hs.txt")
      << "1,-1,111,51,20,30,0.9,-1,-1,-1\n2,-1,112,51,20,30,0.9,-1,-1,-1\n3,-1,113,51,20,30,0.9,-1,-1,-1\n";
  for (const FeatureParts parts : {FeatureParts::kBoth, FeatureParts::kHeadShoulder}) {
    TrackingOptions options;
    options.detector = MakeDetectionSourceSpec("files");
    options.embedder = EmbedderKind::kBuiltin;
    options.parts = parts;
    options.export_features = dir / "features";
    SequenceTracker tracker(options, {320, 240, 25.0});
    tracker.LoadSequenceFiles(dir, 3);
    const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
    EXPECT_NO_THROW(tracker.Step(1, {}, grey));
    EXPECT_NO_THROW(tracker.Step(2, {}, grey));
    EXPECT_NO_THROW(tracker.Step(3, {}, grey));
    EXPECT_NO_THROW(tracker.WriteExports());
    EXPECT_TRUE(fs::is_regular_file(dir / "features" / "det_hs.npy"));
  }
  fs::remove_all(dir);
}

// boxes: hs: the tracker follows and reports the head-shoulder boxes (20 x 30 here), with or without
// appearance; the whole-body boxes (40 x 120) only lend their features.
TEST(SequenceTrackerTest, HeadShoulderBoxesTrackedAreReported) {
  const fs::path dir = fs::temp_directory_path() / ("tgrsim_seq_tracking_hs_" + std::to_string(::getpid()));
  fs::create_directories(dir / "det");
  std::ofstream wb(dir / "det" / "det_wb.txt");
  std::ofstream hs(dir / "det" / "det_hs.txt");
  for (int frame = 1; frame <= 6; ++frame) {
    wb << frame << ",-1," << 100 + frame << ",51,40,120,0.95,-1,-1,-1\n";
    hs << frame << ",-1," << 110 + frame << ",51,20,30,0.9,-1,-1,-1\n";
  }
  wb.close();
  hs.close();
  for (const char* name : {"sort", "tgrmpt"}) {
    TrackingOptions options;
    options.detector = MakeDetectionSourceSpec("files");
    options.embedder = EmbedderKind::kBuiltin;
    options.tracker = MakeTrackerSpec(name);
    options.boxes = TrackedBoxes::kHeadShoulder;
    SequenceTracker tracker(options, {320, 240, 25.0});
    tracker.LoadSequenceFiles(dir, 6);
    const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
    std::vector<dataset::MotRow> last;
    for (int frame = 1; frame <= 6; ++frame) last = tracker.Step(frame, {}, grey);
    ASSERT_EQ(last.size(), 1u) << name;
    EXPECT_NEAR(last[0].width, 20.0, 1.0) << name;
    EXPECT_NEAR(last[0].height, 30.0, 1.0) << name;
    EXPECT_NEAR(last[0].x, 116.0, 2.0) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tgrsim::tracker
