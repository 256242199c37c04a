#include "dataset/mot_file.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <numeric>
#include <string>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

constexpr int kGroundTruthMinColumns = 8;  // TrackEval: GT rows need the class column
constexpr int kTrackerMinColumns = 6;      // frame, id and the box
constexpr int kMaxColumns = 16;            // MOTChallenge files have at most 10; the rest is ignored
constexpr double kIntLimit = 2147483647.0;

// Splits one line into fields separated by commas and/or spaces ("1,2,3", "1, 2, 3" and "1 2 3"
// all give three fields; a trailing comma is allowed, as TrackEval allows it). Parses each field
// on the way with the fast decimal path: simple[k] tells whether values[k] holds its value.
// Returns the number of fields, or -1 for an empty field between commas (its 1-based position
// in *missing_field).
int ScanFields(std::string_view line, std::string_view* fields, double* values, bool* simple, int max_fields,
               int* missing_field) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  constexpr int kMaxDigits = 15;
  const char* p = line.data();
  const char* const end = p + line.size();
  auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  int count = 0;
  bool after_comma = false;
  while (true) {
    while (p < end && is_space(*p)) ++p;
    if (p == end) break;  // end of line (after a trailing comma too)
    if (*p == ',') {
      if (after_comma || count == 0) {
        *missing_field = count + 1;
        return -1;
      }
      after_comma = true;
      ++p;
      continue;
    }
    // one field: digits with an optional sign and point take the fast path
    const char* start = p;
    bool negative = false;
    if (*p == '-' || *p == '+') {
      negative = *p == '-';
      ++p;
    }
    uint64_t mantissa = 0;
    int digits = 0;
    int decimals = 0;
    bool seen_point = false;
    bool any_digit = false;
    bool fast = true;
    for (; p < end && *p != ',' && !is_space(*p); ++p) {
      const char c = *p;
      if (c >= '0' && c <= '9') {
        any_digit = true;
        if (mantissa == 0 && c == '0') {
          if (seen_point) ++decimals;  // leading zeros are not significant
          continue;
        }
        if (++digits > kMaxDigits) fast = false;
        mantissa = mantissa * 10 + static_cast<uint64_t>(c - '0');
        if (seen_point) ++decimals;
      } else if (c == '.' && !seen_point) {
        seen_point = true;
      } else {
        fast = false;
      }
    }
    fast = fast && any_digit && decimals <= kMaxDigits;
    if (count < max_fields) {
      fields[count] = std::string_view(start, static_cast<size_t>(p - start));
      simple[count] = fast;
      if (fast) {
        // mantissa and 10^k are exact doubles, so one division rounds correctly (Clinger's fast path)
        const double magnitude = static_cast<double>(mantissa) / kPow10[decimals];
        values[count] = negative ? -magnitude : magnitude;
      }
    }
    ++count;
    after_comma = false;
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

  int Integral(double value, std::string_view field, int column, int line) const {
    if (value != std::floor(value) || std::fabs(value) > kIntLimit) {
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is not an integer");
    }
    return static_cast<int>(value);
  }

  // Truncates toward zero, as numpy's astype(int) does for the flag and class columns.
  int Truncated(double value, std::string_view field, int column, int line) const {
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
  auto counted = [&](const MotRow& row) { return kind != MotFileKind::kGroundTruth || row.zero_marked != 0; };
  int max_frame = 0;
  for (const MotRow& row : rows) max_frame = std::max(max_frame, row.frame_index);
  // bucket row indices by frame (counting sort, stable), then look for an id twice in a bucket
  std::vector<int> begin(static_cast<size_t>(max_frame) + 2, 0);
  for (const MotRow& row : rows) {
    if (counted(row)) ++begin[static_cast<size_t>(row.frame_index) + 1];
  }
  for (size_t f = 1; f < begin.size(); ++f) begin[f] += begin[f - 1];
  std::vector<int> order(static_cast<size_t>(begin.back()));
  std::vector<int> fill(begin.begin(), begin.end() - 1);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (counted(rows[i])) order[static_cast<size_t>(fill[static_cast<size_t>(rows[i].frame_index)]++)] = static_cast<int>(i);
  }
  auto row_at = [&](int k) -> const MotRow& { return rows[static_cast<size_t>(order[static_cast<size_t>(k)])]; };
  for (size_t f = 1; f + 1 < begin.size(); ++f) {
    for (int k = begin[f]; k < begin[f + 1]; ++k) {
      for (int earlier = begin[f]; earlier < k; ++earlier) {
        if (row_at(earlier).id == row_at(k).id) {
          parser.Fail(row_at(k).line, "id " + std::to_string(row_at(k).id) + " appears twice in frame " +
                                          std::to_string(row_at(k).frame_index) + " (also on line " +
                                          std::to_string(row_at(earlier).line) + ")");
        }
      }
    }
  }
}

}  // namespace

std::vector<MotRow> ParseMotText(std::string_view text, std::string_view file_label, MotFileKind kind,
                                 int seq_length) {
  const LineParser parser(file_label, kind);
  const int min_columns = kind == MotFileKind::kGroundTruth ? kGroundTruthMinColumns : kTrackerMinColumns;
  std::vector<MotRow> rows;
  rows.reserve(static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1);

  std::string_view fields[kMaxColumns];
  double values[kMaxColumns];
  bool simple[kMaxColumns];
  int line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t'; })) continue;  // blank

    int missing_field = 0;
    const int count = ScanFields(line, fields, values, simple, kMaxColumns, &missing_field);
    if (count < 0) {
      parser.Fail(line_number, ColumnLabel(missing_field - 1, kind) + " is missing (empty field)");
    }
    if (count < min_columns) {
      parser.Fail(line_number, "has " + std::to_string(count) + " columns, expected at least " +
                                   std::to_string(min_columns) +
                                   (kind == MotFileKind::kGroundTruth ? " for ground truth" : " for a tracker"));
    }
    // every field must be a finite number, as TrackEval converts the whole row to float
    const int num_values = std::min(count, kMaxColumns);
    for (int column = 0; column < num_values; ++column) {
      if (!simple[column]) values[column] = parser.Number(fields[column], column, line_number);
    }

    MotRow row;
    row.line = line_number;
    row.frame_index = parser.Integral(values[0], fields[0], 0, line_number);
    row.id = parser.Integral(values[1], fields[1], 1, line_number);
    row.x = values[2];
    row.y = values[3];
    row.width = values[4];
    row.height = values[5];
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
      row.confidence = values[6];
      row.zero_marked = parser.Truncated(values[6], fields[6], 6, line_number);
      row.class_id = parser.Truncated(values[7], fields[7], 7, line_number);
      if (count >= 9) row.visibility = values[8];
    } else {
      if (count >= 7) row.confidence = values[6];
      if (count >= 8) row.class_id = parser.Truncated(values[7], fields[7], 7, line_number);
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
