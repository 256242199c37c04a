#include "tracker/onnx_embedder.h"

#include <cmath>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "tracker/onnx_model.h"

namespace tgrsim::tracker {

struct OnnxEmbedder::Network {
  cv::dnn::Net net;
  bool batched{false};           // the model takes a dynamic batch
  std::vector<cv::Mat> resized;  // reused: fresh large buffers are slow on these machines
  cv::Mat blob;
};

void OnnxEmbedderConfig::ValidateOrThrow() const {
  if (model.empty()) throw FieldError(model, "embedder.model must name an .onnx file");
  if (input_width_px < 8 || input_width_px > 2048 || input_height_px < 8 || input_height_px > 2048) {
    throw FieldError(input_width_px, "embedder.input_width_px and input_height_px must lie in 8..2048, got " +
                                         std::to_string(input_width_px) + " x " + std::to_string(input_height_px));
  }
  if (output_dim < 1 || output_dim > 65536) {
    throw FieldError(output_dim, "embedder.output_dim must lie in 1..65536, got " + std::to_string(output_dim));
  }
  for (int c = 0; c < 3; ++c) {
    if (!(std_rgb[static_cast<size_t>(c)] > 0.0) || !std::isfinite(std_rgb[static_cast<size_t>(c)])) {
      throw FieldError(std_rgb, "embedder.std_rgb values must be > 0, got " + ShortestText(std_rgb[static_cast<size_t>(c)]));
    }
    if (!std::isfinite(mean_rgb[static_cast<size_t>(c)])) throw FieldError(mean_rgb, "embedder.mean_rgb values must be finite");
  }
}

OnnxEmbedderConfig ShippedWholeBodyModel() {
  OnnxEmbedderConfig c;
  c.model = std::filesystem::path(TGRSIM_MODELS_DIR) / "reid_wb.onnx";
  c.input_width_px = 64;
  c.input_height_px = 128;
  c.output_dim = 128;
  return c;
}

OnnxEmbedderConfig ShippedHeadShoulderModel() {
  OnnxEmbedderConfig c = ShippedWholeBodyModel();
  c.model = std::filesystem::path(TGRSIM_MODELS_DIR) / "reid_hs.onnx";
  c.input_height_px = 64;
  return c;
}

OnnxEmbedder::OnnxEmbedder(const OnnxEmbedderConfig& config) : config_(config), network_(std::make_unique<Network>()) {
  config_.ValidateOrThrow();
  const std::string path = config_.model.string();
  network_->net = ReadOnnxModel(config_.model);
  // one probe crop: the output size must be what the config says
  const cv::Mat probe(config_.input_height_px, config_.input_width_px, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat output;
  try {
    cv::Mat blob = cv::dnn::blobFromImage(probe, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false, CV_32F);
    network_->net.setInput(blob);
    output = network_->net.forward();
  } catch (const cv::Exception& error) {
    throw InputError(path + ": the model does not run on a 1 x 3 x " + std::to_string(config_.input_height_px) + " x " +
                     std::to_string(config_.input_width_px) +
                     " input (embedder.input_width_px / input_height_px?): " + std::string(TrimSpaces(error.err)));
  }
  if (output.total() != static_cast<size_t>(config_.output_dim)) {
    throw InputError(path + ": the model gives " + std::to_string(output.total()) + " values per crop, embedder.output_dim is " +
                     std::to_string(config_.output_dim));
  }
  // a batch of two: a model with a fixed batch of 1 fails or gives one crop's values
  try {
    const std::vector<cv::Mat> two = {probe, probe};
    network_->net.setInput(cv::dnn::blobFromImages(two, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false, CV_32F));
    network_->batched = network_->net.forward().total() == 2 * static_cast<size_t>(config_.output_dim);
  } catch (const cv::Exception&) {
    network_->batched = false;
  }
}

OnnxEmbedder::~OnnxEmbedder() = default;

bool OnnxEmbedder::Batched() const { return network_->batched; }

void OnnxEmbedder::Forward(const std::vector<const cv::Mat*>& crops, const std::vector<size_t>& index,
                           std::vector<Eigen::VectorXf>& out) const {
  Network& n = *network_;
  const cv::Size size(config_.input_width_px, config_.input_height_px);
  n.resized.resize(crops.size());
  for (size_t k = 0; k < crops.size(); ++k) cv::resize(*crops[k], n.resized[k], size, 0, 0, cv::INTER_LINEAR);
  // (x / 255 - mean) / std: blobFromImages subtracts the mean (0-255 units, RGB after the swap) and
  // scales; the division by std is done per channel plane afterwards
  const cv::Scalar mean(config_.mean_rgb[0] * 255.0, config_.mean_rgb[1] * 255.0, config_.mean_rgb[2] * 255.0);
  cv::dnn::blobFromImages(n.resized, n.blob, 1.0 / 255.0, cv::Size(), mean, true, false, CV_32F);
  const int plane = config_.input_width_px * config_.input_height_px;
  for (size_t k = 0; k < crops.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      float* p = n.blob.ptr<float>() + (static_cast<ptrdiff_t>(k) * 3 + c) * plane;
      const auto inverse = static_cast<float>(1.0 / config_.std_rgb[static_cast<size_t>(c)]);
      for (int i = 0; i < plane; ++i) p[i] *= inverse;
    }
  }
  n.net.setInput(n.blob);
  const cv::Mat output = n.net.forward();
  const cv::Mat flat = output.reshape(1, static_cast<int>(crops.size()));
  for (size_t k = 0; k < crops.size(); ++k) {
    Eigen::VectorXf feature(config_.output_dim);
    for (int i = 0; i < config_.output_dim; ++i) feature[i] = flat.at<float>(static_cast<int>(k), i);
    out[index[k]] = std::move(feature);
  }
}

std::vector<Eigen::VectorXf> OnnxEmbedder::EmbedBatch(const std::vector<cv::Mat>& bgr_crops) const {
  std::vector<Eigen::VectorXf> out(bgr_crops.size(), Eigen::VectorXf::Zero(config_.output_dim));
  std::vector<const cv::Mat*> crops;
  std::vector<size_t> index;
  for (size_t k = 0; k < bgr_crops.size(); ++k) {
    if (bgr_crops[k].empty()) continue;
    crops.push_back(&bgr_crops[k]);
    index.push_back(k);
  }
  if (crops.empty()) return out;
  if (network_->batched) {
    Forward(crops, index, out);
  } else {
    for (size_t k = 0; k < crops.size(); ++k) Forward({crops[k]}, {index[k]}, out);
  }
  return out;
}

}  // namespace tgrsim::tracker
