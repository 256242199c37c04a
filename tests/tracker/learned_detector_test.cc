// The learned detector: decoding worked out by hand on made-up network outputs, models refused with
// their file named, and OpenCV DNN against PyTorch's outputs on fixture frames (the parity test the
// training script's smoke test runs on a fresh model).
#include "tracker/learned_detector.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "dataset/npy_file.h"

namespace tgrsim::tracker {
namespace {

namespace fs = std::filesystem;

// Outputs of a 4 x 4 cell grid, everything zero.
DetectorOutputs Grid(int rows = 4, int cols = 4) {
  DetectorOutputs o;
  o.rows = rows;
  o.cols = cols;
  o.heatmap = cv::Mat::zeros(2, rows * cols, CV_32F);
  o.boxes = cv::Mat::zeros(8, rows * cols, CV_32F);
  return o;
}

void Put(DetectorOutputs& o, int c, int row, int col, float score, float dx, float dy, float w, float h) {
  const int k = row * o.cols + col;
  o.heatmap.at<float>(c, k) = score;
  o.boxes.at<float>(4 * c + 0, k) = dx;
  o.boxes.at<float>(4 * c + 1, k) = dy;
  o.boxes.at<float>(4 * c + 2, k) = w;
  o.boxes.at<float>(4 * c + 3, k) = h;
}

LearnedDetectorConfig SixteenPixelInput() {
  LearnedDetectorConfig c;
  c.input_px = 16;  // 4 cells of 4 px
  c.stride = 4;
  return c;
}

// A peak at cell (row 1, col 2) with offset (0.5, 0.25): centre (2.5 * 4, 1.25 * 4) = (10, 5) input
// px; 6 x 4 px; in a 32 x 64 frame (scale 2 across, 4 down): centre (20, 20), 12 x 16 -> (14, 12).
TEST(LearnedDetectorDecodeTest, APeakBecomesItsBoxInFramePixels) {
  DetectorOutputs o = Grid();
  Put(o, 0, 1, 2, 0.9f, 0.5f, 0.25f, 6.0f, 4.0f);
  const std::vector<DecodedBox> boxes = DecodeClass(o, 0, SixteenPixelInput(), 32, 64);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].box.left, 14.0);
  EXPECT_DOUBLE_EQ(boxes[0].box.top, 12.0);
  EXPECT_DOUBLE_EQ(boxes[0].box.width, 12.0);
  EXPECT_DOUBLE_EQ(boxes[0].box.height, 16.0);
  EXPECT_FLOAT_EQ(static_cast<float>(boxes[0].confidence), 0.9f);
  EXPECT_TRUE(DecodeClass(o, 1, SixteenPixelInput(), 32, 64).empty());  // the other class saw nothing
}

TEST(LearnedDetectorDecodeTest, OnlyPeaksAboveTheThresholdCount) {
  DetectorOutputs o = Grid();
  Put(o, 0, 1, 1, 0.8f, 0, 0, 4, 4);
  Put(o, 0, 1, 2, 0.7f, 0, 0, 4, 4);   // beside a higher cell: no peak
  Put(o, 0, 3, 3, 0.05f, 0, 0, 4, 4);  // a peak, below min_confidence 0.1
  Put(o, 1, 0, 0, 0.5f, 0, 0, 4, 4);   // equal neighbours are both peaks (max pool equality)
  Put(o, 1, 3, 0, 0.5f, 0, 0, 4, 4);
  LearnedDetectorConfig config = SixteenPixelInput();
  const std::vector<DecodedBox> wb = DecodeClass(o, 0, config, 16, 16);
  ASSERT_EQ(wb.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(wb[0].confidence), 0.8f);
  EXPECT_EQ(DecodeClass(o, 1, config, 16, 16).size(), 2u);
  config.min_confidence = 0.01;
  EXPECT_EQ(DecodeClass(o, 0, config, 16, 16).size(), 2u);
}

// Two peaks two cells apart whose boxes overlap by IoU 1/3: the weaker goes at nms_iou 0.3 and
// stays at 0.4; max_detections 1 keeps the better.
TEST(LearnedDetectorDecodeTest, NmsDropsTheWeakerOfTwoOverlappingBoxesAndMaxDetectionsCuts) {
  DetectorOutputs o = Grid();
  Put(o, 0, 1, 1, 0.9f, 0, 0, 8, 8);   // centre (4, 4): box [0, 8] x [0, 8]
  Put(o, 0, 1, 3, 0.6f, -1, 0, 8, 8);  // centre (8, 4): box [4, 12] x [0, 8]: IoU 32 / 96 = 1/3
  LearnedDetectorConfig config = SixteenPixelInput();
  config.nms_iou = 0.3;
  ASSERT_EQ(DecodeClass(o, 0, config, 16, 16).size(), 1u);
  config.nms_iou = 0.4;
  const std::vector<DecodedBox> both = DecodeClass(o, 0, config, 16, 16);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_GT(both[0].confidence, both[1].confidence);  // by confidence
  config.max_detections = 1;
  ASSERT_EQ(DecodeClass(o, 0, config, 16, 16).size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(DecodeClass(o, 0, config, 16, 16)[0].confidence), 0.9f);
}

TEST(LearnedDetectorDecodeTest, BoxesAreClippedToTheFrame) {
  DetectorOutputs o = Grid();
  Put(o, 1, 0, 0, 0.9f, 0, 0, 10, 10);  // centre (0, 0): [-5, 5] -> [0, 5]
  const std::vector<DecodedBox> boxes = DecodeClass(o, 1, SixteenPixelInput(), 16, 16);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].box.left, 0.0);
  EXPECT_DOUBLE_EQ(boxes[0].box.width, 5.0);
}

void ExpectRefused(const LearnedDetectorConfig& config, const std::string& part) {
  try {
    const LearnedDetector detector(config);
    FAIL() << "accepted " << config.model;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(LearnedDetectorTest, RefusesAMissingFileAModelWithoutItsOutputsAndBadSettings) {
  LearnedDetectorConfig config;
  config.model = "/nonexistent/detector.onnx";
  ExpectRefused(config, "/nonexistent/detector.onnx: no such model file");
  // a re-identification model: an ONNX file OpenCV loads, with other outputs
  config.model = fs::path(TGRSIM_TEST_DATA_DIR).parent_path().parent_path() / "models" / "reid_hs.onnx";
  ExpectRefused(config, "reid_hs.onnx: the model has no output 'heatmap'");
  const fs::path not_onnx = fs::temp_directory_path() / "tgrsim_not_a_model.onnx";
  std::ofstream(not_onnx) << "not a model";
  config.model = not_onnx;
  ExpectRefused(config, "tgrsim_not_a_model.onnx: OpenCV cannot load this ONNX model");
  fs::remove(not_onnx);
  LearnedDetectorConfig bad;
  bad.input_px = 510;  // not a multiple of the stride
  EXPECT_THROW(bad.ValidateOrThrow(), InputError);
  bad = LearnedDetectorConfig{};
  bad.min_confidence = 0.0;
  EXPECT_THROW(bad.ValidateOrThrow(), InputError);
}

// The model under test: TGRSIM_DETECTOR_TEST_MODEL and _FIXTURES (the smoke test's fresh model), or
// the shipped one with tests/data/detector; skipped when neither exists.
struct ModelUnderTest {
  fs::path model;
  fs::path fixtures;
};

std::optional<ModelUnderTest> FindModel() {
  const char* model = std::getenv("TGRSIM_DETECTOR_TEST_MODEL");
  const char* fixtures = std::getenv("TGRSIM_DETECTOR_TEST_FIXTURES");
  if (model != nullptr && fixtures != nullptr) return ModelUnderTest{model, fixtures};
  const ModelUnderTest shipped{LearnedDetectorConfig{}.model, fs::path(TGRSIM_TEST_DATA_DIR) / "detector"};
  if (fs::is_regular_file(shipped.model) && fs::is_directory(shipped.fixtures)) return shipped;
  return std::nullopt;
}

// The largest difference of ours and theirs over rows [first, last), absolute, or relative to
// max(1, |theirs|) (box sizes are in pixels: float32 rounds them at their own scale).
double LargestDifference(const cv::Mat& ours, const dataset::NpyMatrix& theirs, int first, int last, bool relative) {
  EXPECT_EQ(ours.rows, theirs.rows);
  EXPECT_EQ(ours.cols, theirs.cols);
  double worst = 0.0;
  for (int r = first; r < std::min<int>(last, static_cast<int>(theirs.rows)); ++r) {
    for (int c = 0; c < std::min<int>(ours.cols, static_cast<int>(theirs.cols)); ++c) {
      const double difference = std::abs(static_cast<double>(ours.at<float>(r, c)) - theirs.At(r, c));
      worst = std::max(worst, relative ? difference / std::max(1.0, std::abs(theirs.At(r, c))) : difference);
    }
  }
  return worst;
}

// OpenCV DNN gives PyTorch's outputs on the fixture frames (the exact network inputs): heatmaps and
// offsets within 1e-4, box sizes (pixels) within 1e-4 relative; a wrong config's shapes refused.
TEST(LearnedDetectorModelTest, OpenCvGivesPyTorchsOutputsOnTheFixtureFrames) {
  const std::optional<ModelUnderTest> under_test = FindModel();
  if (!under_test) GTEST_SKIP() << "no detector model (models/detector.onnx) and no TGRSIM_DETECTOR_TEST_MODEL";
  LearnedDetectorConfig config;
  config.model = under_test->model;
  const LearnedDetector detector(config);
  int frames = 0;
  for (int k = 0; k < 3; ++k) {
    const fs::path png = under_test->fixtures / ("frame_" + std::to_string(k) + ".png");
    if (!fs::is_regular_file(png)) break;
    const cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
    ASSERT_EQ(bgr.cols, config.input_px);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const DetectorOutputs outputs = detector.ForwardRgb(rgb);
    const dataset::NpyMatrix heatmap = dataset::ReadNpyFile(under_test->fixtures / ("heatmap_" + std::to_string(k) + ".npy"));
    const dataset::NpyMatrix boxes = dataset::ReadNpyFile(under_test->fixtures / ("boxes_" + std::to_string(k) + ".npy"));
    EXPECT_LE(LargestDifference(outputs.heatmap, heatmap, 0, 2, false), 1e-4) << png;
    for (int c = 0; c < 2; ++c) {
      EXPECT_LE(LargestDifference(outputs.boxes, boxes, 4 * c, 4 * c + 2, false), 1e-4) << png << " offsets of class " << c;
      EXPECT_LE(LargestDifference(outputs.boxes, boxes, 4 * c + 2, 4 * c + 4, true), 1e-4) << png << " sizes of class " << c;
    }
    // a BGR frame through Forward (the path Detect takes) is the same input
    const DetectorOutputs via_bgr = detector.Forward(bgr);
    EXPECT_EQ(cv::norm(via_bgr.heatmap, outputs.heatmap, cv::NORM_INF), 0.0);
    ++frames;
  }
  EXPECT_GE(frames, 1);  // the smoke test's fresh fixtures hold 3 frames, the shipped ones 1
  config.stride = 8;     // the model's outputs are 1/4 of the input
  ExpectRefused(config, "output 'heatmap' is 1 x 2 x 128 x 128, expected 1 x 2 x 64 x 64");
}

}  // namespace
}  // namespace tgrsim::tracker
