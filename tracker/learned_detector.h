#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/detection_source.h"
#include "tracker/frame_detections.h"

namespace tgrsim::tracker {

// A learned two-class detector (whole body, head-shoulder) in ONNX, run by OpenCV's DNN module:
// the CenterNet-style network detector/train.py trains on `tgrsim det-data` frames (model card
// models/detector_card.json). The model's contract: input `image` [N, 3, S, S], RGB / 255; outputs
// `heatmap` [N, 2, S / stride, S / stride] (sigmoid applied; class 0 wb, 1 hs) and `boxes`
// [N, 8, S / stride, S / stride] (per class c: centre offset x, y in cells at 4c, 4c + 1; width and
// height in input pixels at 4c + 2, 4c + 3).
struct LearnedDetectorConfig {
  std::filesystem::path model;  // default: the shipped models/detector.onnx
  int input_px{512};            // the frame is resized to S x S (bilinear)
  int stride{4};                // input pixels per output cell
  double min_confidence{0.1};   // peaks below are dropped (trackers apply their own thresholds above it)
  double nms_iou{0.6};          // per class, boxes overlapping a better one by more are dropped
  int max_detections{100};      // per class and frame, by confidence

  static constexpr bool kNeedsImage = true;

  LearnedDetectorConfig();
  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `detector` (subsection `learned`).
  void Visit(FieldVisitor& v);
};

// One class's decoded boxes of one frame, before NMS; in frame pixels.
struct DecodedBox {
  Tlwh box;
  double confidence{0.0};
};

// The network's raw outputs of one frame, each [channels][rows * cols] row-major.
struct DetectorOutputs {
  cv::Mat heatmap;  // 2 x (rows * cols), float
  cv::Mat boxes;    // 8 x (rows * cols), float
  int rows{0};
  int cols{0};
};

// Peaks of one class's heatmap (a cell at least as high as its 8 neighbours, CenterNet's 3 x 3 max
// pool, and >= min_confidence) turned into boxes in a frame of frame_width x frame_height pixels
// (boxes clipped to it), then greedy NMS at nms_iou and the max_detections best. Sorted by
// confidence (ties by cell order).
std::vector<DecodedBox> DecodeClass(const DetectorOutputs& outputs, int class_index, const LearnedDetectorConfig& config,
                                    int frame_width, int frame_height);

class LearnedDetector final : public DetectionSource {
 public:
  // Loads the model and runs it once on a grey frame; throws InputError naming the model file when it
  // cannot be read, lacks an output, or its outputs' shapes do not match the config.
  explicit LearnedDetector(const LearnedDetectorConfig& config);
  ~LearnedDetector() override;

  // The network's outputs for one BGR frame (any size; resized to input_px).
  DetectorOutputs Forward(const cv::Mat& bgr) const;
  // The raw outputs for an input that is already S x S RGB (the parity test's fixture frames).
  DetectorOutputs ForwardRgb(const cv::Mat& rgb_input) const;
  // Whole-body and head-shoulder boxes of one frame with their confidences.
  FrameDetections Detect(const cv::Mat& bgr) const;
  FrameDetections Detect(const DetectionInput& input) override { return Detect(input.bgr); }

 private:
  struct Network;
  DetectorOutputs Run(const cv::Mat& blob) const;

  LearnedDetectorConfig config_;
  std::unique_ptr<Network> network_;
};

// Builds the learned detector (the registry's factory).
std::unique_ptr<DetectionSource> MakeDetectionSource(const LearnedDetectorConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
