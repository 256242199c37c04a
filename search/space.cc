#include "search/space.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/fingerprint.h"
#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace tgrsim::search {
namespace {

// A key path's parts: "script.actions[0].start_s" -> {"script"}, {"actions", 0}, {"start_s"}.
struct PathPart {
  std::string key;  // empty: an index into the list the previous part named
  int index{-1};
};

std::vector<PathPart> SplitKeyPath(const std::string& path) {
  std::vector<PathPart> parts;
  size_t k = 0;
  auto bad = [&](const std::string& why) { return InputError("key path '" + path + "': " + why); };
  if (path.empty()) throw bad("empty");
  while (k < path.size()) {
    if (path[k] == '[') {
      const size_t close = path.find(']', k);
      if (close == std::string::npos || close == k + 1) throw bad("an index must look like [0]");
      const std::string digits = path.substr(k + 1, close - k - 1);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) {
        throw bad("an index must be a whole number, got [" + digits + "]");
      }
      if (parts.empty()) throw bad("it starts with an index");
      parts.push_back({"", std::stoi(digits)});
      k = close + 1;
      if (k < path.size() && path[k] == '.') ++k;
      continue;
    }
    const size_t end = path.find_first_of(".[", k);
    const std::string key = path.substr(k, end == std::string::npos ? std::string::npos : end - k);
    if (key.empty()) throw bad("an empty part");
    parts.push_back({key, -1});
    if (end == std::string::npos) break;
    k = path[end] == '.' ? end + 1 : end;
    if (path[end] == '.' && k == path.size()) throw bad("it ends with a dot");
  }
  return parts;
}

// A map's keys may be given in any order: find one by its text.
YAML::Node Child(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& entry : map) {
    if (entry.first.as<std::string>() == key) return entry.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// Deep merge: maps key by key, anything else replaced.
void Merge(YAML::Node target, const YAML::Node& patch) {
  for (const auto& entry : patch) {
    const std::string key = entry.first.as<std::string>();
    YAML::Node existing = Child(target, key);
    if (existing.IsDefined() && existing.IsMap() && entry.second.IsMap()) {
      Merge(existing, entry.second);
    } else {
      target[key] = YAML::Clone(entry.second);
    }
  }
}

std::string Located(const SearchSpace& space, int line, const std::string& message) {
  return LocatedMessage(space.file.string(), line, message);
}

int LineOf(const YAML::Node& node) { return node.Mark().line + 1; }

void CheckKeys(const SearchSpace& space, const YAML::Node& map, const std::set<std::string>& known, const std::string& where) {
  std::vector<std::string> names(known.begin(), known.end());
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) {
      throw InputError(
          Located(space, LineOf(entry.first), "unknown key '" + key + "' in " + where + " (keys: " + JoinChoices(names) + ")"));
    }
  }
}

double Number(const SearchSpace& space, const YAML::Node& node, const std::string& what) {
  try {
    const double value = node.as<double>();
    if (std::isfinite(value)) return value;
  } catch (const YAML::Exception&) {
  }
  throw InputError(Located(space, LineOf(node), what + " must be a finite number, got '" + YAML::Dump(node) + "'"));
}

// Reads a scenario from a tree: the base's model paths are relative to the base file.
harness::Scenario ParseTree(const SearchSpace& space, const YAML::Node& tree, const std::string& label) {
  YAML::Emitter out;
  out << tree;
  harness::Scenario scenario = harness::ParseScenarioYaml(out.c_str(), label);
  tracker::OnnxEmbedderConfig& onnx = scenario.tracking.onnx;
  // absolute: a failure file written elsewhere names the same model
  if (!onnx.model.empty() && onnx.model.is_relative()) {
    onnx.model = std::filesystem::absolute(space.base_file.parent_path() / onnx.model).lexically_normal();
  }
  return scenario;
}

void ReadParameter(SearchSpace& space, const YAML::Node& node, const YAML::Node& spelled_out) {
  Parameter p;
  p.line = LineOf(node);
  if (!node.IsMap())
    throw InputError(Located(space, p.line, "a parameter must be a map such as {key: group.seed, integer: [1, 40]}"));
  CheckKeys(space, node, {"key", "uniform", "integer", "choice"}, "a parameter");
  const YAML::Node key = Child(node, "key");
  if (!key.IsDefined() || !key.IsScalar())
    throw InputError(Located(space, p.line, "a parameter needs a key (a scenario key path)"));
  p.key = key.as<std::string>();
  int kinds = 0;
  for (const char* kind : {"uniform", "integer", "choice"}) kinds += Child(node, kind).IsDefined() ? 1 : 0;
  if (kinds != 1) {
    throw InputError(
        Located(space, p.line,
                "parameter " + p.key + " needs exactly one of uniform: [low, high], integer: [low, high], choice: [values]"));
  }
  // the key must be one the scenario has: the base spelled out (every key with its value) holds it
  const YAML::Node current = FindKeyPath(spelled_out, p.key);
  if (!current.IsDefined()) {
    throw InputError(Located(space, LineOf(key),
                             "unknown key path '" + p.key + "': the base scenario " + space.base_file.string() +
                                 ", spelled out, has no such key (docs/scenarios.md lists the keys)"));
  }
  if (const YAML::Node choice = Child(node, "choice"); choice.IsDefined()) {
    p.kind = Parameter::Kind::kChoice;
    if (!choice.IsSequence() || choice.size() == 0) {
      throw InputError(Located(space, LineOf(choice), "parameter " + p.key + ": choice must be a non-empty list of values"));
    }
    for (const YAML::Node& value : choice) {
      p.choices.push_back(YAML::Clone(value));
      YAML::Emitter text;
      text << YAML::Flow << value;
      p.choice_texts.push_back(text.c_str());
    }
  } else {
    const bool integer = Child(node, "integer").IsDefined();
    p.kind = integer ? Parameter::Kind::kInteger : Parameter::Kind::kUniform;
    const YAML::Node range = Child(node, integer ? "integer" : "uniform");
    if (!range.IsSequence() || range.size() != 2) {
      throw InputError(Located(space, LineOf(range), "parameter " + p.key + ": a range must be [low, high]"));
    }
    p.low = Number(space, range[0], p.key + " low");
    p.high = Number(space, range[1], p.key + " high");
    if (integer &&
        (p.low != std::floor(p.low) || p.high != std::floor(p.high) || std::abs(p.low) > 1e9 || std::abs(p.high) > 1e9)) {
      throw InputError(Located(space, LineOf(range),
                               "parameter " + p.key + ": an integer range takes whole numbers, got [" + ShortestText(p.low) +
                                   ", " + ShortestText(p.high) + "]"));
    }
    if (!(p.low < p.high) && !(integer && p.low == p.high)) {
      throw InputError(Located(space, LineOf(range),
                               "parameter " + p.key + ": the range [" + ShortestText(p.low) + ", " + ShortestText(p.high) +
                                   "] is empty (low must be below high)"));
    }
    if (p.low == p.high) {
      throw InputError(Located(space, LineOf(range),
                               "parameter " + p.key + ": the range [" + ShortestText(p.low) + ", " + ShortestText(p.high) +
                                   "] holds one value: set it under `set` instead"));
    }
    if (!current.IsScalar()) {
      throw InputError(Located(space, LineOf(key),
                               "parameter " + p.key + " is not a number in the scenario (it holds " + YAML::Dump(current) +
                                   "): give a choice, or index into it"));
    }
  }
  for (const Parameter& other : space.parameters) {
    if (other.key == p.key) throw InputError(Located(space, LineOf(key), "parameter " + p.key + " is given twice"));
  }
  // each extreme and each choice must make a valid scenario
  std::vector<double> probes;
  if (p.kind == Parameter::Kind::kChoice) {
    for (size_t k = 0; k < p.choices.size(); ++k) probes.push_back((k + 0.5) / p.choices.size());
  } else {
    probes = {0.0, std::nextafter(1.0, 0.0)};
  }
  for (const double u : probes) {
    YAML::Node tree = YAML::Clone(space.base);
    try {
      SetKeyPath(tree, p.key, p.ValueAt(u));
      ParseTree(space, tree, "the base scenario with " + p.key + " = " + p.TextAt(u));
    } catch (const InputError& error) {
      throw InputError(
          Located(space, p.line, "parameter " + p.key + ": the value " + p.TextAt(u) + " is not valid: " + error.what()));
    }
  }
  space.parameters.push_back(std::move(p));
}

void ReadObjective(SearchSpace& space, const YAML::Node& node) {
  ObjectiveTerm term;
  term.line = LineOf(node);
  if (!node.IsMap())
    throw InputError(
        Located(space, term.line, "an objective term must be a map such as {criterion: \"HOTA >= 0.5\", scale: 0.1}"));
  CheckKeys(space, node, {"criterion", "scale"}, "an objective term");
  const YAML::Node criterion = Child(node, "criterion");
  if (!criterion.IsDefined() || !criterion.IsScalar())
    throw InputError(Located(space, term.line, "an objective term needs a criterion"));
  try {
    term.criterion = harness::ParseCriterion(criterion.as<std::string>());
  } catch (const InputError& error) {
    throw InputError(Located(space, LineOf(criterion), error.what()));
  }
  if (const YAML::Node scale = Child(node, "scale"); scale.IsDefined()) {
    term.scale = Number(space, scale, "scale");
    if (!(term.scale > 0.0))
      throw InputError(Located(space, LineOf(scale), "scale must be > 0, got " + ShortestText(term.scale)));
  }
  space.objective.push_back(term);
}

}  // namespace

const NameTable<Parameter::Kind>& NamesOf(Parameter::Kind) {
  static const NameTable<Parameter::Kind> kNames = {
      {Parameter::Kind::kUniform, "uniform"}, {Parameter::Kind::kInteger, "integer"}, {Parameter::Kind::kChoice, "choice"}};
  return kNames;
}

YAML::Node Parameter::ValueAt(double u) const {
  u = std::clamp(u, 0.0, std::nextafter(1.0, 0.0));
  switch (kind) {
    case Kind::kUniform: return YAML::Node(ShortestText(Rounded(low + u * (high - low))));
    case Kind::kInteger: {
      const double count = high - low + 1.0;
      return YAML::Node(std::to_string(static_cast<long long>(low + std::floor(u * count))));
    }
    case Kind::kChoice: break;
  }
  return YAML::Clone(choices[static_cast<size_t>(std::floor(u * choices.size()))]);
}

double Parameter::Rounded(double value) const {
  if (kind == Kind::kInteger) return std::round(value);
  if (kind != Kind::kUniform) return value;
  // to about 1e-4 of the range: short numbers in files, and still the range's extremes
  const double scale = std::pow(10.0, std::max(0.0, 4.0 - std::floor(std::log10(high - low))));
  return std::clamp(std::round(value * scale) / scale, low, high);
}

std::string Parameter::TextAt(double u) const {
  if (kind != Kind::kChoice) return ValueAt(u).as<std::string>();
  u = std::clamp(u, 0.0, std::nextafter(1.0, 0.0));
  return choice_texts[static_cast<size_t>(std::floor(u * choices.size()))];
}

int Parameter::Bins(int bins) const {
  if (kind == Kind::kChoice) return static_cast<int>(choices.size());
  if (kind == Kind::kInteger && high - low + 1.0 <= bins) return static_cast<int>(high - low + 1.0);
  return bins;
}

int Parameter::BinOf(double u, int bins) const {
  const int n = Bins(bins);
  return std::clamp(static_cast<int>(std::floor(u * n)), 0, n - 1);
}

YAML::Node FindKeyPath(const YAML::Node& root, const std::string& key) {
  YAML::Node node = root;
  for (const PathPart& part : SplitKeyPath(key)) {
    if (part.index >= 0) {
      if (!node.IsSequence() || part.index >= static_cast<int>(node.size())) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(node[static_cast<size_t>(part.index)]);  // reset: `=` would assign into the tree
    } else {
      node.reset(Child(node, part.key));
      if (!node.IsDefined()) return node;
    }
  }
  return node;
}

void SetKeyPath(YAML::Node root, const std::string& key, const YAML::Node& value) {
  const std::vector<PathPart> parts = SplitKeyPath(key);
  YAML::Node node = root;
  std::string walked;
  for (size_t k = 0; k < parts.size(); ++k) {
    const PathPart& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (part.index >= 0) {
      walked += "[" + std::to_string(part.index) + "]";
      if (!node.IsSequence() || part.index >= static_cast<int>(node.size())) {
        throw InputError("key path '" + key + "': the base scenario does not list " + walked +
                         " (a list left at its default: give it in the base scenario or under set)");
      }
      if (last) {
        node[static_cast<size_t>(part.index)] = value;
        return;
      }
      node.reset(node[static_cast<size_t>(part.index)]);
      continue;
    }
    walked += (walked.empty() ? "" : ".") + part.key;
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw InputError("key path '" + key + "': " + walked + " is not inside a map of keys");
    }
    if (last) {
      node[part.key] = value;
      return;
    }
    YAML::Node child = Child(node, part.key);
    if (!child.IsDefined()) {
      node[part.key] = YAML::Node(YAML::NodeType::Map);
      child.reset(node[part.key]);
    }
    node.reset(child);
  }
}

YAML::Node SearchSpace::TreeAt(const std::vector<double>& u) const {
  YAML::Node tree = YAML::Clone(base);
  for (size_t k = 0; k < parameters.size(); ++k) SetKeyPath(tree, parameters[k].key, parameters[k].ValueAt(u.at(k)));
  YAML::Node pass(YAML::NodeType::Sequence);
  for (const ObjectiveTerm& term : objective) pass.push_back(term.criterion.Text());
  tree["pass"] = pass;
  return tree;
}

harness::Scenario SearchSpace::ScenarioAt(const std::vector<double>& u) const {
  std::string label = "the base scenario " + base_file.string() + " at";
  for (size_t k = 0; k < parameters.size(); ++k) label += " " + parameters[k].key + "=" + parameters[k].TextAt(u.at(k));
  return ParseTree(*this, TreeAt(u), label);
}

SearchSpace ReadSearchSpace(const std::filesystem::path& path) {
  SearchSpace space;
  space.file = path;
  space.name = path.stem().string();
  const std::string text = ReadTextFile(path);
  const YAML::Node root = LoadOneYamlDocument(text, path.string());
  if (!root.IsMap()) throw InputError(Located(space, LineOf(root), "expected a YAML map (a search space)"));
  CheckKeys(space, root, {"name", "base", "set", "parameters", "objective"}, "a search space");
  if (const YAML::Node name = Child(root, "name"); name.IsDefined()) {
    space.name = name.as<std::string>();
    if (space.name.empty() || space.name.find_first_of("/\\ \n") != std::string::npos) {
      throw InputError(Located(space, LineOf(name), "name must be a word without slashes or spaces, got '" + space.name + "'"));
    }
  }
  const YAML::Node base = Child(root, "base");
  if (!base.IsDefined() || !base.IsScalar()) {
    throw InputError(Located(space, LineOf(root), "missing key 'base' (the base scenario file, relative to this file)"));
  }
  space.base_file = base.as<std::string>();
  if (space.base_file.is_relative()) space.base_file = path.parent_path() / space.base_file;
  std::string base_text;
  try {
    base_text = ReadTextFile(space.base_file);
  } catch (const InputError& error) {
    throw InputError(Located(space, LineOf(base), std::string("base: ") + error.what()));
  }
  space.base = YAML::Clone(LoadOneYamlDocument(base_text, space.base_file.string()));
  if (!space.base.IsMap())
    throw InputError(Located(space, LineOf(base), "base: " + space.base_file.string() + " is not a scenario (a YAML map)"));
  if (const YAML::Node set = Child(root, "set"); set.IsDefined()) {
    if (!set.IsMap()) throw InputError(Located(space, LineOf(set), "set must be a map of scenario keys, merged into the base"));
    Merge(space.base, set);
  }
  space.base.remove("pass");  // the objective is the runs' pass list
  space.base.remove("weakened");
  try {
    space.base_scenario = ParseTree(space, space.base, "the base scenario " + space.base_file.string() + " with set");
  } catch (const InputError& error) {
    throw InputError(Located(space, LineOf(base), std::string("the base scenario with set is not valid: ") + error.what()));
  }
  const YAML::Node spelled_out = YAML::Load(harness::FormatScenarioYaml(space.base_scenario));

  const YAML::Node parameters = Child(root, "parameters");
  if (!parameters.IsDefined() || !parameters.IsSequence() || parameters.size() == 0) {
    throw InputError(Located(space, parameters.IsDefined() ? LineOf(parameters) : LineOf(root),
                             "parameters must be a non-empty list ({key: ..., uniform: [low, high]} ...)"));
  }
  for (const YAML::Node& p : parameters) ReadParameter(space, p, spelled_out);

  const YAML::Node objective = Child(root, "objective");
  if (!objective.IsDefined() || !objective.IsSequence() || objective.size() == 0) {
    throw InputError(Located(space, objective.IsDefined() ? LineOf(objective) : LineOf(root),
                             "objective must be a non-empty list ({criterion: \"event x: ids_kept\", scale: 2} ...)"));
  }
  for (const YAML::Node& term : objective) ReadObjective(space, term);
  // the objective as the base's pass list: unknown events, head figures without a head section
  for (const ObjectiveTerm& term : space.objective) {
    harness::Scenario probe = space.base_scenario;
    probe.pass = {term.criterion};
    try {
      probe.ValidateOrThrow();
    } catch (const InputError& error) {
      std::string message = error.what();
      if (message.rfind("pass[0]: ", 0) == 0) message = message.substr(9);
      throw InputError(Located(space, term.line, "objective: " + message));
    }
  }
  space.fingerprint = Fingerprint(text + "\n--- base ---\n" + base_text);
  return space;
}

}  // namespace tgrsim::search
