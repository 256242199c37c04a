#include "harness/criteria.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "metrics/evaluator.h"
#include "metrics/report.h"

namespace tgrsim::harness {
namespace {

const char* OpText(Criterion::Op op) {
  switch (op) {
    case Criterion::Op::kAtLeast: return ">=";
    case Criterion::Op::kAtMost: return "<=";
    case Criterion::Op::kAbove: return ">";
    case Criterion::Op::kBelow: return "<";
  }
  return "?";
}

}  // namespace

std::string Criterion::Text() const { return metric + " " + OpText(op) + " " + ShortestText(threshold); }

const std::map<std::string, std::string>& HarnessFigureNames() {
  static const std::map<std::string, std::string> names = {
      {"REAPPEARANCES", "re-appearances (a person back in view after >= events.min_absence_s) of people who had a tracker id"},
      {"REAPPEAR_SAME_ID", "share of re-appearances whose first tracker id within events.grace_s is the id from before"},
      {"REAPPEAR_SAME_ID_1S", "share of re-appearances that hold the id from before events.settle_s after they began"},
      {"LOST_TRACKS", "times a person in view lost its tracker box"},
      {"EVENT_IDSW", "id switches on the id timeline (CLEAR's IDSW)"},
      {"ENTRY_EXIT_IDSW", "id switches within events.entry_exit_s after a person entered the ground truth or before it left"},
      {"SETTLED_IDSW", "the other id switches (EVENT_IDSW - ENTRY_EXIT_IDSW): identities lost while in view"},
  };
  return names;
}

const std::vector<std::string>& CriterionMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    // the evaluator's summary fields, by scoring an empty sequence once
    const metrics::EvalSequence empty = metrics::PrepareSequence({}, {}, 1, {}, "", "");
    for (const metrics::FieldGroup& group : metrics::SummaryFields(metrics::ScoreSequence(empty, {}))) {
      for (const metrics::NamedValue& field : group.fields) out.push_back(field.name);
    }
    for (const auto& [name, meaning] : HarnessFigureNames()) out.push_back(name);
    return out;
  }();
  return names;
}

Criterion ParseCriterion(std::string_view text) {
  const std::string shown(text);
  const std::string_view trimmed = TrimSpaces(text);
  Criterion c;
  size_t at = trimmed.find_first_of("<>=!");
  if (at == std::string_view::npos) {
    throw InputError("criterion '" + shown + "' must read METRIC OP NUMBER (OP one of >=, <=, >, <), e.g. 'TGR_HOTA >= 0.6'");
  }
  c.metric = std::string(TrimSpaces(trimmed.substr(0, at)));
  size_t op_length = 1;
  if (trimmed.substr(at, 2) == ">=") {
    c.op = Criterion::Op::kAtLeast;
    op_length = 2;
  } else if (trimmed.substr(at, 2) == "<=") {
    c.op = Criterion::Op::kAtMost;
    op_length = 2;
  } else if (trimmed[at] == '>' && trimmed.substr(at, 2) != ">>") {
    c.op = Criterion::Op::kAbove;
  } else if (trimmed[at] == '<' && trimmed.substr(at, 2) != "<<") {
    c.op = Criterion::Op::kBelow;
  } else {
    throw InputError("criterion '" + shown + "': the operator must be >=, <=, > or <");
  }
  const std::string_view number = TrimSpaces(trimmed.substr(at + op_length));
  const auto [ptr, error] = std::from_chars(number.data(), number.data() + number.size(), c.threshold);
  if (number.empty() || error != std::errc() || ptr != number.data() + number.size() || !std::isfinite(c.threshold)) {
    throw InputError("criterion '" + shown + "': the threshold '" + std::string(number) + "' is not a finite number");
  }
  const std::vector<std::string>& names = CriterionMetricNames();
  if (std::find(names.begin(), names.end(), c.metric) == names.end()) {
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
    throw InputError("criterion '" + shown + "': unknown metric '" + c.metric + "' (known: " + known + ")");
  }
  return c;
}

std::vector<Verdict> Judge(const std::vector<Criterion>& criteria, const std::map<std::string, double>& figures) {
  std::vector<Verdict> out;
  for (const Criterion& c : criteria) {
    Verdict v{c, std::numeric_limits<double>::quiet_NaN(), false};
    const auto it = figures.find(c.metric);
    if (it != figures.end()) v.value = it->second;
    if (!std::isnan(v.value)) {
      switch (c.op) {
        case Criterion::Op::kAtLeast: v.passed = v.value >= c.threshold; break;
        case Criterion::Op::kAtMost: v.passed = v.value <= c.threshold; break;
        case Criterion::Op::kAbove: v.passed = v.value > c.threshold; break;
        case Criterion::Op::kBelow: v.passed = v.value < c.threshold; break;
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace tgrsim::harness
