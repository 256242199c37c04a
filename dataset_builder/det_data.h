#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dataset_builder/dataset_plan.h"

namespace tgrsim::dataset_builder {

// COCO category ids of the two box classes `tgrsim det-data` writes.
inline constexpr int kCocoWholeBody = 1;
inline constexpr int kCocoHeadShoulder = 2;

// How `tgrsim det-data` samples detector training frames from a dataset plan.
struct DetDataConfig {
  int every_frames{25};  // render and keep every K-th frame (the others are only simulated)
  int jpeg_quality{95};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// What WriteDetData wrote.
struct DetDataReport {
  int sequences{0};
  int frames_rendered{0};
  int frames_simulated{0};
  long annotations{0};  // both classes
  bool merged{false};   // annotations/train.json and test.json were written (every sequence present)
  double total_s{0.0};
};

// The COCO image id of frame `frame` (1-based) of the plan's k-th sequence (0-based): unique over
// the whole plan, whichever shard writes it.
long CocoImageId(size_t plan_index, int frame);

// Writes detector training data for every sequence of the plan in the configured shard:
//   OUT/images/<sequence>/<frame>.jpg        every K-th frame, at the scenario's camera size
//   OUT/annotations/sequences/<sequence>.json COCO (images, annotations, categories) of one sequence
//   OUT/annotations/train.json, test.json   every sequence of the plan's train / test groups
// Each person in view gets one annotation per class whose amodal box is not empty (the boxes
// gt.txt and gt_hs.txt hold, in COCO's 0-based pixel-edge [x, y, w, h]), with its track id,
// visibility (of that part), truncation (1 - in_field), tight box of its visible pixels and pixel
// count kept as attributes; images carry their sequence, frame, split, group, round, time and
// phase. A sequence's frames are staged and moved into place before its json is written, so a
// sequence without its json is incomplete; the merged files are removed while any sequence is being
// written and rewritten by the invocation that finds every sequence of the plan complete (the last
// shard to finish). Output is deterministic. Throws InputError for a scenario without a camera
// image or a folder it cannot write.
DetDataReport WriteDetData(const std::vector<DatasetEntry>& plan, const DatasetConfig& dataset, const DetDataConfig& config,
                           const std::filesystem::path& out, const std::function<void(const std::string&, int)>& progress = {});

}  // namespace tgrsim::dataset_builder
