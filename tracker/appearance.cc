#include "tracker/appearance.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tracker/pairing.h"

namespace tgrsim::tracker {

const NameTable<FeatureParts>& NamesOf(FeatureParts) {
  static const NameTable<FeatureParts> kNames = {
      {FeatureParts::kWholeBody, "wb"}, {FeatureParts::kHeadShoulder, "hs"}, {FeatureParts::kBoth, "both"}};
  return kNames;
}

const NameTable<TrackedBoxes>& NamesOf(TrackedBoxes) {
  static const NameTable<TrackedBoxes> kNames = {{TrackedBoxes::kWholeBody, "wb"}, {TrackedBoxes::kHeadShoulder, "hs"}};
  return kNames;
}

namespace {

constexpr int kStripes = 8;
constexpr int kHueBins = 12;
constexpr int kSatBins = 4;
constexpr int kValBins = 8;
constexpr int kGradBins = 8;
constexpr int kPerStripe = kHueBins + kSatBins + kValBins + kGradBins;

Eigen::VectorXf EmbedOne(const cv::Mat& bgr_crop) {
  Eigen::VectorXf feature = Eigen::VectorXf::Zero(kStripes * kPerStripe);
  if (bgr_crop.empty()) return feature;
  cv::Mat resized;
  cv::resize(bgr_crop, resized, cv::Size(128, 256), 0, 0, cv::INTER_LINEAR);
  cv::Mat hsv;
  cv::cvtColor(resized, hsv, cv::COLOR_BGR2HSV);  // H 0..179, S, V 0..255
  cv::Mat gray;
  cv::cvtColor(resized, gray, cv::COLOR_BGR2GRAY);
  cv::Mat gx;
  cv::Mat gy;
  cv::Sobel(gray, gx, CV_32F, 1, 0, 3);
  cv::Sobel(gray, gy, CV_32F, 0, 1, 3);
  const int rows_per_stripe = resized.rows / kStripes;
  // people stand in the middle of their boxes: columns weighted by a Gaussian across the width, so
  // the background at the sides counts less
  float column_weight[128];
  for (int x = 0; x < 128; ++x) {
    const float u = (static_cast<float>(x) - 63.5f) / 32.0f;
    column_weight[x] = std::exp(-0.5f * u * u);
  }
  for (int y = 0; y < resized.rows; ++y) {
    const int stripe = std::min(kStripes - 1, y / rows_per_stripe);
    float* f = feature.data() + stripe * kPerStripe;
    const cv::Vec3b* px = hsv.ptr<cv::Vec3b>(y);
    const float* dx = gx.ptr<float>(y);
    const float* dy = gy.ptr<float>(y);
    for (int x = 0; x < resized.cols; ++x) {
      const float h = px[x][0];
      const float s = px[x][1] / 255.0f;
      const float v = px[x][2] / 255.0f;
      const float w = column_weight[x];
      f[std::min(kHueBins - 1, static_cast<int>(h / 180.0f * kHueBins))] += w * s;
      f[kHueBins + std::min(kSatBins - 1, static_cast<int>(s * kSatBins))] += w;
      f[kHueBins + kSatBins + std::min(kValBins - 1, static_cast<int>(v * kValBins))] += w;
      const float magnitude = std::hypot(dx[x], dy[x]);
      if (magnitude > 1e-3f) {
        float angle = std::atan2(dy[x], dx[x]);  // orientation without sign: 0..pi
        if (angle < 0.0f) angle += 3.14159265f;
        f[kHueBins + kSatBins + kValBins + std::min(kGradBins - 1, static_cast<int>(angle / 3.14159265f * kGradBins))] +=
            w * magnitude / 255.0f;
      }
    }
  }
  // each block normalised within its stripe, then the whole vector: one block cannot drown the rest
  for (int s = 0; s < kStripes; ++s) {
    for (const auto& [start, size] :
         {std::pair{0, kHueBins}, std::pair{kHueBins, kSatBins}, std::pair{kHueBins + kSatBins, kValBins},
          std::pair{kHueBins + kSatBins + kValBins, kGradBins}}) {
      auto block = feature.segment(s * kPerStripe + start, size);
      const float norm = block.norm();
      if (norm > 0.0f) block /= norm;
    }
  }
  const float norm = feature.norm();
  if (norm > 0.0f) feature /= norm;
  return feature;
}

}  // namespace

int BuiltinEmbedder::Dimension() const { return kStripes * kPerStripe; }

std::vector<Eigen::VectorXf> BuiltinEmbedder::EmbedBatch(const std::vector<cv::Mat>& bgr_crops) const {
  std::vector<Eigen::VectorXf> out(bgr_crops.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(bgr_crops.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) out[static_cast<size_t>(k)] = EmbedOne(bgr_crops[static_cast<size_t>(k)]);
  });
  return out;
}

cv::Mat Crop(const cv::Mat& image, const Tlwh& box) {
  const int x0 = std::max(0, static_cast<int>(std::floor(box.left)));
  const int y0 = std::max(0, static_cast<int>(std::floor(box.top)));
  const int x1 = std::min(image.cols, static_cast<int>(std::ceil(box.Right())));
  const int y1 = std::min(image.rows, static_cast<int>(std::ceil(box.Bottom())));
  if (x1 <= x0 || y1 <= y0) return {};
  return image(cv::Rect(x0, y0, x1 - x0, y1 - y0));
}

void EmbedCrops(const cv::Mat& bgr, const Embedder& embedder, FeatureParts parts, FrameDetections* frame) {
  EmbedCrops(bgr, embedder, embedder, parts, frame);
}

void EmbedCrops(const cv::Mat& bgr, const Embedder& wb_embedder, const Embedder& hs_embedder, FeatureParts parts,
                FrameDetections* frame) {
  const bool want_wb = parts != FeatureParts::kHeadShoulder;
  const bool want_hs = parts != FeatureParts::kWholeBody;
  const bool one_embedder = &wb_embedder == &hs_embedder;
  std::vector<cv::Mat> wb_crops;
  std::vector<cv::Mat> hs_crops;
  if (want_wb) {
    for (const Tlwh& box : frame->wb) wb_crops.push_back(Crop(bgr, box));
  }
  if (want_hs) {
    for (const Tlwh& box : frame->hs) hs_crops.push_back(Crop(bgr, box));
  }
  std::vector<Eigen::VectorXf> wb_features;
  std::vector<Eigen::VectorXf> hs_features;
  if (one_embedder) {
    // one batch for both parts
    std::vector<cv::Mat> crops = wb_crops;
    crops.insert(crops.end(), hs_crops.begin(), hs_crops.end());
    std::vector<Eigen::VectorXf> features = crops.empty() ? std::vector<Eigen::VectorXf>{} : wb_embedder.EmbedBatch(crops);
    wb_features.assign(std::make_move_iterator(features.begin()),
                       std::make_move_iterator(features.begin() + static_cast<std::ptrdiff_t>(wb_crops.size())));
    hs_features.assign(std::make_move_iterator(features.begin() + static_cast<std::ptrdiff_t>(wb_crops.size())),
                       std::make_move_iterator(features.end()));
  } else {
    if (!wb_crops.empty()) wb_features = wb_embedder.EmbedBatch(wb_crops);
    if (!hs_crops.empty()) hs_features = hs_embedder.EmbedBatch(hs_crops);
  }
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(wb_embedder.Dimension());
  frame->wb_feature.assign(frame->wb.size(), zero);
  frame->hs_feature.assign(frame->hs.size(), zero);
  if (want_wb) {
    for (size_t k = 0; k < frame->wb.size(); ++k) frame->wb_feature[k] = std::move(wb_features[k]);
  }
  if (want_hs) {
    for (size_t k = 0; k < frame->hs.size(); ++k) frame->hs_feature[k] = std::move(hs_features[k]);
  }
}

std::vector<Detection> FuseDetections(const FrameDetections& frame, FeatureParts parts, bool normalise_parts,
                                      TrackedBoxes tracked) {
  if (frame.wb_feature.size() != frame.wb.size() || frame.hs_feature.size() != frame.hs.size()) {
    throw std::invalid_argument("FuseDetections: every box needs a feature");
  }
  const bool track_wb = tracked == TrackedBoxes::kWholeBody;
  // per tracked box, the index of its partner of the other class or -1
  const std::vector<int> wb_partner = PairWholeBodyHeadShoulder(frame.wb, frame.hs);
  std::vector<int> partner = wb_partner;
  if (!track_wb) {
    partner.assign(frame.hs.size(), -1);
    for (size_t i = 0; i < wb_partner.size(); ++i) {
      if (wb_partner[i] >= 0) partner[static_cast<size_t>(wb_partner[i])] = static_cast<int>(i);
    }
  }
  const std::vector<Tlwh>& boxes = track_wb ? frame.wb : frame.hs;
  const std::vector<double>& confidences = track_wb ? frame.wb_confidence : frame.hs_confidence;
  const std::vector<Eigen::VectorXf>& own_features = track_wb ? frame.wb_feature : frame.hs_feature;
  const std::vector<Eigen::VectorXf>& partner_features = track_wb ? frame.hs_feature : frame.wb_feature;
  std::vector<Detection> out;
  out.reserve(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    Detection det;
    det.box = boxes[i];
    det.confidence = confidences[i];
    const Eigen::VectorXf& own = own_features[i];
    const Eigen::VectorXf other =
        partner[i] >= 0 ? partner_features[static_cast<size_t>(partner[i])] : Eigen::VectorXf::Zero(own.size());
    Eigen::VectorXf wb = track_wb ? own : other;
    Eigen::VectorXf hs = track_wb ? other : own;
    if (hs.size() != wb.size()) {
      throw std::invalid_argument("FuseDetections: wb features of dimension " + std::to_string(wb.size()) +
                                  ", hs features of dimension " + std::to_string(hs.size()));
    }
    if (normalise_parts) {
      if (wb.norm() > 0.0f) wb.normalize();
      if (hs.norm() > 0.0f) hs.normalize();
    }
    switch (parts) {
      case FeatureParts::kWholeBody: det.feature = wb; break;
      case FeatureParts::kHeadShoulder: det.feature = hs; break;
      case FeatureParts::kBoth:
        det.feature.resize(wb.size() + hs.size());
        det.feature << wb, hs;
        break;
    }
    out.push_back(std::move(det));
  }
  return out;
}

FrameDetections KeepConfidentBoxes(const FrameDetections& frame, double min_confidence, TrackedBoxes tracked) {
  FrameDetections out;
  auto keep = [min_confidence](const std::vector<Tlwh>& boxes, const std::vector<double>& confidences,
                               const std::vector<Eigen::VectorXf>& features, bool filter, std::vector<Tlwh>* out_boxes,
                               std::vector<double>* out_confidences, std::vector<Eigen::VectorXf>* out_features) {
    const bool with_features = features.size() == boxes.size();
    for (size_t k = 0; k < boxes.size(); ++k) {
      if (filter && !(confidences[k] >= min_confidence)) continue;
      out_boxes->push_back(boxes[k]);
      out_confidences->push_back(confidences[k]);
      if (with_features) out_features->push_back(features[k]);
    }
  };
  keep(frame.wb, frame.wb_confidence, frame.wb_feature, true, &out.wb, &out.wb_confidence, &out.wb_feature);
  keep(frame.hs, frame.hs_confidence, frame.hs_feature, tracked == TrackedBoxes::kHeadShoulder, &out.hs, &out.hs_confidence,
       &out.hs_feature);
  return out;
}

std::vector<Detection> MakeDetections(FrameDetections frame, const cv::Mat& bgr, const Embedder& embedder, FeatureParts parts,
                                      bool normalise_parts) {
  EmbedCrops(bgr, embedder, parts, &frame);
  return FuseDetections(frame, parts, normalise_parts);
}

}  // namespace tgrsim::tracker
