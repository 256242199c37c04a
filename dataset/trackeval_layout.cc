#include "dataset/trackeval_layout.h"

#include <algorithm>
#include <set>
#include <system_error>

#include "common/input_error.h"
#include "dataset/seqinfo.h"

namespace tgrsim::dataset {
namespace {

// A folder name: not empty, not "." or "..", no '/' and no control character (a NUL would cut the path).
bool IsPlainName(std::string_view name) {
  return !name.empty() && name != "." && name != ".." &&
         std::none_of(name.begin(), name.end(), [](char c) { return c == '/' || static_cast<unsigned char>(c) < 0x20; });
}

void RequireDirectory(const std::filesystem::path& path, std::string_view what) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) {
    throw InputError(path.string() + ": " + std::string(what) + " folder does not exist");
  }
}

void RequireFile(const std::filesystem::path& path, std::string_view what) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path.string() + ": " + std::string(what) + " does not exist");
  }
}

}  // namespace

std::vector<std::string> ReadSeqmap(const std::filesystem::path& path) {
  return ParseSeqmap(ReadTextFile(path), path.string());
}

std::vector<std::string> ParseSeqmap(std::string_view text, std::string_view file_label) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  int line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (line_number == 1) continue;  // header ("name")
    std::string_view name = TrimSpaces(line.substr(0, line.find(',')));
    if (name.empty()) continue;
    if (!IsPlainName(name)) {
      throw InputError(
          LocatedMessage(file_label, line_number, "sequence name '" + std::string(name) + "' is not a plain folder name"));
    }
    if (!seen.insert(std::string(name)).second) {
      throw InputError(LocatedMessage(file_label, line_number, "sequence '" + std::string(name) + "' is listed twice"));
    }
    names.emplace_back(name);
  }
  if (names.empty()) {
    throw InputError(std::string(file_label) + ": seqmap lists no sequences (expected a header line, then one name per line)");
  }
  return names;
}

void EvalLayoutConfig::ValidateOrThrow() const {
  if (gt_folder.empty()) throw InputError("--gt-folder must be given");
  if (trackers_folder.empty()) throw InputError("--trackers-folder must be given");
  if (!IsPlainName(benchmark)) throw InputError("--benchmark must be a plain name, got '" + benchmark + "'");
  if (!IsPlainName(split)) throw InputError("--split must be a plain name, got '" + split + "'");
  for (const std::string& tracker : trackers) {
    if (!IsPlainName(tracker)) throw InputError("--trackers: '" + tracker + "' is not a plain folder name");
  }
  if (gt_file.empty() || std::filesystem::path(gt_file).is_absolute()) {
    throw InputError("--gt-file must be a path inside the sequence folder, got '" + gt_file + "'");
  }
}

EvalPlan ResolveEvalPlan(const EvalLayoutConfig& config) {
  config.ValidateOrThrow();
  const std::string split_name = config.SplitName();
  const std::filesystem::path sequences_folder = config.gt_folder / split_name;
  RequireDirectory(config.gt_folder, "GT");
  RequireDirectory(sequences_folder, "GT split");

  const std::filesystem::path seqmap = config.seqmap_file.value_or(config.gt_folder / "seqmaps" / (split_name + ".txt"));
  RequireFile(seqmap, "seqmap");

  EvalPlan plan;
  for (const std::string& name : ReadSeqmap(seqmap)) {
    const std::filesystem::path folder = sequences_folder / name;
    RequireDirectory(folder, "sequence '" + name + "' (from " + seqmap.string() + ")");
    const std::filesystem::path seqinfo_path = folder / "seqinfo.ini";
    RequireFile(seqinfo_path, "seqinfo.ini of sequence '" + name + "'");
    const SeqInfo info = ReadSeqInfo(seqinfo_path);
    SequenceSpec sequence{name, folder / config.gt_file, info.seq_length};
    RequireFile(sequence.gt_file, "ground truth of sequence '" + name + "'");
    plan.sequences.push_back(std::move(sequence));
  }

  const std::filesystem::path trackers_split = config.trackers_folder / split_name;
  RequireDirectory(config.trackers_folder, "trackers");
  RequireDirectory(trackers_split, "trackers split");
  std::vector<std::string> tracker_names = config.trackers;
  if (tracker_names.empty()) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(trackers_split, error)) {
      if (entry.is_directory()) tracker_names.push_back(entry.path().filename().string());
    }
    if (error) throw InputError(trackers_split.string() + ": cannot be listed (" + error.message() + ")");
    std::sort(tracker_names.begin(), tracker_names.end());
    if (tracker_names.empty()) throw InputError(trackers_split.string() + ": holds no tracker folders");
  }
  for (const std::string& name : tracker_names) {
    TrackerSpec tracker{name, trackers_split / name / config.tracker_sub_folder};
    RequireDirectory(trackers_split / name, "tracker '" + name + "'");
    for (const SequenceSpec& sequence : plan.sequences) {
      RequireFile(EvalPlan::TrackerFile(tracker, sequence),
                  "result of tracker '" + name + "' for sequence '" + sequence.name + "' (listed in the seqmap)");
    }
    plan.trackers.push_back(std::move(tracker));
  }
  return plan;
}

}  // namespace tgrsim::dataset
