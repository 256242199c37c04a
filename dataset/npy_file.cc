#include "dataset/npy_file.h"

#include <bit>
#include <cstring>
#include <limits>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy reader copies little-endian values as they are");

constexpr std::string_view kMagic("\x93NUMPY", 6);

// The value of `key` in the header dict's text ("{'descr': '<f8', 'fortran_order': False,
// 'shape': (3, 4), }"), up to the next top-level comma or the closing brace.
std::string_view DictValue(std::string_view header, std::string_view key) {
  for (const char quote : {'\'', '"'}) {
    const std::string quoted = std::string(1, quote) + std::string(key) + std::string(1, quote);
    size_t at = header.find(quoted);
    if (at == std::string_view::npos) continue;
    at = header.find(':', at + quoted.size());
    if (at == std::string_view::npos) return {};
    size_t end = at + 1;
    int depth = 0;
    while (end < header.size()) {
      const char c = header[end];
      if (c == '(' || c == '[') ++depth;
      if (c == ')' || c == ']') --depth;
      if (depth == 0 && (c == ',' || c == '}')) break;
      ++end;
    }
    return TrimSpaces(header.substr(at + 1, end - at - 1));
  }
  return {};
}

struct Dtype {
  char kind{'f'};  // f or i
  int bytes{8};
};

int64_t ReadUnsigned(const unsigned char* p, int bytes) {
  int64_t value = 0;
  for (int k = bytes - 1; k >= 0; --k) value = (value << 8) | p[k];
  return value;
}

}  // namespace

NpyMatrix ParseNpy(std::string_view bytes, std::string_view file_label) {
  const std::string label(file_label);
  auto fail = [&](const std::string& what) { return InputError(label + ": not a readable .npy file: " + what); };
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic) throw fail("it does not start with \\x93NUMPY");
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data());
  const int major = raw[6];
  if (major < 1 || major > 3) throw fail("format version " + std::to_string(major) + " (1, 2 or 3 are read)");
  const int length_bytes = major == 1 ? 2 : 4;
  const size_t prefix = 8 + static_cast<size_t>(length_bytes);
  if (bytes.size() < prefix) throw fail("the header is cut off");
  const auto header_length = static_cast<size_t>(ReadUnsigned(raw + 8, length_bytes));
  if (bytes.size() < prefix + header_length) throw fail("the header is cut off");
  const std::string_view header = bytes.substr(prefix, header_length);

  const std::string_view descr = DictValue(header, "descr");
  Dtype dtype;
  if (descr == "'<f8'" || descr == "\"<f8\"") {
    dtype = {'f', 8};
  } else if (descr == "'<f4'" || descr == "\"<f4\"") {
    dtype = {'f', 4};
  } else if (descr == "'<i8'" || descr == "\"<i8\"") {
    dtype = {'i', 8};
  } else if (descr == "'<i4'" || descr == "\"<i4\"") {
    dtype = {'i', 4};
  } else {
    throw fail("dtype " + std::string(descr.empty() ? "(missing)" : descr) +
               " is not one of '<f8', '<f4', '<i8', '<i4' (little-endian numbers)");
  }
  const std::string_view order = DictValue(header, "fortran_order");
  if (order != "False" && order != "True") throw fail("fortran_order is " + std::string(order.empty() ? "(missing)" : order));
  const bool fortran = order == "True";

  std::string_view shape = DictValue(header, "shape");
  if (shape.size() < 2 || shape.front() != '(' || shape.back() != ')') {
    throw fail("shape " + std::string(shape.empty() ? "(missing)" : shape) + " is not a tuple");
  }
  shape = shape.substr(1, shape.size() - 2);
  std::vector<int64_t> dims;
  while (!TrimSpaces(shape).empty()) {
    const size_t comma = shape.find(',');
    const std::string_view item = TrimSpaces(shape.substr(0, comma));
    if (item.empty() || item.find_first_not_of("0123456789") != std::string_view::npos) {
      throw fail("shape entry '" + std::string(item) + "' is not a size");
    }
    if (item.size() > 12) throw fail("shape entry " + std::string(item) + " is more than the 12 digits a size may have here");
    dims.push_back(std::stoll(std::string(item)));
    if (comma == std::string_view::npos) break;
    shape = shape.substr(comma + 1);
  }
  NpyMatrix matrix;
  if (dims.size() == 2) {
    matrix.rows = dims[0];
    matrix.cols = dims[1];
  } else if (dims.size() == 1) {
    matrix.rows = dims[0] == 0 ? 0 : 1;
    matrix.cols = dims[0];
  } else {
    throw fail(std::to_string(dims.size()) + " dimensions (a table has 2)");
  }
  const size_t data_start = prefix + header_length;
  const size_t available = bytes.size() - data_start;
  // compared before multiplying: a shape of two 12-digit sizes would overflow
  if (matrix.cols != 0 && static_cast<size_t>(matrix.rows) > available / static_cast<size_t>(matrix.cols)) {
    throw fail("shape (" + std::to_string(matrix.rows) + ", " + std::to_string(matrix.cols) + ") needs more data than the file's " +
               std::to_string(available) + " bytes");
  }
  const size_t count = static_cast<size_t>(matrix.rows) * static_cast<size_t>(matrix.cols);
  if (count * static_cast<size_t>(dtype.bytes) != available) {
    throw fail("shape (" + std::to_string(matrix.rows) + ", " + std::to_string(matrix.cols) + ") of " +
               std::to_string(dtype.bytes) + "-byte values needs " + std::to_string(count * static_cast<size_t>(dtype.bytes)) +
               " data bytes, the file has " + std::to_string(available));
  }
  matrix.values.resize(count);
  const char* data = bytes.data() + data_start;
  for (size_t k = 0; k < count; ++k) {
    // element k of the file; in Fortran order it is (k % rows, k / rows)
    const size_t target = fortran && matrix.rows > 0 ? (k % static_cast<size_t>(matrix.rows)) * static_cast<size_t>(matrix.cols) +
                                                           k / static_cast<size_t>(matrix.rows)
                                                     : k;
    const char* p = data + k * static_cast<size_t>(dtype.bytes);
    double value = 0.0;
    if (dtype.kind == 'f' && dtype.bytes == 8) {
      std::memcpy(&value, p, 8);
    } else if (dtype.kind == 'f') {
      float narrow = 0.0f;
      std::memcpy(&narrow, p, 4);
      value = narrow;
    } else if (dtype.bytes == 8) {
      int64_t wide = 0;
      std::memcpy(&wide, p, 8);
      value = static_cast<double>(wide);
    } else {
      int32_t narrow = 0;
      std::memcpy(&narrow, p, 4);
      value = narrow;
    }
    matrix.values[target] = value;
  }
  return matrix;
}

NpyMatrix ReadNpyFile(const std::filesystem::path& path) { return ParseNpy(ReadTextFile(path), path.string()); }

std::string FormatNpy(const NpyMatrix& matrix) {
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(matrix.rows) + ", " +
                       std::to_string(matrix.cols) + "), }";
  // magic (6) + version (2) + length (2) + header + padding + '\n' is a multiple of 64
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out(kMagic);
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xff));
  out += header;
  const size_t data_start = out.size();
  out.resize(data_start + 8 * matrix.values.size());
  std::memcpy(out.data() + data_start, matrix.values.data(), 8 * matrix.values.size());
  return out;
}

}  // namespace tgrsim::dataset
