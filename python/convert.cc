#include "python/convert.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "common/input_error.h"

namespace tgrsim::python {

namespace {

// A scalar as the first of null, bool, int, float it reads as (YAML 1.2 core spellings), else str.
py::object ScalarToPython(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);  // quoted: always a string
  if (text == "~" || text == "null" || text == "Null" || text == "NULL" || text.empty()) return py::none();
  if (text == "true" || text == "True" || text == "TRUE") return py::bool_(true);
  if (text == "false" || text == "False" || text == "FALSE") return py::bool_(false);
  long long integer = 0;
  const char* end = text.data() + text.size();
  if (auto [ptr, ec] = std::from_chars(text.data(), end, integer); ec == std::errc() && ptr == end) return py::int_(integer);
  double real = 0.0;
  if (auto [ptr, ec] = std::from_chars(text.data(), end, real); ec == std::errc() && ptr == end) return py::float_(real);
  if (text == ".inf" || text == "+.inf") return py::float_(HUGE_VAL);
  if (text == "-.inf") return py::float_(-HUGE_VAL);
  if (text == ".nan") return py::float_(std::nan(""));
  return py::str(text);
}

}  // namespace

py::object ToPython(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict dict;
      for (const auto& entry : node) dict[ToPython(entry.first)] = ToPython(entry.second);
      return dict;
    }
    case YAML::NodeType::Sequence: {
      py::list list;
      for (const auto& item : node) list.append(ToPython(item));
      return list;
    }
    case YAML::NodeType::Scalar: return ScalarToPython(node);
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return py::none();
  }
  return py::none();
}

YAML::Node ToYaml(const py::handle& value, const std::string& what) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) {
    const double number = value.cast<double>();
    if (!std::isfinite(number)) throw InputError(what + ": " + ShortestText(number) + " is not a finite number");
    return YAML::Node(ShortestText(number));
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw InputError(what + ": keys must be strings, got " + py::repr(key).cast<std::string>());
      }
      const std::string name = key.cast<std::string>();
      node[name] = ToYaml(item, what + "." + name);
    }
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node node(YAML::NodeType::Sequence);
    int index = 0;
    for (const auto& item : value) node.push_back(ToYaml(item, what + "[" + std::to_string(index++) + "]"));
    return node;
  }
  throw InputError(what + ": cannot be a YAML value: " + py::repr(value).cast<std::string>() + " (" +
                   py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

bool IsPath(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return true;
  const py::object path_like = py::module_::import("os").attr("PathLike");
  return py::isinstance(value, path_like);
}

std::vector<dataset::MotRow> MotRowsOf(const py::handle& source, std::string_view label, dataset::MotFileKind kind,
                                       int seq_length) {
  if (IsPath(source)) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>();
    return dataset::ReadMotFile(path, kind, seq_length);
  }
  if (!py::isinstance<py::array>(source)) {
    throw InputError(std::string(label) + ": a path or a numpy array of MOTChallenge rows, got " +
                     py::str(source.get_type().attr("__name__")).cast<std::string>());
  }
  const py::array array = py::reinterpret_borrow<py::array>(source);
  const char kind_char = array.dtype().kind();
  if (kind_char != 'f' && kind_char != 'i' && kind_char != 'u') {
    throw InputError(std::string(label) + ": a numpy array of numbers, got dtype " + py::str(array.dtype()).cast<std::string>());
  }
  if (array.ndim() != 2 && !(array.ndim() == 1 && array.shape(0) == 0)) {
    throw InputError(std::string(label) + ": a 2-D array (one row per box), got " + std::to_string(array.ndim()) + " dimensions");
  }
  // the rows as a file's text, every number spelled so that it reads back to the same double, so
  // that the file's checks (columns, NaN, integral frames and ids, ...) apply with rows as lines
  const py::array_t<double, py::array::c_style | py::array::forcecast> values(array);
  const size_t rows = array.ndim() == 2 ? static_cast<size_t>(values.shape(0)) : 0;
  const size_t columns = array.ndim() == 2 ? static_cast<size_t>(values.shape(1)) : 0;
  std::string text;
  text.reserve(rows * columns * 12);
  const double* data = values.data();
  char buffer[32];
  for (size_t r = 0; r < rows; ++r) {
    for (size_t c = 0; c < columns; ++c) {
      if (c > 0) text += ',';
      const double value = data[r * columns + c];
      if (std::isnan(value)) {
        text += "nan";
      } else {
        const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
        text.append(buffer, result.ptr);
      }
    }
    text += '\n';
  }
  return dataset::ParseMotText(text, std::string(label) + " (array; rows counted from 1)", kind, seq_length);
}

py::array_t<double> MotArray(const std::vector<dataset::MotRow>& rows, dataset::MotFileKind kind) {
  const bool truth = kind == dataset::MotFileKind::kGroundTruth;
  const size_t columns = truth ? 9 : 10;
  py::array_t<double> array({rows.size(), columns});
  double* out = array.mutable_data();
  for (const dataset::MotRow& row : rows) {
    const double common[6] = {double(row.frame_index), double(row.id), row.x, row.y, row.width, row.height};
    out = std::copy(std::begin(common), std::end(common), out);
    if (truth) {
      *out++ = row.zero_marked;
      *out++ = row.class_id;
      *out++ = row.visibility;
    } else {
      *out++ = row.confidence;
      *out++ = -1.0;
      *out++ = -1.0;
      *out++ = -1.0;
    }
  }
  return array;
}

}  // namespace tgrsim::python
