#include "tracker/onnx_embedder.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

using ::testing::HasSubstr;

// tests/data/onnx/tiny_reid.onnx (built by make_tiny_reid.py): global average pool of the
// normalised RGB input, then a 3 x 8 matrix W[c][j] = (c + 1) * (j - 3.5) / 10 + 0.01 * c * j.
OnnxEmbedderConfig TinyModel() {
  OnnxEmbedderConfig config;
  config.model = std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "onnx" / "tiny_reid.onnx";
  config.output_dim = 8;
  return config;
}

// The model's output by hand, for a crop with these mean RGB values (0..255).
Eigen::VectorXf Expected(const OnnxEmbedderConfig& config, const double mean_rgb[3]) {
  Eigen::VectorXf out = Eigen::VectorXf::Zero(8);
  for (int c = 0; c < 3; ++c) {
    const double normalised =
        (mean_rgb[c] / 255.0 - config.mean_rgb[static_cast<size_t>(c)]) / config.std_rgb[static_cast<size_t>(c)];
    for (int j = 0; j < 8; ++j) out[j] += static_cast<float>(normalised * ((c + 1) * (j - 3.5) / 10 + 0.01 * c * j));
  }
  return out;
}

TEST(OnnxEmbedderTest, NormalisesRgbLikeTorchvisionAndRunsTheModel) {
  const OnnxEmbedder embedder(TinyModel());
  EXPECT_EQ(embedder.Dimension(), 8);
  // uniform BGR (10, 100, 200) = RGB (200, 100, 10), any size (resized to 256 x 128)
  const cv::Mat uniform(90, 40, CV_8UC3, cv::Scalar(10, 100, 200));
  const double rgb[3] = {200, 100, 10};
  const Eigen::VectorXf expected = Expected(TinyModel(), rgb);
  const Eigen::VectorXf got = embedder.Embed(uniform);
  for (int j = 0; j < 8; ++j) EXPECT_NEAR(got[j], expected[j], 2e-3f) << j;  // float sums over 32768 pixels
  // top half red, bottom half blue at the input size: the pool averages the two
  cv::Mat halves(256, 128, CV_8UC3, cv::Scalar(0, 0, 255));
  halves(cv::Rect(0, 128, 128, 128)).setTo(cv::Scalar(255, 0, 0));
  const double mixed[3] = {127.5, 0, 127.5};
  const Eigen::VectorXf expected_mixed = Expected(TinyModel(), mixed);
  const std::vector<Eigen::VectorXf> batch = embedder.EmbedBatch({halves, cv::Mat(), uniform});
  ASSERT_EQ(batch.size(), 3u);
  for (int j = 0; j < 8; ++j) EXPECT_NEAR(batch[0][j], expected_mixed[j], 2e-3f) << j;  // float sums over 32768 pixels
  EXPECT_EQ(batch[1].norm(), 0.0f);                                                     // an empty crop
  EXPECT_EQ(batch[2], got);
}

TEST(OnnxEmbedderTest, AModelThatDoesNotFitTheConfigIsRejectedByName) {
  auto message = [](const OnnxEmbedderConfig& config) {
    try {
      OnnxEmbedder embedder(config);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  OnnxEmbedderConfig wrong_dim = TinyModel();
  wrong_dim.output_dim = 512;
  EXPECT_THAT(message(wrong_dim), HasSubstr("tiny_reid.onnx: the model gives 8 values per crop, embedder.output_dim is 512"));
  OnnxEmbedderConfig missing = TinyModel();
  missing.model = "no/such/model.onnx";
  EXPECT_EQ(message(missing), "no/such/model.onnx: no such model file");
  OnnxEmbedderConfig not_onnx = TinyModel();
  not_onnx.model = std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "onnx" / "make_tiny_reid.py";
  EXPECT_THAT(message(not_onnx), HasSubstr("make_tiny_reid.py: OpenCV cannot load this ONNX model"));
}

// The shipped models (models/reid_*.onnx) in OpenCV DNN against PyTorch: reid/train.py
// --fixtures tests/data/reid wrote crops (PNG, the very pixels the network saw) and PyTorch's
// embeddings of them when it trained the models.
TEST(ShippedModelsTest, OpenCvGivesPyTorchsEmbeddingsAndBatchesEqualSingleCrops) {
  // tests/reid/train_smoke_test.sh points these at a freshly trained model
  const char* models_override = std::getenv("TGRSIM_REID_TEST_MODELS");
  const char* fixtures_override = std::getenv("TGRSIM_REID_TEST_FIXTURES");
  const std::filesystem::path fixtures = fixtures_override != nullptr ? std::filesystem::path(fixtures_override)
                                                                      : std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "reid";
  for (auto [part, config] : {std::pair{"wb", ShippedWholeBodyModel()}, std::pair{"hs", ShippedHeadShoulderModel()}}) {
    SCOPED_TRACE(part);
    if (models_override != nullptr) config.model = std::filesystem::path(models_override) / config.model.filename();
    const OnnxEmbedder embedder(config);
    EXPECT_TRUE(embedder.Batched());
    std::ifstream lines(fixtures / (std::string(part) + "_embeddings.txt"));
    std::vector<cv::Mat> crops;
    std::vector<Eigen::VectorXf> expected;
    for (std::string line; std::getline(lines, line);) {
      std::istringstream fields(line);
      std::string name;
      fields >> name;
      crops.push_back(cv::imread((fixtures / name).string()));
      ASSERT_FALSE(crops.back().empty()) << name;
      ASSERT_EQ(crops.back().cols, config.input_width_px);
      ASSERT_EQ(crops.back().rows, config.input_height_px);
      Eigen::VectorXf f(config.output_dim);
      for (int k = 0; k < config.output_dim; ++k) fields >> f[k];
      ASSERT_TRUE(fields) << name;
      expected.push_back(f);
    }
    ASSERT_GE(crops.size(), 4u);
    const std::vector<Eigen::VectorXf> batch = embedder.EmbedBatch(crops);
    for (size_t i = 0; i < crops.size(); ++i) {
      EXPECT_LT((batch[i] - expected[i]).cwiseAbs().maxCoeff(), 1e-4f) << "crop " << i;
      EXPECT_LT((embedder.Embed(crops[i]) - batch[i]).cwiseAbs().maxCoeff(), 1e-5f) << "crop " << i;
    }
  }
}

}  // namespace
}  // namespace tgrsim::tracker
