#include "dataset/mot_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "common/input_error.h"
#include "common/mapped_file.h"

namespace tgrsim::dataset {
namespace {

constexpr int kGroundTruthMinColumns = 8;  // TrackEval: GT rows need the class column
constexpr int kTrackerMinColumns = 6;      // frame, id and the box
constexpr int kDetectionMinColumns = 7;    // frame, id, the box and the confidence
constexpr int kMaxColumns = 64;            // MOTChallenge rows have 9 or 10 columns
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
    // one field: at most 15 digits with an optional sign and point take the fast path
    const char* start = p;
    bool negative = false;
    if (*p == '-' || *p == '+') {
      negative = *p == '-';
      ++p;
    }
    auto is_digit = [](char c) { return static_cast<unsigned char>(c - '0') < 10; };
    uint64_t mantissa = 0;  // may wrap for more than 19 digits: such a field takes the slow path
    const char* const integer_start = p;
    for (; p < end && is_digit(*p); ++p) mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
    int digits = static_cast<int>(p - integer_start);
    int decimals = 0;
    if (p < end && *p == '.') {
      const char* const fraction_start = ++p;
      for (; p < end && is_digit(*p); ++p) mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
      decimals = static_cast<int>(p - fraction_start);
      digits += decimals;
    }
    bool fast = digits > 0 && digits <= kMaxDigits;
    if (p < end && *p != ',' && !is_space(*p)) {  // an exponent, a letter, a second point: from_chars decides
      fast = false;
      while (p < end && *p != ',' && !is_space(*p)) ++p;
    }
    if (count < max_fields) {
      fields[count] = std::string_view(start, static_cast<size_t>(p - start));
      simple[count] = fast;
      if (fast) {
        // mantissa and 10^k are exact doubles, so one division rounds correctly (Clinger's fast path)
        const double magnitude = decimals == 0 ? static_cast<double>(mantissa) : static_cast<double>(mantissa) / kPow10[decimals];
        values[count] = negative ? -magnitude : magnitude;
      }
    }
    ++count;
    after_comma = false;
  }
  return count;
}

// Quotes a field for a message: at most 40 characters, bytes that are not printable as \xNN.
std::string Quoted(std::string_view field) {
  constexpr size_t kMaxShown = 40;
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text = "'";
  for (size_t k = 0; k < std::min(field.size(), kMaxShown); ++k) {
    const auto c = static_cast<unsigned char>(field[k]);
    if (c >= 0x20 && c < 0x7f) {
      text += static_cast<char>(c);
    } else {
      text += "\\x";
      text += kHex[c >> 4];
      text += kHex[c & 15];
    }
  }
  if (field.size() > kMaxShown) text += "...";
  text += "'";
  return text;
}

// A field for a message without the quotes (escaped as Quoted escapes it).
std::string Unquoted(std::string_view field) {
  const std::string quoted = Quoted(field);
  return quoted.substr(1, quoted.size() - 2);
}

const char* ColumnName(int column, MotFileKind kind) {
  static constexpr const char* kGroundTruthNames[] = {"frame",         "id",    "x",         "y", "width", "height",
                                                      "consider flag", "class", "visibility"};
  static constexpr const char* kTrackerNames[] = {"frame", "id", "x", "y", "width", "height", "confidence"};
  if (kind == MotFileKind::kGroundTruth && column < 9) return kGroundTruthNames[column];
  if (kind != MotFileKind::kGroundTruth && column < 7) return kTrackerNames[column];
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
    if (std::fabs(value) > kIntLimit) {
      Fail(line, ColumnLabel(column, kind_) + " value " + Quoted(field) + " is out of range");
    }
    if (static_cast<double>(static_cast<int64_t>(value)) != value) {  // exact: |value| < 2^31 here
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

// Rejects an id given twice in one frame, among all rows (TrackEval checks the raw rows, before
// dropping gt rows whose consider flag is 0). Linear for files sorted by frame, as they usually are.
void CheckUniqueIds(const std::vector<MotRow>& rows, const LineParser& parser) {
  std::vector<size_t> order(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) order[i] = i;
  const bool sorted =
      std::is_sorted(rows.begin(), rows.end(), [](const MotRow& a, const MotRow& b) { return a.frame_index < b.frame_index; });
  if (!sorted) {
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rows[a].frame_index < rows[b].frame_index; });
  }
  std::vector<size_t> frame_rows;
  for (size_t begin = 0; begin < order.size();) {
    size_t end = begin + 1;
    while (end < order.size() && rows[order[end]].frame_index == rows[order[begin]].frame_index) ++end;
    // one frame: sort its rows by id (then by line), so a repeated id sits next to its first use
    frame_rows.assign(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(end));
    std::sort(frame_rows.begin(), frame_rows.end(),
              [&](size_t a, size_t b) { return rows[a].id != rows[b].id ? rows[a].id < rows[b].id : a < b; });
    // report the repeat that comes first in the file, with the first row of its id
    const MotRow* repeated = nullptr;
    const MotRow* first = nullptr;
    size_t run_start = 0;
    for (size_t k = 1; k < frame_rows.size(); ++k) {
      const MotRow& current = rows[frame_rows[k]];
      if (current.id != rows[frame_rows[k - 1]].id) {
        run_start = k;
        continue;
      }
      if (repeated == nullptr || current.line < repeated->line) {
        repeated = &current;
        first = &rows[frame_rows[run_start]];
      }
    }
    if (repeated != nullptr) {
      parser.Fail(repeated->line, "id " + std::to_string(repeated->id) + " appears twice in frame " +
                                      std::to_string(repeated->frame_index) + " (also on line " + std::to_string(first->line) +
                                      ")");
    }
    begin = end;
  }
}

}  // namespace

std::vector<MotRow> ParseMotText(std::string_view text, std::string_view file_label, MotFileKind kind, int seq_length) {
  const LineParser parser(file_label, kind);
  const int min_columns = kind == MotFileKind::kGroundTruth ? kGroundTruthMinColumns
                          : kind == MotFileKind::kDetection ? kDetectionMinColumns
                                                            : kTrackerMinColumns;
  std::vector<MotRow> rows;
  // MOTChallenge rows take 30-60 characters: room for rows of 24 reserved (untouched capacity costs
  // no memory), so that a file is seldom copied as it grows
  rows.reserve(text.size() / 24 + 1);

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
    if (count > kMaxColumns) {
      parser.Fail(line_number,
                  "has " + std::to_string(count) + " columns; MOTChallenge rows have at most " + std::to_string(kMaxColumns));
    }
    if (count < min_columns) {
      parser.Fail(line_number, "has " + std::to_string(count) + " columns, expected at least " + std::to_string(min_columns) +
                                   (kind == MotFileKind::kGroundTruth ? " for ground truth"
                                    : kind == MotFileKind::kDetection ? " for detections"
                                                                      : " for a tracker"));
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
    if (row.width < 0.0) parser.Fail(line_number, "width " + Unquoted(fields[4]) + " is negative");
    if (row.height < 0.0) parser.Fail(line_number, "height " + Unquoted(fields[5]) + " is negative");
    // the IoU needs x + w, y + h and w * h: all must stay finite
    if (!std::isfinite(row.x + row.width) || !std::isfinite(row.y + row.height) || !std::isfinite(row.width * row.height)) {
      parser.Fail(line_number, "box " + Unquoted(fields[2]) + "," + Unquoted(fields[3]) + "," + Unquoted(fields[4]) + "," +
                                   Unquoted(fields[5]) + " is too large (its corners or area overflow)");
    }
    if (row.frame_index < 1 || row.frame_index > seq_length) {
      parser.Fail(line_number,
                  "frame " + std::to_string(row.frame_index) + " is outside 1.." + std::to_string(seq_length) + " (seqLength)");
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
  if (kind != MotFileKind::kDetection) CheckUniqueIds(rows, parser);  // detections all carry id -1
  return rows;
}

std::vector<MotRow> ReadMotFile(const std::filesystem::path& path, MotFileKind kind, int seq_length) {
  const MappedFile file(path);
  return ParseMotText(file.Text(), path.string(), kind, seq_length);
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
