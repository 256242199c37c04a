#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tgrsim::dataset {

// A 2-D array of numbers, row-major, as NumPy's .npy files hold detections with their features
// (deep_sort's generate_detections writes one such array per sequence).
struct NpyMatrix {
  int64_t rows{0};
  int64_t cols{0};
  std::vector<double> values;  // rows * cols, row after row

  double At(int64_t row, int64_t col) const { return values[static_cast<size_t>(row * cols + col)]; }
};

// Parses the bytes of a .npy file (format versions 1-3): little-endian float32 / float64 / int32 /
// int64 arrays with one or two dimensions (a 1-D array of length 0 is an empty table, other 1-D
// arrays one row), C or Fortran order. Throws InputError naming file_label and what is wrong (bad
// magic, a header that does not parse, an unsupported dtype, a size that does not match the data).
NpyMatrix ParseNpy(std::string_view bytes, std::string_view file_label);

// Reads and parses a .npy file (see ParseNpy).
NpyMatrix ReadNpyFile(const std::filesystem::path& path);

// Returns the bytes of a .npy file (version 1.0, '<f8', C order) holding the matrix, which
// numpy.load reads back exactly.
std::string FormatNpy(const NpyMatrix& matrix);

}  // namespace tgrsim::dataset
