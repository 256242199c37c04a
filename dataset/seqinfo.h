#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace tgrsim::dataset {

// The most frames a sequence may have (11 h at 25 fps; MOTChallenge's longest has a few thousand):
// evaluation keeps a few vectors per frame, so a larger seqLength is refused, not allocated.
inline constexpr int kMaxSeqLength = 1'000'000;

// The [Sequence] section of a MOTChallenge seqinfo.ini.
struct SeqInfo {
  std::string name;                    // sequence name (may be empty when the file has none)
  int seq_length{0};                   // number of frames, >= 1
  std::optional<double> frame_rate;    // frames per second (frameRate), when given
  std::optional<int> image_width_px;   // imWidth, when given
  std::optional<int> image_height_px;  // imHeight, when given
  std::string image_dir{"img1"};       // imDir
  std::string image_ext{".jpg"};       // imExt
};

// Parses seqinfo.ini text; keys are case-insensitive as Python's configparser reads them.
// Throws InputError naming file_label and line for a missing [Sequence] section or seqLength,
// or a value that is not a positive integer (or a seqLength above kMaxSeqLength).
SeqInfo ParseSeqInfo(std::string_view text, std::string_view file_label);

// Reads and parses a seqinfo.ini file.
SeqInfo ReadSeqInfo(const std::filesystem::path& path);

// Formats a SeqInfo as seqinfo.ini text.
std::string FormatSeqInfo(const SeqInfo& info);

}  // namespace tgrsim::dataset
