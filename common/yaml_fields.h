#pragma once

// The strict YAML reader and the writer behind every YAML file the project reads: scenario files
// (harness/scenario.h), tracking configs (harness/tracking_config.h) and camera.yaml
// (camera_model/camera_intrinsics.h). A config's fields are named once, in a Visit function that
// both a YamlReader and a YamlWriter walk, so a written file reads back to the same values. Each
// field's line is taken from yaml-cpp's marks as it is read; a validator that throws a FieldError
// (common/input_error.h) naming the field gets that line in its message.

#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "common/field_visitor.h"
#include "common/input_error.h"
#include "common/name_table.h"

namespace tgrsim {

// Reads the fields a Visit function names (VisitScenario, VisitTracking, VisitCameraFile) from a
// YAML tree, strictly: unknown or repeated keys, wrong types and bad values throw InputError naming
// the file, the line and the key path. Visit functions call Value / Choice / Section / List /
// TextList / OnRead; Require names keys that must be present.
class YamlReader {
 public:
  // `what` names the file's kind for the message when the root is not a map ("a scenario").
  YamlReader(const YAML::Node& root, std::string label, std::string_view what = "a scenario") : label_(std::move(label)) {
    if (!root.IsMap()) {
      throw InputError(LocatedMessage(label_, root.Mark().line + 1, "expected a YAML map (" + std::string(what) + ")"));
    }
    Enter(root, "");
  }

  // Throws for keys of the top level that no field names.
  void Finish() { Leave(); }

  // Returns the line of the key that was read into `field` (by its address), if one was.
  std::optional<int> LineOfField(const void* field) const {
    const auto found = field_lines_.find(field);
    if (found == field_lines_.end()) return std::nullopt;
    return found->second;
  }

  // Gives `field` the line `line` unless a key was read into it: a validator's message about a
  // value the file left out then points at the map that should have had it.
  void DefaultLine(const void* field, int line) { field_lines_.emplace(field, line); }

  // Returns the line where a key path (or an alias, or "section: key") appears in a message, for
  // validators that throw a plain InputError naming the key in their text.
  std::optional<int> LineOf(const std::string& message) const {
    size_t best_pos = std::string::npos;
    size_t best_len = 0;
    int best_line = 0;
    for (const auto& [path, line] : lines_) {
      const size_t pos = message.find(path);
      if (pos == std::string::npos) continue;
      if (pos < best_pos || (pos == best_pos && path.size() > best_len)) {
        best_pos = pos;
        best_len = path.size();
        best_line = line;
      }
    }
    if (best_pos == std::string::npos) return std::nullopt;
    return best_line;
  }

  template <class T>
  void Value(const char* key, T& value, const std::string& alias = {}) {
    const YAML::Node node = Child(key);
    if (!node) return;
    const int line = node.Mark().line + 1;
    Record(Path(key), line);
    if (!alias.empty()) Record(alias, line);
    field_lines_[&value] = line;
    Convert(node, Path(key), value);
  }

  // A key given one value or a list of them (a sweep); an empty list is refused.
  template <class T>
  void Sweep(const char* key, std::vector<T>& values) {
    const YAML::Node node = Child(key);
    if (!node) return;
    Record(Path(key), node.Mark().line + 1);
    values.clear();
    if (!node.IsSequence()) {
      Convert(node, Path(key), values.emplace_back());
      return;
    }
    if (node.size() == 0) throw Error(node, Path(key) + " is a sweep with no values");
    for (size_t k = 0; k < node.size(); ++k) {
      Convert(node[k], Path(key) + "[" + std::to_string(k) + "]", values.emplace_back());
    }
  }

  // The line of the map being read (for messages about it as a whole).
  int Line() const { return frames_.back().node.Mark().line + 1; }

  // Throws "missing key" (at the line of the current map) for the first key of `keys` not given.
  void Require(std::initializer_list<const char*> keys) const {
    const Frame& frame = frames_.back();
    for (const char* key : keys) {
      if (!frame.node[key]) {
        throw Error(frame.node, "missing key '" + (frame.path.empty() ? std::string(key) : frame.path + "." + key) + "'");
      }
    }
  }

  // A key whose value is one of `names`; `index` becomes its place in the list (a list index,
  // such as an outfit's, never an enum: enums go through their name tables).
  void Choice(const char* key, int& index, const std::vector<std::string>& names) {
    std::string name = names.at(static_cast<size_t>(index));
    Choice(key, name, names);
    for (size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) index = static_cast<int>(k);
    }
    if (const auto line = LineOfField(&name)) field_lines_[&index] = *line;
  }
  void Choice(const char* key, std::string& name, const std::vector<std::string>& names) {
    const YAML::Node node = Child(key);
    if (!node) return;
    Record(Path(key), node.Mark().line + 1);
    field_lines_[&name] = node.Mark().line + 1;
    std::string text;
    Convert(node, Path(key), text);
    for (const std::string& n : names) {
      if (n == text) {
        name = text;
        return;
      }
    }
    std::string allowed;
    for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
    throw Error(node, Path(key) + " must be one of " + allowed + ", got '" + text + "'");
  }
  // An enum key, spelled as its name table (NamesOf) has it.
  template <class E>
  requires std::is_enum_v<E>
  void Choice(const char* key, E& value) {
    const auto& table = NamesOf(value);
    std::string name = table.Name(value);
    Choice(key, name, table.Names());
    value = *table.Find(name);
    if (const auto line = LineOfField(&name)) field_lines_[&value] = *line;
  }

  void Section(const char* key, const std::function<void()>& body) {
    const YAML::Node node = Child(key);
    if (!node) return;
    Record(Path(key), node.Mark().line + 1);
    if (!node.IsMap()) throw Error(node, Path(key) + " must be a map of keys");
    Enter(node, Path(key));
    body();
    Leave();
  }

  template <class T, class F>
  void List(const char* key, std::vector<T>& items, F body) {
    const YAML::Node node = Child(key);
    if (!node) return;
    Record(Path(key), node.Mark().line + 1);
    if (!node.IsSequence()) throw Error(node, Path(key) + " must be a list");
    items.clear();
    items.reserve(node.size());  // read in place: the fields keep the addresses their lines are kept by
    const std::string base = Path(key);
    for (size_t k = 0; k < node.size(); ++k) {
      const YAML::Node element = node[k];
      const std::string path = base + "[" + std::to_string(k) + "]";
      if (!element.IsMap()) throw Error(element, path + " must be a map of keys");
      T& item = items.emplace_back();
      Enter(element, path);
      const std::string alias = body(item, k);
      Record(alias, element.Mark().line + 1);
      Record(path, element.Mark().line + 1);
      Leave();
    }
  }

  // A list of texts, each turned into an item by `parse` (which throws InputError for a bad one);
  // `what` says what an item looks like, for messages ("a criterion such as 'HOTA >= 0.6'").
  template <class T, class Parse, class Text>
  void TextList(const char* key, std::vector<T>& items, Parse parse, Text /*text*/, const std::string& what) {
    const YAML::Node node = Child(key);
    if (!node) return;
    Record(Path(key), node.Mark().line + 1);
    if (!node.IsSequence()) throw Error(node, Path(key) + " must be a list, each " + what);
    items.clear();
    for (size_t k = 0; k < node.size(); ++k) {
      const YAML::Node element = node[k];
      const std::string path = Path(key) + "[" + std::to_string(k) + "]";
      Record(path, element.Mark().line + 1);
      if (!element.IsScalar()) throw Error(element, path + " must be " + what);
      try {
        items.push_back(parse(element.Scalar()));
      } catch (const InputError& error) {
        throw Error(element, path + ": " + error.what());
      }
    }
  }

  // Runs `apply` while reading (presets: a tracker type sets the defaults its other keys change).
  void OnRead(const std::function<void()>& apply) { apply(); }

  const std::string& label() const { return label_; }

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
    std::set<std::string> known;
  };

  InputError Error(const YAML::Node& node, const std::string& message) const {
    return InputError(LocatedMessage(label_, node.Mark().line + 1, message));
  }

  std::string Path(const char* key) const {
    return frames_.back().path.empty() ? std::string(key) : frames_.back().path + "." + key;
  }

  void Record(const std::string& path, int line) {
    if (path.empty()) return;
    lines_.emplace(path, line);
    const size_t dot = path.rfind('.');
    if (dot != std::string::npos) lines_.emplace(path.substr(0, dot) + ": " + path.substr(dot + 1), line);
  }

  YAML::Node Child(const char* key) {
    Frame& frame = frames_.back();
    frame.known.insert(key);
    return frame.node[key];
  }

  void Enter(const YAML::Node& node, const std::string& path) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) throw Error(entry.first, "keys must be plain words");
      const std::string key = entry.first.Scalar();
      if (!seen.insert(key).second) {
        throw Error(entry.first, "key '" + (path.empty() ? key : path + "." + key) + "' is given twice");
      }
    }
    frames_.push_back({node, path, {}});
  }

  void Leave() {
    const Frame frame = frames_.back();
    frames_.pop_back();
    for (const auto& entry : frame.node) {
      const std::string key = entry.first.Scalar();
      if (frame.known.count(key) == 0) {
        throw Error(entry.first, "unknown key '" + (frame.path.empty() ? key : frame.path + "." + key) + "'");
      }
    }
  }

  void Convert(const YAML::Node& node, const std::string& path, double& value) const {
    if (!node.IsScalar()) throw Error(node, path + " must be a number");
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      throw Error(node, path + " must be a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) throw Error(node, path + " must be finite, got '" + node.Scalar() + "'");
  }
  void Convert(const YAML::Node& node, const std::string& path, float& value) const {
    double wide = 0.0;
    Convert(node, path, wide);
    value = static_cast<float>(wide);
  }
  void Convert(const YAML::Node& node, const std::string& path, int& value) const {
    if (!node.IsScalar()) throw Error(node, path + " must be a whole number");
    try {
      value = node.as<int>();
    } catch (const YAML::Exception&) {
      throw Error(node, path + " must be a whole number, got '" + node.Scalar() + "'");
    }
  }
  void Convert(const YAML::Node& node, const std::string& path, uint64_t& value) const {
    if (!node.IsScalar() || node.Scalar().empty() || node.Scalar()[0] == '-') {
      throw Error(node, path + " must be a whole number >= 0, got '" + (node.IsScalar() ? node.Scalar() : "") + "'");
    }
    try {
      value = node.as<uint64_t>();
    } catch (const YAML::Exception&) {
      throw Error(node, path + " must be a whole number >= 0, got '" + node.Scalar() + "'");
    }
  }
  void Convert(const YAML::Node& node, const std::string& path, bool& value) const {
    if (!node.IsScalar()) throw Error(node, path + " must be true or false");
    try {
      value = node.as<bool>();
    } catch (const YAML::Exception&) {
      throw Error(node, path + " must be true or false, got '" + node.Scalar() + "'");
    }
  }
  void Convert(const YAML::Node& node, const std::string& path, std::string& value) const {
    if (!node.IsScalar()) throw Error(node, path + " must be text");
    value = node.Scalar();
  }
  template <class Vector>
  void ConvertVector(const YAML::Node& node, const std::string& path, Vector& value, int n) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
      throw Error(node, path + " must be a list of " + std::to_string(n) + " numbers");
    }
    for (int k = 0; k < n; ++k) {
      double x = 0.0;
      Convert(node[static_cast<size_t>(k)], path + "[" + std::to_string(k) + "]", x);
      value[k] = static_cast<typename std::decay_t<decltype(value[0])>>(x);
    }
  }
  void Convert(const YAML::Node& node, const std::string& path, Eigen::Vector2d& value) const {
    ConvertVector(node, path, value, 2);
  }
  void Convert(const YAML::Node& node, const std::string& path, Eigen::Vector3d& value) const {
    ConvertVector(node, path, value, 3);
  }
  void Convert(const YAML::Node& node, const std::string& path, Eigen::Vector3f& value) const {
    ConvertVector(node, path, value, 3);
  }
  template <size_t N>
  void Convert(const YAML::Node& node, const std::string& path, std::array<double, N>& value) const {
    ConvertVector(node, path, value, static_cast<int>(N));
  }

  std::string label_;
  std::vector<Frame> frames_;
  std::map<std::string, int> lines_;        // key path, alias or "section: key" -> line
  std::map<const void*, int> field_lines_;  // address of a field read -> line of its key
};

// Writes the fields a Visit function names as YAML (every value spelled out).
class YamlWriter {
 public:
  YamlWriter() { out_ << YAML::BeginMap; }
  std::string Finish() {
    out_ << YAML::EndMap;
    return std::string(out_.c_str()) + "\n";
  }

  void Value(const char* key, double value, const std::string& = {}) { out_ << YAML::Key << key << YAML::Value << Number(value); }
  void Value(const char* key, float value, const std::string& = {}) { Value(key, static_cast<double>(value)); }
  void Value(const char* key, int value, const std::string& = {}) { out_ << YAML::Key << key << YAML::Value << value; }
  void Value(const char* key, uint64_t value, const std::string& = {}) { out_ << YAML::Key << key << YAML::Value << value; }
  void Value(const char* key, bool value, const std::string& = {}) {
    out_ << YAML::Key << key << YAML::Value << (value ? "true" : "false");
  }
  void Value(const char* key, const std::string& value, const std::string& = {}) {
    out_ << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
  }
  template <class Vector>
  void Value(const char* key, const Vector& value, const std::string& = {}) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < static_cast<int>(value.size()); ++k) out_ << Number(static_cast<double>(value[k]));
    out_ << YAML::EndSeq;
  }
  void Choice(const char* key, int index, const std::vector<std::string>& names) {
    out_ << YAML::Key << key << YAML::Value << names.at(static_cast<size_t>(index));
  }
  void Choice(const char* key, const std::string& name, const std::vector<std::string>&) {
    out_ << YAML::Key << key << YAML::Value << name;
  }
  template <class E>
  requires std::is_enum_v<E>
  void Choice(const char* key, E value) { out_ << YAML::Key << key << YAML::Value << NamesOf(value).Name(value); }
  void Section(const char* key, const std::function<void()>& body) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    body();
    out_ << YAML::EndMap;
  }
  template <class T, class F>
  void List(const char* key, std::vector<T>& items, F body) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (size_t k = 0; k < items.size(); ++k) {
      out_ << YAML::BeginMap;
      body(items[k], k);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void OnRead(const std::function<void()>&) {}
  void Require(std::initializer_list<const char*>) const {}
  template <class T, class Parse, class Text>
  void TextList(const char* key, const std::vector<T>& items, Parse /*parse*/, Text text, const std::string& /*what*/) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const T& item : items) out_ << YAML::DoubleQuoted << text(item);
    out_ << YAML::EndSeq;
  }

 private:
  // Numbers as their shortest round-trip text, so that a written scenario reads back exactly.
  std::string Number(double value) { return ShortestText(value); }

  YAML::Emitter out_;
};

// A FieldVisitor over a YamlReader or a YamlWriter: the keys a module's config visits through the
// interface (tracker and detection-source configs) read and written like the rest of the file.
template <class V>
class VisitorOf final : public FieldVisitor {
 public:
  explicit VisitorOf(V& v) : v_(v) {}
  void Value(const char* key, double& value) override { v_.Value(key, value); }
  void Value(const char* key, int& value) override { v_.Value(key, value); }
  void Value(const char* key, uint64_t& value) override { v_.Value(key, value); }
  void Value(const char* key, bool& value) override { v_.Value(key, value); }
  void Value(const char* key, std::string& value) override { v_.Value(key, value); }
  void Choice(const char* key, std::string& name, const std::vector<std::string>& names) override { v_.Choice(key, name, names); }
  void Section(const char* key, const std::function<void()>& body) override { v_.Section(key, body); }

 private:
  V& v_;
};

// Loads text that must hold one YAML document (an empty file is an empty map: every default);
// throws InputError naming label and line.
YAML::Node LoadOneYamlDocument(std::string_view text, const std::string& label);

// Runs a ValidateOrThrow and re-throws its message located at the line of the key it is about: the
// field a FieldError names, else a key path the message names.
template <class F>
void ValidateAtKeyLine(const YamlReader& reader, F validate) {
  try {
    validate();
  } catch (const FieldError& error) {
    std::optional<int> line = reader.LineOfField(error.field());
    if (!line) line = reader.LineOf(error.what());
    if (line) throw InputError(LocatedMessage(reader.label(), *line, error.what()));
    throw InputError(reader.label() + ": " + error.what());
  } catch (const InputError& error) {
    const std::optional<int> line = reader.LineOf(error.what());
    if (line) throw InputError(LocatedMessage(reader.label(), *line, error.what()));
    throw InputError(reader.label() + ": " + error.what());
  }
}

}  // namespace tgrsim
