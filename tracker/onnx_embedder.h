#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include "tracker/appearance.h"

namespace tgrsim::tracker {

// A user's re-identification network in ONNX, run by OpenCV's DNN module.
struct OnnxEmbedderConfig {
  std::filesystem::path model;  // the .onnx file
  int input_width_px{128};      // the crop is resized to this (the paper: 256 x 128, H x W)
  int input_height_px{256};
  int output_dim{512};                                  // values per crop the model must give (the paper's ResNet-18: 512)
  std::array<double, 3> mean_rgb{0.485, 0.456, 0.406};  // ImageNet normalisation of RGB in [0, 1]
  std::array<double, 3> std_rgb{0.229, 0.224, 0.225};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// The re-identification models shipped in the project's models/ folder (made by reid/train.py on
// `tgrsim reid-data` crops; model card in models/reid_card.json): whole-body crops 64 x 128 and
// head-shoulder crops 64 x 64 (W x H), 128 values each, ImageNet normalisation.
OnnxEmbedderConfig ShippedWholeBodyModel();
OnnxEmbedderConfig ShippedHeadShoulderModel();

// Embeds crops with an ONNX model: BGR crop -> RGB, resized to the input size (bilinear), scaled to
// [0, 1], (x - mean) / std per channel; the output flattened to output_dim values per crop. A model
// with a dynamic batch embeds all crops of a call in one forward; one with a fixed batch of 1 (found
// out at load time) gets one forward per crop. Not thread-safe (one cv::dnn::Net).
class OnnxEmbedder : public Embedder {
 public:
  // Loads the model and runs it once on a blank crop; throws InputError naming the model file when
  // it cannot be read or its output size is not output_dim.
  explicit OnnxEmbedder(const OnnxEmbedderConfig& config);
  ~OnnxEmbedder() override;

  int Dimension() const override { return config_.output_dim; }
  std::vector<Eigen::VectorXf> EmbedBatch(const std::vector<cv::Mat>& bgr_crops) const override;
  // Whether the model takes several crops in one forward.
  bool Batched() const;

 private:
  struct Network;
  // One forward of the given (non-empty) crops; their features are written to out[index[k]].
  void Forward(const std::vector<const cv::Mat*>& crops, const std::vector<size_t>& index,
               std::vector<Eigen::VectorXf>& out) const;

  OnnxEmbedderConfig config_;
  std::unique_ptr<Network> network_;
};

}  // namespace tgrsim::tracker
