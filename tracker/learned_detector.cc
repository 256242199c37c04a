#include "tracker/learned_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "tracker/detection.h"
#include "tracker/onnx_model.h"

namespace tgrsim::tracker {

namespace {

constexpr int kClasses = 2;
constexpr int kBoxChannels = 4;  // per class: offset x, offset y, width, height

// "1 x 2 x 128 x 128"
std::string ShapeText(const cv::Mat& m) {
  std::string text;
  for (int d = 0; d < m.dims; ++d) text += (d > 0 ? " x " : "") + std::to_string(m.size[d]);
  return text;
}

}  // namespace

LearnedDetectorConfig::LearnedDetectorConfig() : model(std::filesystem::path(TGRSIM_MODELS_DIR) / "detector.onnx") {}

void LearnedDetectorConfig::ValidateOrThrow() const {
  if (model.empty()) throw InputError("detector.learned.model must name an ONNX file");
  if (stride < 1 || stride > 64)
    throw FieldError(stride, "detector.learned.stride must lie in 1..64, got " + std::to_string(stride));
  if (input_px < 32 || input_px > 4096 || input_px % stride != 0) {
    throw FieldError(input_px, "detector.learned.input_px must lie in 32..4096 and be a multiple of the stride (" +
                                   std::to_string(stride) + "), got " + std::to_string(input_px));
  }
  if (!(min_confidence > 0.0 && min_confidence < 1.0)) {
    throw FieldError(min_confidence, "detector.learned.min_confidence must lie in (0, 1), got " + ShortestText(min_confidence));
  }
  if (!(nms_iou > 0.0 && nms_iou <= 1.0)) {
    throw FieldError(nms_iou, "detector.learned.nms_iou must lie in (0, 1], got " + ShortestText(nms_iou));
  }
  if (max_detections < 1 || max_detections > 10000) {
    throw FieldError(max_detections,
                     "detector.learned.max_detections must lie in 1..10000, got " + std::to_string(max_detections));
  }
}

void LearnedDetectorConfig::Visit(FieldVisitor& v) {
  v.Section("learned", [&] {
    std::string path = model.string();
    v.Value("model", path);
    model = path;
    v.Value("input_px", input_px);
    v.Value("stride", stride);
    v.Value("min_confidence", min_confidence);
    v.Value("nms_iou", nms_iou);
    v.Value("max_detections", max_detections);
  });
}

std::vector<DecodedBox> DecodeClass(const DetectorOutputs& outputs, int class_index, const LearnedDetectorConfig& config,
                                    int frame_width, int frame_height) {
  const int rows = outputs.rows;
  const int cols = outputs.cols;
  const float* heat = outputs.heatmap.ptr<float>(class_index);
  const float* offset_x = outputs.boxes.ptr<float>(kBoxChannels * class_index + 0);
  const float* offset_y = outputs.boxes.ptr<float>(kBoxChannels * class_index + 1);
  const float* width = outputs.boxes.ptr<float>(kBoxChannels * class_index + 2);
  const float* height = outputs.boxes.ptr<float>(kBoxChannels * class_index + 3);
  const double scale_x = static_cast<double>(frame_width) / config.input_px;
  const double scale_y = static_cast<double>(frame_height) / config.input_px;
  const float threshold = static_cast<float>(config.min_confidence);

  std::vector<DecodedBox> candidates;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const float v = heat[r * cols + c];
      if (v < threshold) continue;
      bool peak = true;  // 3 x 3 max pool: the cell equals the maximum of its neighbourhood
      for (int dr = -1; dr <= 1 && peak; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr;
          const int cc = c + dc;
          if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) continue;
          if (heat[rr * cols + cc] > v) {
            peak = false;
            break;
          }
        }
      }
      if (!peak) continue;
      const int k = r * cols + c;
      const double cx = (c + offset_x[k]) * config.stride * scale_x;
      const double cy = (r + offset_y[k]) * config.stride * scale_y;
      const double w = std::max(0.0f, width[k]) * scale_x;
      const double h = std::max(0.0f, height[k]) * scale_y;
      const double left = std::clamp(cx - 0.5 * w, 0.0, static_cast<double>(frame_width));
      const double top = std::clamp(cy - 0.5 * h, 0.0, static_cast<double>(frame_height));
      const double right = std::clamp(cx + 0.5 * w, 0.0, static_cast<double>(frame_width));
      const double bottom = std::clamp(cy + 0.5 * h, 0.0, static_cast<double>(frame_height));
      if (!(right > left && bottom > top)) continue;
      candidates.push_back({{left, top, right - left, bottom - top}, v});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const DecodedBox& a, const DecodedBox& b) { return a.confidence > b.confidence; });
  std::vector<DecodedBox> kept;
  for (const DecodedBox& candidate : candidates) {
    bool suppressed = false;
    for (const DecodedBox& better : kept) {
      if (Iou(candidate.box, better.box) > config.nms_iou) {
        suppressed = true;
        break;
      }
    }
    if (suppressed) continue;
    kept.push_back(candidate);
    if (static_cast<int>(kept.size()) >= config.max_detections) break;
  }
  return kept;
}

struct LearnedDetector::Network {
  cv::dnn::Net net;
  std::vector<std::string> output_names{"heatmap", "boxes"};
};

std::unique_ptr<DetectionSource> MakeDetectionSource(const LearnedDetectorConfig& config, const SequenceContext&) {
  return std::make_unique<LearnedDetector>(config);
}

LearnedDetector::LearnedDetector(const LearnedDetectorConfig& config) : config_(config), network_(std::make_unique<Network>()) {
  config_.ValidateOrThrow();
  const std::string path = config_.model.string();
  network_->net = ReadOnnxModel(config_.model, "detector.learned.model");
  const std::vector<std::string> names = network_->net.getUnconnectedOutLayersNames();
  for (const std::string& wanted : network_->output_names) {
    if (std::find(names.begin(), names.end(), wanted) == names.end()) {
      throw InputError(path + ": the model has no output '" + wanted + "' (a detector model gives 'heatmap' and 'boxes')");
    }
  }
  // one grey frame: the outputs' shapes must be what the config says
  const cv::Mat probe(config_.input_px, config_.input_px, CV_8UC3, cv::Scalar(128, 128, 128));
  std::vector<cv::Mat> outputs;
  try {
    network_->net.setInput(cv::dnn::blobFromImage(probe, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false, CV_32F));
    network_->net.forward(outputs, network_->output_names);
  } catch (const cv::Exception& error) {
    throw InputError(path + ": the model does not run on a 1 x 3 x " + std::to_string(config_.input_px) + " x " +
                     std::to_string(config_.input_px) +
                     " input (detector.learned.input_px?): " + std::string(TrimSpaces(error.err)));
  }
  const int cells = config_.input_px / config_.stride;
  const int channels[2] = {kClasses, kClasses * kBoxChannels};
  for (int k = 0; k < 2; ++k) {
    const cv::Mat& m = outputs[static_cast<size_t>(k)];
    if (m.dims != 4 || m.size[0] != 1 || m.size[1] != channels[k] || m.size[2] != cells || m.size[3] != cells) {
      throw InputError(path + ": output '" + network_->output_names[static_cast<size_t>(k)] + "' is " + ShapeText(m) +
                       ", expected 1 x " + std::to_string(channels[k]) + " x " + std::to_string(cells) + " x " +
                       std::to_string(cells) + " (detector.learned.input_px " + std::to_string(config_.input_px) + " / stride " +
                       std::to_string(config_.stride) + ")");
    }
  }
}

LearnedDetector::~LearnedDetector() = default;

DetectorOutputs LearnedDetector::Run(const cv::Mat& blob) const {
  std::vector<cv::Mat> outputs;
  network_->net.setInput(blob);
  network_->net.forward(outputs, network_->output_names);
  DetectorOutputs out;
  out.rows = outputs[0].size[2];
  out.cols = outputs[0].size[3];
  // [1, C, H, W] -> C x (H * W), copied: the net reuses its output blobs on the next forward
  out.heatmap = outputs[0].reshape(1, {outputs[0].size[1], out.rows * out.cols}).clone();
  out.boxes = outputs[1].reshape(1, {outputs[1].size[1], out.rows * out.cols}).clone();
  return out;
}

DetectorOutputs LearnedDetector::ForwardRgb(const cv::Mat& rgb_input) const {
  return Run(cv::dnn::blobFromImage(rgb_input, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F));
}

DetectorOutputs LearnedDetector::Forward(const cv::Mat& bgr) const {
  cv::Mat input = bgr;
  if (bgr.cols != config_.input_px || bgr.rows != config_.input_px) {
    cv::resize(bgr, input, cv::Size(config_.input_px, config_.input_px), 0, 0, cv::INTER_LINEAR);
  }
  return Run(cv::dnn::blobFromImage(input, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false, CV_32F));
}

FrameDetections LearnedDetector::Detect(const cv::Mat& bgr) const {
  const DetectorOutputs outputs = Forward(bgr);
  FrameDetections out;
  for (const DecodedBox& d : DecodeClass(outputs, 0, config_, bgr.cols, bgr.rows)) {
    out.wb.push_back(d.box);
    out.wb_confidence.push_back(d.confidence);
  }
  for (const DecodedBox& d : DecodeClass(outputs, 1, config_, bgr.cols, bgr.rows)) {
    out.hs.push_back(d.box);
    out.hs_confidence.push_back(d.confidence);
  }
  return out;
}

}  // namespace tgrsim::tracker
