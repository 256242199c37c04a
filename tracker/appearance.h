#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "tracker/detection.h"
#include "tracker/simulated_detector.h"

namespace tgrsim::tracker {

// Turns an image crop (BGR, any size) into an appearance feature.
class Embedder {
 public:
  virtual ~Embedder() = default;
  virtual int Dimension() const = 0;
  virtual Eigen::VectorXf Embed(const cv::Mat& bgr_crop) const = 0;
};

// A hand-crafted descriptor that needs no model file: the crop resized to 256 x 128 (H x W, the
// paper's input), then per horizontal stripe (8) a hue histogram weighted by saturation (12 bins),
// saturation (4) and value (8) histograms and a gradient-orientation histogram weighted by
// magnitude (8 bins), columns weighted by a Gaussian across the width (the person is in the middle);
// each block normalised, then the whole vector. Hair, skin and clothes land in different stripes, so it tells
// look-alike heads apart in head-shoulder crops.
class BuiltinEmbedder : public Embedder {
 public:
  int Dimension() const override;
  Eigen::VectorXf Embed(const cv::Mat& bgr_crop) const override;
};

// Which parts make the tracker's feature (the paper's ablation).
enum class FeatureParts { kWholeBody, kHeadShoulder, kBoth };

// TGRMPT's detections for one frame: whole-body / head-shoulder pairing (PairWholeBodyHeadShoulder),
// crops of both boxes from the frame, features fused as [f_wb, f_hs], [f_wb, 0] for a wb box with no
// hs partner; with parts kWholeBody only f_wb, with kHeadShoulder only f_hs (0 without a partner).
// normalise_parts L2-normalises each part first (the authors' deploy code).
std::vector<Detection> MakeDetections(const FrameDetections& frame, const cv::Mat& bgr, const Embedder& embedder,
                                      FeatureParts parts, bool normalise_parts);

// The crop of a box from an image (clipped to it; empty when nothing is left).
cv::Mat Crop(const cv::Mat& image, const Tlwh& box);

}  // namespace tgrsim::tracker
