#pragma once

// What makes a sharded dataset checkable: `tgrsim dataset` writes DIR/dataset.json (the whole plan:
// the base scenario, groups, seed, shard count and every sequence) before any sequence, and each
// sequence's manifest.json (its scenario, seed, shard and the checksum of every file) last inside
// its staging folder, so a sequence folder under its final name with a manifest that matches its
// files is complete. `tgrsim dataset --check DIR` (CheckDataset) verifies every planned sequence,
// rebuilds the seqmaps and names the shards to rerun.

#include <filesystem>
#include <string>
#include <vector>

#include "dataset_builder/dataset_plan.h"

namespace tgrsim::dataset_builder {

// Writes DIR/dataset.json for a plan (every shard writes the same text).
void WriteDatasetPlan(const std::filesystem::path& dir, const harness::Scenario& base, const DatasetConfig& config,
                      const std::vector<DatasetEntry>& plan);

// Writes manifest.json into a (staged) sequence folder: the entry's identity, its shard and the
// checksum of every file below the folder.
void WriteSequenceManifest(const std::filesystem::path& sequence_dir, const DatasetEntry& entry, const DatasetConfig& config);

// Removes staging and set-aside folders (NAME.tmp-tgrsim-*, NAME.old-tgrsim-*) left beside
// `sequence_dir` by any writer (a shard owns its sequences, whichever host ran it before); returns
// how many it removed.
int RemoveStaleStaging(const std::filesystem::path& sequence_dir);

struct SequenceStatus {
  std::string name;
  std::string split;
  int plan_index{0};  // k in the plan (shard k % N + 1)
  bool complete{false};
  std::string problem;  // why not: "missing", "no manifest", "img1/000012.jpg differs", ...
};

struct DatasetCheck {
  int shard_count{1};
  std::vector<SequenceStatus> sequences;
  std::vector<int> shards_to_rerun;          // 1-based shard indices
  std::vector<std::filesystem::path> stale;  // staging folders of dead writers
  bool Complete() const { return shards_to_rerun.empty(); }
};

// Checks every sequence of DIR's plan and, when all are complete, rewrites the seqmaps. Throws
// InputError when DIR is not a dataset (no dataset.json) or its plan cannot be read.
DatasetCheck CheckDataset(const std::filesystem::path& dir);

// The report --check prints.
std::string FormatDatasetCheck(const DatasetCheck& check, const std::filesystem::path& dir);

}  // namespace tgrsim::dataset_builder
