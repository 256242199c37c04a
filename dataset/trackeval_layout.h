#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tgrsim::dataset {

// Reads a TrackEval seqmap: a header line, then one sequence name per line (first column).
// Throws InputError naming the file for an unreadable or empty seqmap or a name given twice.
std::vector<std::string> ReadSeqmap(const std::filesystem::path& path);

// Parses seqmap text as ReadSeqmap does; file_label names it in messages ("LABEL:LINE: ...").
std::vector<std::string> ParseSeqmap(std::string_view text, std::string_view file_label);

// Where TrackEval's MOTChallenge layout keeps the files of one evaluation.
//   gt_folder/<benchmark>-<split>/<seq>/{<gt_file>, seqinfo.ini}
//   gt_folder/seqmaps/<benchmark>-<split>.txt
//   trackers_folder/<benchmark>-<split>/<tracker>/<tracker_sub_folder>/<seq>.txt
struct EvalLayoutConfig {
  std::filesystem::path gt_folder;                   // TrackEval's GT_FOLDER
  std::filesystem::path trackers_folder;             // TrackEval's TRACKERS_FOLDER
  std::string benchmark;                             // e.g. "MOT17", "TUD", "TGRDB"
  std::string split{"train"};                        // SPLIT_TO_EVAL
  std::vector<std::string> trackers;                 // empty: every folder under trackers_folder/<benchmark>-<split>
  std::optional<std::filesystem::path> seqmap_file;  // empty: gt_folder/seqmaps/<benchmark>-<split>.txt
  std::string gt_file{"gt/gt.txt"};                  // GT file inside a sequence folder (TGRDB: gt/gt_body.txt)
  std::string tracker_sub_folder{"data"};            // TRACKER_SUB_FOLDER

  // Throws InputError naming the first empty or malformed value.
  void ValidateOrThrow() const;

  // Returns "<benchmark>-<split>".
  std::string SplitName() const { return benchmark + "-" + split; }
};

// One ground-truth sequence to evaluate.
struct SequenceSpec {
  std::string name;               // sequence name from the seqmap
  std::filesystem::path gt_file;  // its ground-truth file
  int seq_length{0};              // frames, from its seqinfo.ini
};

// One tracker to evaluate: its results, one file per sequence.
struct TrackerSpec {
  std::string name;                   // tracker folder name
  std::filesystem::path data_folder;  // folder holding <seq>.txt
};

// Every file an evaluation reads, checked to exist before anything is evaluated.
struct EvalPlan {
  std::vector<SequenceSpec> sequences;  // in seqmap order
  std::vector<TrackerSpec> trackers;    // in the order given (or sorted by name when discovered)

  // Returns the path of a tracker's result file for a sequence.
  static std::filesystem::path TrackerFile(const TrackerSpec& tracker, const SequenceSpec& sequence) {
    return tracker.data_folder / (sequence.name + ".txt");
  }
};

// Resolves and checks the layout: the seqmap, each sequence's seqinfo.ini (with seqLength) and GT
// file, each tracker's folder and its file for every sequence. Throws InputError naming the first
// missing or malformed file.
EvalPlan ResolveEvalPlan(const EvalLayoutConfig& config);

}  // namespace tgrsim::dataset
