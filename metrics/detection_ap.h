#pragma once

#include <vector>

namespace tgrsim::metrics {

// A box as COCO holds it: [x, y, w, h], 0-based pixel-edge coordinates.
struct CocoBox {
  double x{0.0};
  double y{0.0};
  double width{0.0};
  double height{0.0};
};

// A ground-truth box. A crowd box (COCO's iscrowd; det-eval uses it for people below the visibility
// cut) is an ignore region: a detection on it is neither a hit nor a false positive, it is not a
// miss, and it may absorb several detections.
struct ApTruth {
  long id{0};  // unique, > 0
  long image_id{0};
  int category_id{0};
  CocoBox box;
  double area{0.0};  // COCO's `area` field (for area ranges)
  bool crowd{false};
};

struct ApDetection {
  long image_id{0};
  int category_id{0};
  CocoBox box;
  double score{0.0};
};

// COCOeval's settings for bounding boxes (its defaults); only the widest area range and the
// largest max-detections setting are computed.
struct CocoApParams {
  int max_detections{100};  // per image and category, by score
  double min_area{0.0};     // area range "all": [0, 1e10]
  double max_area{1e10};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// COCOeval's figures for one category.
struct CocoApResult {
  int category_id{0};
  long positives{0};    // ground-truth boxes that are not crowd / outside the area range
  long detections{0};   // detections on the evaluated images (after the max-detections cut)
  bool defined{false};  // false when the category has no positive (COCOeval's -1)
  double ap{0.0};       // AP over IoU 0.50:0.05:0.95 (COCOeval's stats[0])
  double ap50{0.0};
  double ap75{0.0};
  double recall{0.0};  // AR at max_detections, mean over the IoU thresholds (stats[8])
};

// COCO's IoU of a detection and a ground-truth box as pycocotools' bbIou computes it: intersection
// over union, or over the detection's area for a crowd box.
double CocoIou(const CocoBox& detection, const CocoBox& truth, bool crowd);

// Evaluates detections against ground truth as pycocotools' COCOeval (iouType "bbox") does, on
// the images `image_ids` (COCOeval's imgIds: every image of the ground-truth file, sorted):
// per image and category, detections by score (stable), at most max_detections; greedy matching at
// each IoU threshold (np.linspace(0.5, 0.95, 10)), a non-crowd box matched once, crowd boxes last;
// precision at 101 recall points (np.linspace(0, 1, 101), interpolated from the right); detections
// of all images merged by score in image order (a stable sort). Detections on images not listed
// are not evaluated. Results in the order of `category_ids`.
std::vector<CocoApResult> EvaluateCocoAp(const std::vector<long>& image_ids, const std::vector<int>& category_ids,
                                         const std::vector<ApTruth>& truths, const std::vector<ApDetection>& detections,
                                         const CocoApParams& params = {});

// Which ground-truth boxes are found at one operating point: detections with score >= min_score,
// matched greedily by score per image and category at IoU >= iou_threshold as COCOeval matches
// (every truth counted, crowd or not, each matched once). Returns one flag per truth, in order.
std::vector<char> FoundTruths(const std::vector<ApTruth>& truths, const std::vector<ApDetection>& detections,
                              double iou_threshold, double min_score);

}  // namespace tgrsim::metrics
