#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace tgrsim::dataset {

// Which of the two MOTChallenge row layouts a file holds.
enum class MotFileKind {
  kGroundTruth,  // frame, id, x, y, w, h, consider flag, class, visibility (at least 8 columns)
  kTracker,      // frame, id, x, y, w, h, confidence, [class or x, y, z] (at least 6 columns)
  kDetection,    // frame, -1, x, y, w, h, confidence, ... (at least 7 columns; ids may repeat)
};

// One row of a MOTChallenge ground-truth or tracker file.
struct MotRow {
  int frame_index{0};       // 1-based image index
  int id{0};                // object or track id as written in the file
  double x{0.0};            // box left edge (px)
  double y{0.0};            // box top edge (px)
  double width{0.0};        // box width (px), >= 0
  double height{0.0};       // box height (px), >= 0
  double confidence{1.0};   // tracker: column 7 (1 when absent); ground truth: the consider flag value
  int zero_marked{1};       // ground truth: consider flag (column 7) as TrackEval reads it; tracker: 1
  int class_id{1};          // column 8 (class, or -1); 1 when the tracker file has no column 8
  double visibility{-1.0};  // ground truth: column 9 when present, else -1
  int line{0};              // 1-based line of the row in its file, for messages
};

// Parses the text of a MOTChallenge file; rows keep file order. Comma- or space-separated.
// Throws InputError naming file_label, line and value for a missing or non-numeric field, too few
// columns, NaN or infinite values, a non-integral frame or id, negative width or height, a frame
// outside 1..seq_length, a box whose corners or area overflow, more than 64 columns, or an id twice
// in one frame (among all rows, ground truth with a consider flag of 0 included, as TrackEval checks).
std::vector<MotRow> ParseMotText(std::string_view text, std::string_view file_label, MotFileKind kind, int seq_length);

// Reads and parses a MOTChallenge file (see ParseMotText).
std::vector<MotRow> ReadMotFile(const std::filesystem::path& path, MotFileKind kind, int seq_length);

// Formats rows as MOTChallenge text: tracker rows with 10 columns, ground truth with 9.
std::string FormatMotText(const std::vector<MotRow>& rows, MotFileKind kind);

}  // namespace tgrsim::dataset
