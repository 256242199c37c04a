#include "tracker/hog_detector.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

struct TruthRow {
  Tlwh box;
  double visibility{0.0};
};

// Rows of a MOTChallenge ground-truth file as 0-based boxes.
std::vector<TruthRow> ReadTruth(const std::string& path) {
  std::vector<TruthRow> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double frame, id, x, y, w, h, consider, cls, visibility;
    if (fields >> frame >> id >> x >> y >> w >> h >> consider >> cls >> visibility)
      rows.push_back({{x - 1, y - 1, w, h}, visibility});
  }
  return rows;
}

// A rendered frame of the default tour (tests/data/hog): every person at least half visible is
// found with IoU >= 0.5 against the ground-truth box.
TEST(HogDetectorTest, FindsTheVisiblePeopleOfARenderedFrame) {
  const std::string dir = std::string(TGRSIM_TEST_DATA_DIR) + "/hog/";
  const cv::Mat frame = cv::imread(dir + "tour_default_frame100.jpg", cv::IMREAD_COLOR);
  ASSERT_FALSE(frame.empty());
  const std::vector<TruthRow> truth = ReadTruth(dir + "tour_default_frame100_gt.txt");
  ASSERT_EQ(truth.size(), 6u);
  const HogDetector detector(HogDetectorConfig{});
  const FrameDetections found = detector.Detect(frame);
  ASSERT_EQ(found.wb.size(), found.wb_confidence.size());
  int visible = 0;
  for (const TruthRow& t : truth) {
    if (t.visibility < 0.5) continue;
    ++visible;
    double best = 0.0;
    for (const Tlwh& box : found.wb) best = std::max(best, Iou(t.box, box));
    EXPECT_GE(best, 0.5) << "person at " << t.box.left << "," << t.box.top;
  }
  EXPECT_EQ(visible, 5);
  for (const double c : found.wb_confidence) {
    EXPECT_GT(c, 0.5);  // a positive SVM margin
    EXPECT_LT(c, 1.0);
  }
}

TEST(HogDetectorTest, ConfigValuesAreChecked) {
  HogDetectorConfig config;
  config.window_stride_px = 12;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
  config = {};
  config.upscale = 0.0;
  EXPECT_THROW(HogDetector{config}, InputError);
}

}  // namespace
}  // namespace tgrsim::tracker
