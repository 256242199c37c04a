#pragma once

// A search space (docs/search.md): a base scenario, the scenario keys a search varies and their
// ranges, and the objective, the criteria whose robustness margins the sampler climbs down.

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "harness/criteria.h"
#include "harness/scenario.h"

namespace tgrsim::search {

// One varied scenario key. A point of the space gives each parameter a number u in [0, 1) (the
// unit cube the samplers draw from); ValueAt maps it onto the range.
struct Parameter {
  enum class Kind { kUniform, kInteger, kChoice };
  std::string key;  // a scenario key path: "script.actions[0].start_s", "group.seed", "point[1]"
  Kind kind{Kind::kUniform};
  double low{0.0};  // uniform: [low, high]; integer: low..high, both included
  double high{0.0};
  std::vector<YAML::Node> choices;        // choice: the values, each a YAML value of the key
  std::vector<std::string> choice_texts;  // their YAML text, for results.csv and messages
  int line{0};                            // the parameter's line in the space file

  // The parameter's YAML value at u in [0, 1).
  YAML::Node ValueAt(double u) const;
  // A number of the range on the grid values are written on (about 1e-4 of a uniform range; whole
  // numbers for an integer range).
  double Rounded(double value) const;
  // The value as results.csv writes it ("0.8125", "7", "left").
  std::string TextAt(double u) const;
  // How many bins a parameter's range has for the distinct-failure cells and the regions: its
  // values (integer with at most `bins` values, choice), otherwise `bins`.
  int Bins(int bins) const;
  int BinOf(double u, int bins) const;
};
const NameTable<Parameter::Kind>& NamesOf(Parameter::Kind);  // "uniform", "integer", "choice"

// One criterion of the objective: a run fails when it fails; its margin, the signed distance of
// the criterion's figure from its threshold divided by `scale`, says how far.
struct ObjectiveTerm {
  harness::Criterion criterion;
  double scale{1.0};  // figure units (a figure criterion) or seconds (an event criterion) per unit margin
  int line{0};
};

// A whole space file.
struct SearchSpace {
  std::filesystem::path file;       // the space file, as named
  std::string name;                 // default: the file's stem
  std::filesystem::path base_file;  // the base scenario (relative paths: to the space file)
  YAML::Node base;                  // the base scenario's YAML with `set` merged in
  harness::Scenario base_scenario;  // ... parsed
  std::vector<Parameter> parameters;
  std::vector<ObjectiveTerm> objective;
  std::string fingerprint;  // of the space file's and the base scenario's text: a resumed search must match

  // The scenario at a point of the unit cube (one u per parameter): the base with every parameter's
  // value set and the objective as its pass criteria. Throws InputError when the point makes an
  // invalid scenario (ReadSearchSpace has checked every range's extremes and every choice).
  harness::Scenario ScenarioAt(const std::vector<double>& u) const;
  // The same, as the YAML tree that ScenarioAt parses.
  YAML::Node TreeAt(const std::vector<double>& u) const;
};

// Reads and checks a space file: unknown keys, a key path the scenario does not have, an empty
// range or low > high, a choice or a range's extreme that is not a valid value of its key (each is
// parsed as a scenario), an objective criterion naming an unknown figure or event, a scale <= 0.
// Throws InputError naming the file, the line and the value.
SearchSpace ReadSearchSpace(const std::filesystem::path& path);

// Sets `key` (a key path) in a scenario YAML tree to `value`, creating maps on the way; throws
// InputError naming the key when a list index is missing or a part of the path is not a map.
void SetKeyPath(YAML::Node root, const std::string& key, const YAML::Node& value);
// The node at a key path of a tree, or an undefined node.
YAML::Node FindKeyPath(const YAML::Node& root, const std::string& key);

}  // namespace tgrsim::search
