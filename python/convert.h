#pragma once

// Conversions between the Python module's values and the C++ library's: YAML trees and Python
// objects, MOTChallenge rows and numpy arrays.

#include <string>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include "dataset/mot_file.h"

namespace tgrsim::python {

namespace py = pybind11;

// Returns a YAML tree as Python values: maps as dicts (in the tree's order), sequences as lists,
// scalars as bool, int, float or str (the first YAML reads them as; "~" and null as None).
py::object ToPython(const YAML::Node& node);

// Returns a Python value (dict, list, tuple, str, bool, int, float, None) as a YAML tree; throws
// InputError naming `what` for anything else.
YAML::Node ToYaml(const py::handle& value, const std::string& what);

// Returns MOTChallenge rows from a path (str or os.PathLike: the file is read) or from a 2-D
// numpy array of numbers with one row per box in the file's column order (checked as a file's
// rows are: label names the array in messages, its rows counted from 1 as lines). Throws
// InputError for a missing file, a bad value, or an array of another type or shape.
std::vector<dataset::MotRow> MotRowsOf(const py::handle& source, std::string_view label, dataset::MotFileKind kind,
                                       int seq_length);

// Returns whether a value is a path (str or os.PathLike).
bool IsPath(const py::handle& value);

// Returns rows as a float64 array in the file's columns: ground truth (N, 9) frame, id, left, top,
// width, height, consider flag, class, visibility; tracker output (N, 10) frame, id, left, top,
// width, height, confidence, -1, -1, -1 (MOTChallenge's unused world coordinates).
py::array_t<double> MotArray(const std::vector<dataset::MotRow>& rows, dataset::MotFileKind kind);

}  // namespace tgrsim::python
