#include "dataset_builder/dataset_check.h"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "common/fingerprint.h"
#include "common/input_error.h"
#include "common/staged_folder.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kPlanFile = "dataset.json";
constexpr const char* kManifestFile = "manifest.json";
constexpr const char* kStagingMark = ".tmp-tgrsim-";

fs::path SequenceDir(const fs::path& dir, const std::string& split, const std::string& name) {
  return dir / ("TGRSIM-" + split) / name;
}

// Every regular file below a folder, as paths relative to it, sorted (the manifest left out).
std::vector<std::string> FilesBelow(const fs::path& folder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = fs::relative(entry.path(), folder).generic_string();
    if (relative != kManifestFile) files.push_back(relative);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Why a sequence folder is not complete ("" when it is).
std::string SequenceProblem(const fs::path& sequence) {
  std::error_code error;
  if (!fs::is_directory(sequence, error)) return "missing";
  const fs::path manifest_path = sequence / kManifestFile;
  if (!fs::exists(manifest_path, error)) return "no manifest (unfinished)";
  Json manifest;
  try {
    manifest = Json::parse(ReadTextFile(manifest_path));
  } catch (const std::exception&) {
    return "manifest.json cannot be read";
  }
  if (!manifest.contains("files") || !manifest["files"].is_object()) return "manifest.json lists no files";
  const std::vector<std::string> present = FilesBelow(sequence);
  std::set<std::string> listed;
  for (const auto& [file, checksum] : manifest["files"].items()) {
    listed.insert(file);
    if (!fs::exists(sequence / file, error)) return file + " is missing";
    try {
      if (FileFingerprint(sequence / file) != checksum.get<std::string>()) return file + " differs from its checksum";
    } catch (const std::exception&) {
      return file + " cannot be read";
    }
  }
  for (const std::string& file : present) {
    if (listed.count(file) == 0) return file + " is not in the manifest";
  }
  return "";
}

}  // namespace

void WriteDatasetPlan(const fs::path& dir, const harness::Scenario& base, const DatasetConfig& config,
                      const std::vector<DatasetEntry>& plan) {
  Json j;
  j["kind"] = "tgrsim dataset";
  j["scenario"] = base.name;
  j["groups"] = config.groups;
  j["seed"] = config.seed;
  j["shard_count"] = config.shard_count;
  Json sequences = Json::array();
  for (const DatasetEntry& entry : plan) {
    sequences.push_back({{"name", entry.name}, {"split", entry.split}, {"group", entry.group}, {"round", entry.round}});
  }
  j["sequences"] = sequences;
  WriteFileAtomically(dir / kPlanFile, j.dump(2) + "\n");
}

void WriteSequenceManifest(const fs::path& sequence_dir, const DatasetEntry& entry, const DatasetConfig& config) {
  Json j;
  j["sequence"] = entry.name;
  j["split"] = entry.split;
  j["group"] = entry.group;
  j["round"] = entry.round;
  j["seed"] = entry.scenario.world.seed;
  j["shard"] = std::to_string(config.shard_index) + "/" + std::to_string(config.shard_count);
  Json files = Json::object();
  for (const std::string& file : FilesBelow(sequence_dir)) files[file] = FileFingerprint(sequence_dir / file);
  j["files"] = files;
  WriteFileAtomically(sequence_dir / kManifestFile, j.dump(1) + "\n");
}

int RemoveStaleStaging(const fs::path& sequence_dir) { return RemoveLeftovers(sequence_dir, LeftoverOwners::kAnyWriter); }

DatasetCheck CheckDataset(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw InputError(dir.string() + ": no such folder");
  const fs::path plan_path = dir / kPlanFile;
  if (!fs::exists(plan_path, error)) {
    throw InputError(dir.string() + ": not a tgrsim dataset (no " + kPlanFile + "; `tgrsim dataset` writes it first)");
  }
  Json plan;
  try {
    plan = Json::parse(ReadTextFile(plan_path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(plan_path.string() + ": not a dataset plan (" + e.what() + ")");
  }
  if (plan.value("kind", "") != "tgrsim dataset" || !plan.contains("sequences") || !plan["sequences"].is_array() ||
      !plan.contains("shard_count") || !plan["shard_count"].is_number_integer() || plan["shard_count"].get<int>() < 1) {
    throw InputError(plan_path.string() + ": not a dataset plan (kind, shard_count and sequences expected)");
  }
  DatasetCheck check;
  check.shard_count = plan["shard_count"].get<int>();
  std::set<int> shards;
  std::string train_map = "name\n";
  std::string test_map = "name\n";
  int k = 0;
  for (const Json& s : plan["sequences"]) {
    SequenceStatus status;
    try {
      status.name = s.at("name").get<std::string>();
      status.split = s.at("split").get<std::string>();
    } catch (const nlohmann::json::exception&) {
      throw InputError(plan_path.string() + ": sequence " + std::to_string(k + 1) + " has no name or split");
    }
    if (status.split != "train" && status.split != "test") {
      throw InputError(plan_path.string() + ": sequence " + status.name + " has split '" + status.split + "'");
    }
    status.plan_index = k;
    const fs::path sequence = SequenceDir(dir, status.split, status.name);
    status.problem = SequenceProblem(sequence);
    status.complete = status.problem.empty();
    if (!status.complete) shards.insert(k % check.shard_count + 1);
    (status.split == "test" ? test_map : train_map) += status.name + "\n";
    // staging folders beside it: a writer that died (or one still running)
    const fs::path parent = sequence.parent_path();
    if (fs::is_directory(parent, error)) {
      for (const auto& entry : fs::directory_iterator(parent, error)) {
        if (entry.path().filename().string().rfind(status.name + kStagingMark, 0) == 0) check.stale.push_back(entry.path());
      }
    }
    check.sequences.push_back(status);
    ++k;
  }
  check.shards_to_rerun.assign(shards.begin(), shards.end());
  std::sort(check.stale.begin(), check.stale.end());
  if (check.Complete()) {
    fs::create_directories(dir / "seqmaps", error);
    if (error) throw InputError((dir / "seqmaps").string() + ": cannot create (" + error.message() + ")");
    WriteFileAtomically(dir / "seqmaps" / "TGRSIM-train.txt", train_map);
    WriteFileAtomically(dir / "seqmaps" / "TGRSIM-test.txt", test_map);
  }
  return check;
}

std::string FormatDatasetCheck(const DatasetCheck& check, const fs::path& dir) {
  int complete = 0;
  std::string lines;
  for (const SequenceStatus& s : check.sequences) {
    if (s.complete) {
      ++complete;
    } else {
      lines += "  incomplete: " + s.split + "/" + s.name + " (shard " + std::to_string(s.plan_index % check.shard_count + 1) +
               "/" + std::to_string(check.shard_count) + "): " + s.problem + "\n";
    }
  }
  std::string text = dir.string() + ": " + std::to_string(complete) + " of " + std::to_string(check.sequences.size()) +
                     " sequences complete\n" + lines;
  for (const fs::path& stale : check.stale) text += "  staging folder of an unfinished writer: " + stale.string() + "\n";
  if (check.Complete()) {
    text += "complete; seqmaps rewritten\n";
  } else {
    std::string shards;
    for (const int shard : check.shards_to_rerun) {
      shards += (shards.empty() ? "" : " ") + std::to_string(shard) + "/" + std::to_string(check.shard_count);
    }
    text += "rerun shards: " + shards + "\n";
  }
  return text;
}

}  // namespace tgrsim::dataset_builder
