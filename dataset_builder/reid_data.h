#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dataset_builder/dataset_plan.h"
#include "dataset_builder/reid_crop_names.h"

namespace tgrsim::dataset_builder {

// How `tgrsim reid-data` samples re-identification crops from a dataset plan.
struct ReidDataConfig {
  int every_frames{10};        // render and crop every K-th frame (the others are only simulated)
  double min_visibility{0.3};  // crops of people at least this visible (wb: visibility, hs: hs_visibility)
  double min_height_px{24.0};  // ... whose detected wb box is at least this high (hs: a quarter of it)
  double chunk_s{20.0};        // sequence id S of the file names: the tour time in chunks of this length
  int wb_width_px{64};         // crops are stored resized to these sizes (the embedder's input)
  int wb_height_px{128};
  int hs_width_px{64};
  int hs_height_px{64};
  int queries_per_camera{2};  // test groups: query crops per identity, round and part (one chunk)
  int jpeg_quality{95};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// What WriteReidData wrote.
struct ReidDataReport {
  int sequences{0};
  int frames_rendered{0};
  int frames_simulated{0};
  long train_crops{0};  // both parts
  long query_crops{0};
  long gallery_crops{0};
  double total_s{0.0};
};

// Writes re-identification crops for every sequence of the plan in the configured shard, in the
// Market-1501 layout, one tree per part: OUT/wb/{bounding_box_train,query,bounding_box_test}/ and
// OUT/hs/... Crops come from the simulated detector's boxes (the scenario's detector config), each
// matched to the ground-truth person it covers (IoU >= 0.5); train groups go to
// bounding_box_train, test groups to query (queries_per_camera crops of one chunk, drawn with the
// dataset seed, per identity, round and part) and bounding_box_test (the rest). A sequence's crops
// are written into OUT/.tgrsim-staging/<sequence>.tmp-tgrsim-HOST-PID-N/ and moved into place when
// all are written; OUT/manifests/<sequence>.txt, listing them, comes last, so a sequence without a
// manifest is incomplete. A rerun of a sequence whose writer was killed (on this host) removes what
// it left, staged or already moved into place. Progress is called after every frame with
// (sequence name, frames done). Throws InputError for a scenario without a camera image.
ReidDataReport WriteReidData(const std::vector<DatasetEntry>& plan, const DatasetConfig& dataset, const ReidDataConfig& config,
                             const std::filesystem::path& out, const std::function<void(const std::string&, int)>& progress = {});

}  // namespace tgrsim::dataset_builder
