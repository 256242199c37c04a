#include "dataset/mot_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <string>

#include "dataset/input_error.h"

namespace tgrsim::dataset {
namespace {

constexpr int kGroundTruthMinColumns = 8;  // TrackEval: GT rows need the class column
constexpr int kTrackerMinColumns = 6;      // frame, id and the box
constexpr int kMaxColumns = 16;            // MOTChallenge files have at most 10; the rest is ignored
constexpr double kIntLimit = 2147483647.0;

// Splits one line into its fields: comma-separated (spaces around fields allowed) when the line
// has a comma, otherwise whitespace-separated. Returns the number of fields, or -1 for an empty
// field between commas (its 1-based position in *missing_field).
int SplitFields(std::string_view line, std::string_view* fields, int max_fields, int* missing_field) {
  auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  int count = 0;
  size_t pos = 0;
  const bool comma_mode = line.find(',') != std::string_view::npos;
  while (pos < line.size()) {
    while (pos < line.size() && is_space(line[pos])) ++pos;
    if (pos >= line.size()) break;
    size_t end = pos;
    if (comma_mode) {
      end = line.find(',', pos);
      if (end == std::string_view::npos) end = line.size();
    } else {
      while (end < line.size() && !is_space(line[end])) ++end;
    }
    size_t last = end;
    while (last > pos && is_space(line[last - 1])) --last;
    if (last == pos) {
      // an empty field; a trailing separator at the end of the row is allowed, as TrackEval does
      *missing_field = count + 1;
      return -1;
    }
    if (count < max_fields) fields[count] = line.substr(pos, last - pos);
    ++count;
    pos = end;
    if (comma_mode && pos < line.size()) {
      ++pos;  // the comma
      size_t rest = pos;
      while (rest < line.size() && is_space(line[rest])) ++rest;
      if (rest == line.size()) break;  // trailing comma
    }
  }
  return count;
}

std::string Quoted(std::string_view field) {
  std::string text = "'";
  text += field.substr(0, 40);
  if (field.size() > 40) text += "...";
  text += "'";
  return text;
}

const char* ColumnName(int column, MotFileKind kind) {
  static constexpr const char* kGroundTruthNames[] = {
      "frame", "id", "x", "y", "width", "height", "consider flag", "class", "visibility"};
  static constexpr const char* kTrackerNames[] = {"frame", "id", "x", "y", "width", "height", "confidence"};
  if (kind == MotFileKind::kGroundTruth && column < 9) return kGroundTruthNames[column];
  if (kind == MotFileKind::kTracker && column < 7) return kTrackerNames[column];
  return nullptr;
}

std::string ColumnLabel(int column, MotFileKind kind) {
  std::string label = "column " + std::to_string(column + 1);
  if (const char* name = ColumnName(column, kind)) {
    label += " (";
    label += name;
    label += ")";
  }
  return label;
}

class LineParser {
 public:
  LineParser(std::string_view file_label, MotFileKind kind) : file_label_(file_label), kind_(kind) {}

  [[noreturn]] void Fail(int line, const std::string& message) const {
    throw InputError(LocatedMessage(file_label_, line, message));
  }

  double Number(std::string_view field, int column, int line) const {
    std::string_view digits = field;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
      if (error == std::errc::result_out_of_range) {
        Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is out of range");
      }
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is not a number");
    }
    if (!std::isfinite(value)) {
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is not finite");
    }
    return value;
  }

  int Integral(std::string_view field, int column, int line) const {
    const double value = Number(field, column, line);
    if (value != std::floor(value) || std::fabs(value) > kIntLimit) {
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is not an integer");
    }
    return static_cast<int>(value);
  }

  // Truncates toward zero, as numpy's astype(int) does for the flag and class columns.
  int Truncated(std::string_view field, int column, int line) const {
    const double value = Number(field, column, line);
    if (std::fabs(value) > kIntLimit) {
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is out of range");
    }
    return static_cast<int>(value);
  }

 private:
  std::string_view file_label_;
  MotFileKind kind_;
};

void CheckUniqueIds(const std::vector<MotRow>& rows, const LineParser& parser, MotFileKind kind) {
  std::vector<size_t> order;
  order.reserve(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (kind == MotFileKind::kGroundTruth && rows[i].zero_marked == 0) continue;
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (rows[a].frame_index != rows[b].frame_index) return rows[a].frame_index < rows[b].frame_index;
    return rows[a].id < rows[b].id;
  });
  for (size_t k = 1; k < order.size(); ++k) {
    const MotRow& previous = rows[order[k - 1]];
    const MotRow& current = rows[order[k]];
    if (previous.frame_index == current.frame_index && previous.id == current.id) {
      parser.Fail(current.line, "id " + std::to_string(current.id) + " appears twice in frame " +
                                    std::to_string(current.frame_index) + " (also on line " +
                                    std::to_string(previous.line) + ")");
    }
  }
}

}  // namespace

std::vector<MotRow> ParseMotText(std::string_view text, std::string_view file_label, MotFileKind kind,
                                 int seq_length) {
  const LineParser parser(file_label, kind);
  const int min_columns = kind == MotFileKind::kGroundTruth ? kGroundTruthMinColumns : kTrackerMinColumns;
  std::vector<MotRow> rows;
  rows.reserve(text.size() / 40 + 1);

  std::string_view fields[kMaxColumns];
  int line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank line

    int missing_field = 0;
    const int count = SplitFields(line, fields, kMaxColumns, &missing_field);
    if (count < 0) {
      parser.Fail(line_number, ColumnLabel(missing_field - 1, kind) + " is missing (empty field)");
    }
    if (count < min_columns) {
      parser.Fail(line_number, "has " + std::to_string(count) + " columns, expected at least " +
                                   std::to_string(min_columns) +
                                   (kind == MotFileKind::kGroundTruth ? " for ground truth" : " for a tracker"));
    }
    // every field must be a finite number, as TrackEval converts the whole row to float
    for (int column = 6; column < std::min(count, kMaxColumns); ++column) {
      parser.Number(fields[column], column, line_number);
    }

    MotRow row;
    row.line = line_number;
    row.frame_index = parser.Integral(fields[0], 0, line_number);
    row.id = parser.Integral(fields[1], 1, line_number);
    row.x = parser.Number(fields[2], 2, line_number);
    row.y = parser.Number(fields[3], 3, line_number);
    row.width = parser.Number(fields[4], 4, line_number);
    row.height = parser.Number(fields[5], 5, line_number);
    if (row.width < 0.0) {
      parser.Fail(line_number, "width " + std::string(fields[4]) + " is negative");
    }
    if (row.height < 0.0) {
      parser.Fail(line_number, "height " + std::string(fields[5]) + " is negative");
    }
    if (row.frame_index < 1 || row.frame_index > seq_length) {
      parser.Fail(line_number, "frame " + std::to_string(row.frame_index) + " is outside 1.." +
                                   std::to_string(seq_length) + " (seqLength)");
    }
    if (kind == MotFileKind::kGroundTruth) {
      row.confidence = parser.Number(fields[6], 6, line_number);
      row.zero_marked = parser.Truncated(fields[6], 6, line_number);
      row.class_id = parser.Truncated(fields[7], 7, line_number);
      if (count >= 9) row.visibility = parser.Number(fields[8], 8, line_number);
    } else {
      if (count >= 7) row.confidence = parser.Number(fields[6], 6, line_number);
      if (count >= 8) row.class_id = parser.Truncated(fields[7], 7, line_number);
    }
    rows.push_back(row);
  }
  CheckUniqueIds(rows, parser, kind);
  return rows;
}

std::vector<MotRow> ReadMotFile(const std::filesystem::path& path, MotFileKind kind, int seq_length) {
  const std::string text = ReadTextFile(path);
  return ParseMotText(text, path.string(), kind, seq_length);
}

std::string FormatMotText(const std::vector<MotRow>& rows, MotFileKind kind) {
  std::string text;
  text.reserve(rows.size() * 48);
  char buffer[32];
  // shortest text that reads back to the same double
  auto append = [&](double value) {
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    text.append(buffer, result.ptr);
  };
  for (const MotRow& row : rows) {
    text += std::to_string(row.frame_index);
    text += ',';
    text += std::to_string(row.id);
    for (const double value : {row.x, row.y, row.width, row.height}) {
      text += ',';
      append(value);
    }
    if (kind == MotFileKind::kGroundTruth) {
      text += ',' + std::to_string(row.zero_marked) + ',' + std::to_string(row.class_id) + ',';
      append(row.visibility);
      text += '\n';
    } else {
      text += ',';
      append(row.confidence);
      text += ",-1,-1,-1\n";
    }
  }
  return text;
}

}  // namespace tgrsim::dataset
