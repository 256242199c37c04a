#include "dataset/seqinfo.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

std::string Lower(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

int PositiveInt(std::string_view value, std::string_view key, std::string_view file_label, int line) {
  int parsed = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
  if (error != std::errc() || end != value.data() + value.size() || parsed < 1) {
    throw InputError(
        LocatedMessage(file_label, line, std::string(key) + " must be a positive integer, got '" + std::string(value) + "'"));
  }
  return parsed;
}

}  // namespace

SeqInfo ParseSeqInfo(std::string_view text, std::string_view file_label) {
  SeqInfo info;
  bool in_sequence = false;
  bool saw_sequence = false;
  bool saw_length = false;
  int line_number = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = TrimSpaces(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_number;
    if (line.empty() || line.front() == '#' || line.front() == ';') continue;
    if (line.front() == '[') {
      if (line.back() != ']') {
        throw InputError(LocatedMessage(file_label, line_number, "malformed section header '" + std::string(line) + "'"));
      }
      in_sequence = Lower(TrimSpaces(line.substr(1, line.size() - 2))) == "sequence";
      saw_sequence = saw_sequence || in_sequence;
      continue;
    }
    const size_t equals = line.find_first_of("=:");
    if (equals == std::string_view::npos) {
      throw InputError(LocatedMessage(file_label, line_number, "expected key=value, got '" + std::string(line) + "'"));
    }
    if (!in_sequence) continue;
    const std::string key = Lower(TrimSpaces(line.substr(0, equals)));
    const std::string_view value = TrimSpaces(line.substr(equals + 1));
    if (key == "name") {
      info.name = std::string(value);
    } else if (key == "seqlength") {
      info.seq_length = PositiveInt(value, "seqLength", file_label, line_number);
      if (info.seq_length > kMaxSeqLength) {
        throw InputError(LocatedMessage(file_label, line_number,
                                        "seqLength " + std::to_string(info.seq_length) + " is more than the limit of " +
                                            std::to_string(kMaxSeqLength) + " frames a sequence may have"));
      }
      saw_length = true;
    } else if (key == "framerate") {
      double rate = 0.0;
      const auto [end_ptr, error] = std::from_chars(value.data(), value.data() + value.size(), rate);
      if (error != std::errc() || end_ptr != value.data() + value.size() || !(rate > 0.0) || !std::isfinite(rate)) {
        throw InputError(
            LocatedMessage(file_label, line_number, "frameRate must be a positive number, got '" + std::string(value) + "'"));
      }
      info.frame_rate = rate;
    } else if (key == "imwidth") {
      info.image_width_px = PositiveInt(value, "imWidth", file_label, line_number);
    } else if (key == "imheight") {
      info.image_height_px = PositiveInt(value, "imHeight", file_label, line_number);
    } else if (key == "imdir") {
      info.image_dir = std::string(value);
    } else if (key == "imext") {
      info.image_ext = std::string(value);
    }
  }
  if (!saw_sequence) {
    throw InputError(std::string(file_label) + ": has no [Sequence] section");
  }
  if (!saw_length) {
    throw InputError(std::string(file_label) + ": [Sequence] has no seqLength");
  }
  return info;
}

SeqInfo ReadSeqInfo(const std::filesystem::path& path) { return ParseSeqInfo(ReadTextFile(path), path.string()); }

std::string FormatSeqInfo(const SeqInfo& info) {
  std::string text = "[Sequence]\n";
  text += "name=" + info.name + "\n";
  text += "imDir=" + info.image_dir + "\n";
  if (info.frame_rate) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), *info.frame_rate);
    text += "frameRate=" + std::string(buffer, result.ptr) + "\n";
  }
  text += "seqLength=" + std::to_string(info.seq_length) + "\n";
  if (info.image_width_px) text += "imWidth=" + std::to_string(*info.image_width_px) + "\n";
  if (info.image_height_px) text += "imHeight=" + std::to_string(*info.image_height_px) + "\n";
  text += "imExt=" + info.image_ext + "\n";
  return text;
}

}  // namespace tgrsim::dataset
