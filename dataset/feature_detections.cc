#include "dataset/feature_detections.h"

#include <charconv>
#include <cmath>

#include "common/input_error.h"
#include "dataset/npy_file.h"

namespace tgrsim::dataset {
namespace {

constexpr int kBoxColumns = 10;

// Checks the 10 detection columns of every row with the MOTChallenge parser (one text line per
// row, so its messages carry the row number as the line).
std::vector<MotRow> CheckBoxColumns(const std::vector<std::vector<double>>& box_columns, std::string_view file_label,
                                    int seq_length, const std::vector<int>& lines) {
  std::string text;
  int line = 0;
  for (size_t k = 0; k < box_columns.size(); ++k) {
    while (++line < lines[k]) text += "\n";  // keep the parser's line numbers equal to the file's
    for (int c = 0; c < kBoxColumns; ++c) {
      if (c > 0) text += ',';
      text += ShortestText(box_columns[k][static_cast<size_t>(c)]);
    }
    text += '\n';
  }
  return ParseMotText(text, file_label, MotFileKind::kDetection, seq_length);
}

}  // namespace

std::vector<FeatureDetection> ParseFeatureNpy(std::string_view bytes, std::string_view file_label, int seq_length) {
  const NpyMatrix matrix = ParseNpy(bytes, file_label);
  if (matrix.rows > 0 && matrix.cols <= kBoxColumns) {
    throw InputError(std::string(file_label) + ": rows have " + std::to_string(matrix.cols) +
                     " columns; deep_sort's layout has the 10 detection columns and then the feature");
  }
  std::vector<std::vector<double>> boxes(static_cast<size_t>(matrix.rows));
  std::vector<int> lines(static_cast<size_t>(matrix.rows));
  for (int64_t r = 0; r < matrix.rows; ++r) {
    for (int c = 0; c < kBoxColumns; ++c) boxes[static_cast<size_t>(r)].push_back(matrix.At(r, c));
    lines[static_cast<size_t>(r)] = static_cast<int>(r + 1);
  }
  const std::vector<MotRow> rows = CheckBoxColumns(boxes, file_label, seq_length, lines);
  std::vector<FeatureDetection> out(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    out[r].row = rows[r];
    out[r].feature.resize(static_cast<size_t>(matrix.cols - kBoxColumns));
    for (int64_t c = kBoxColumns; c < matrix.cols; ++c) {
      const double value = matrix.At(static_cast<int64_t>(r), c);
      if (!std::isfinite(value)) {
        throw InputError(LocatedMessage(file_label, static_cast<int>(r + 1),
                                        "feature value " + std::to_string(c - kBoxColumns + 1) + " is " + ShortestText(value)));
      }
      out[r].feature[static_cast<size_t>(c - kBoxColumns)] = static_cast<float>(value);
    }
  }
  return out;
}

std::vector<FeatureDetection> ParseFeatureText(std::string_view text, std::string_view file_label, int seq_length) {
  std::vector<std::vector<double>> boxes;
  std::vector<std::vector<float>> features;
  std::vector<int> lines;
  size_t expected_columns = 0;
  int line_number = 0;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = TrimSpaces(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> values;
    size_t at = 0;
    while (at < line.size()) {
      while (at < line.size() && (line[at] == ',' || line[at] == ' ' || line[at] == '\t')) ++at;
      if (at >= line.size()) break;
      size_t stop = at;
      while (stop < line.size() && line[stop] != ',' && line[stop] != ' ' && line[stop] != '\t') ++stop;
      const std::string_view field = line.substr(at, stop - at);
      double value = 0.0;
      const auto [ptr, error] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (error != std::errc() || ptr != field.data() + field.size() || !std::isfinite(value)) {
        const std::string shown = field.size() > 40 ? std::string(field.substr(0, 40)) + "..." : std::string(field);
        throw InputError(LocatedMessage(
            file_label, line_number, "column " + std::to_string(values.size() + 1) + " is '" + shown + "', not a finite number"));
      }
      values.push_back(value);
      at = stop;
    }
    if (values.size() <= static_cast<size_t>(kBoxColumns)) {
      throw InputError(LocatedMessage(
          file_label, line_number,
          std::to_string(values.size()) + " columns; deep_sort's layout has the 10 detection columns and then the feature"));
    }
    if (expected_columns == 0) expected_columns = values.size();
    if (values.size() != expected_columns) {
      throw InputError(LocatedMessage(file_label, line_number,
                                      std::to_string(values.size()) + " columns, the first row has " +
                                          std::to_string(expected_columns) + " (every feature must have one dimension)"));
    }
    boxes.emplace_back(values.begin(), values.begin() + kBoxColumns);
    features.emplace_back(values.begin() + kBoxColumns, values.end());
    lines.push_back(line_number);
  }
  const std::vector<MotRow> rows = CheckBoxColumns(boxes, file_label, seq_length, lines);
  std::vector<FeatureDetection> out(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) out[r] = {rows[r], std::move(features[r])};
  return out;
}

std::vector<FeatureDetection> ReadFeatureDetections(const std::filesystem::path& path, int seq_length) {
  const std::string bytes = ReadTextFile(path);
  if (path.extension() == ".npy") return ParseFeatureNpy(bytes, path.string(), seq_length);
  return ParseFeatureText(bytes, path.string(), seq_length);
}

std::string FormatFeatureNpy(const std::vector<FeatureDetection>& detections) {
  NpyMatrix matrix;
  matrix.rows = static_cast<int64_t>(detections.size());
  const size_t dimension = detections.empty() ? 0 : detections.front().feature.size();
  matrix.cols = kBoxColumns + static_cast<int64_t>(dimension);
  matrix.values.reserve(static_cast<size_t>(matrix.rows * matrix.cols));
  for (const FeatureDetection& d : detections) {
    if (d.feature.size() != dimension) {
      throw std::invalid_argument("FormatFeatureNpy: features of dimension " + std::to_string(d.feature.size()) + " and " +
                                  std::to_string(dimension));
    }
    const MotRow& r = d.row;
    for (const double v :
         {static_cast<double>(r.frame_index), -1.0, r.x, r.y, r.width, r.height, r.confidence, -1.0, -1.0, -1.0}) {
      matrix.values.push_back(v);
    }
    matrix.values.insert(matrix.values.end(), d.feature.begin(), d.feature.end());
  }
  return FormatNpy(matrix);
}

}  // namespace tgrsim::dataset
