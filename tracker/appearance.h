#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/name_table.h"
#include "tracker/detection.h"
#include "tracker/frame_detections.h"

namespace tgrsim::tracker {

// Turns image crops (BGR, any size) into appearance features.
class Embedder {
 public:
  virtual ~Embedder() = default;
  virtual int Dimension() const = 0;
  // One feature per crop (an empty crop gives a zero vector), in the order of the crops.
  virtual std::vector<Eigen::VectorXf> EmbedBatch(const std::vector<cv::Mat>& bgr_crops) const = 0;
  Eigen::VectorXf Embed(const cv::Mat& bgr_crop) const { return EmbedBatch({bgr_crop}).front(); }
};

// A hand-crafted descriptor that needs no model file: the crop resized to 256 x 128 (H x W, the
// paper's input), then per horizontal stripe (8) a hue histogram weighted by saturation (12 bins),
// saturation (4) and value (8) histograms and a gradient-orientation histogram weighted by
// magnitude (8 bins), columns weighted by a Gaussian across the width (the person is in the middle);
// each block normalised, then the whole vector. Hair, skin and clothes land in different stripes, so
// it tells look-alike heads apart in head-shoulder crops. A batch is spread over OpenCV's threads.
class BuiltinEmbedder : public Embedder {
 public:
  int Dimension() const override;
  std::vector<Eigen::VectorXf> EmbedBatch(const std::vector<cv::Mat>& bgr_crops) const override;
};

// Which parts make the tracker's feature (the paper's ablation).
enum class FeatureParts { kWholeBody, kHeadShoulder, kBoth };

// "wb", "hs", "both".
const NameTable<FeatureParts>& NamesOf(FeatureParts);

// Which boxes the tracker follows and reports: whole bodies (TGRMPT's, the default) or
// head-shoulders (the paper's hs-only row; its tracks are scored against gt_hs.txt).
enum class TrackedBoxes { kWholeBody, kHeadShoulder };

// "wb", "hs".
const NameTable<TrackedBoxes>& NamesOf(TrackedBoxes);

// Fills frame->wb_feature and frame->hs_feature with the embeddings of every box's crop from the
// frame image, for the parts the tracker uses (the other part's features are zero vectors, so that
// exported files keep one dimension).
void EmbedCrops(const cv::Mat& bgr, const Embedder& embedder, FeatureParts parts, FrameDetections* frame);
// The same with one embedder per part (they must give as many values).
void EmbedCrops(const cv::Mat& bgr, const Embedder& wb_embedder, const Embedder& hs_embedder, FeatureParts parts,
                FrameDetections* frame);

// TGRMPT's detections for one frame from boxes that carry features: whole-body / head-shoulder
// pairing (PairWholeBodyHeadShoulder), features fused as [f_wb, f_hs], [f_wb, 0] for a wb box with
// no hs partner; with parts kWholeBody only f_wb, with kHeadShoulder only f_hs (0 without a
// partner). normalise_parts L2-normalises each part first (the authors' deploy code). One
// detection per box of the `tracked` class (its box and confidence; the other class only lends its
// partner's feature). Throws std::invalid_argument when a feature is missing or the dimensions differ.
std::vector<Detection> FuseDetections(const FrameDetections& frame, FeatureParts parts, bool normalise_parts,
                                      TrackedBoxes tracked = TrackedBoxes::kWholeBody);

// The frame without the whole-body boxes (and their features) below min_confidence: the authors'
// pipeline drops them before pairing (deep_sort_app's create_detections filters each file by its
// own threshold, wb 0.8, hs 0), so that a weak wb box cannot take a head-shoulder box from a
// confident one. When the tracker follows head-shoulders, their boxes below min_confidence go too
// (the tracked class is held to the tracker's threshold).
FrameDetections KeepConfidentBoxes(const FrameDetections& frame, double min_confidence,
                                   TrackedBoxes tracked = TrackedBoxes::kWholeBody);

// EmbedCrops then FuseDetections.
std::vector<Detection> MakeDetections(FrameDetections frame, const cv::Mat& bgr, const Embedder& embedder, FeatureParts parts,
                                      bool normalise_parts);

// The crop of a box from an image (clipped to it; empty when nothing is left).
cv::Mat Crop(const cv::Mat& image, const Tlwh& box);

}  // namespace tgrsim::tracker
