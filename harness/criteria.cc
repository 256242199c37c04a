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

std::string Criterion::Text() const {
  if (OnEvent()) {
    return "event " + event + ": " + NamesOf(check).Name(check) +
           (check == EventCheck::kSameIdWithin ? " " + ShortestText(threshold) : std::string());
  }
  return metric + " " + OpText(op) + " " + ShortestText(threshold);
}

const NameTable<Criterion::EventCheck>& NamesOf(Criterion::EventCheck) {
  static const NameTable<Criterion::EventCheck> kNames = {{Criterion::EventCheck::kIdsKept, "ids_kept"},
                                                          {Criterion::EventCheck::kSameIdWithin, "same_id_within"},
                                                          {Criterion::EventCheck::kNoGroupId, "no_group_id"}};
  return kNames;
}

const NameTable<Verdict::Status>& NamesOf(Verdict::Status) {
  static const NameTable<Verdict::Status> kNames = {{Verdict::Status::kPass, "PASS"},
                                                    {Verdict::Status::kFail, "FAIL"},
                                                    {Verdict::Status::kInconclusive, "INCONCLUSIVE"},
                                                    {Verdict::Status::kNotJudged, "NOT JUDGED"}};
  return kNames;
}

const std::map<std::string, std::string>& HarnessFigureNames() {
  static const std::map<std::string, std::string> names = {
      {"REAPPEARANCES", "re-appearances (a person back in view after >= events.min_absence_s) of people who had a tracker id"},
      {"REAPPEAR_SAME_ID", "share of re-appearances whose first tracker id within events.grace_s is the id from before"},
      {"REAPPEAR_SAME_ID_1S", "share of re-appearances that hold the id from before events.settle_s after they began"},
      {"LOST_TRACKS", "times a person in view lost its tracker box"},
      {"EVENT_IDSW", "id switches on the id timeline (CLEAR's IDSW)"},
      {"ENTRY_EXIT_IDSW", "id switches within events.entry_exit_s after a person entered the ground truth or before it left"},
      {"SETTLED_IDSW", "the other id switches (EVENT_IDSW - ENTRY_EXIT_IDSW): identities lost while in view"},
      // what the robot saw (a scenario with a head section; harness/head_figures.h)
      {"GROUP_IN_VIEW", "share of stop frames with every group member in view at visibility >= 0.5"},
      {"GROUP_IN_FIELD",
       "share of stop frames with at least half of every group member's body in the field of view, hidden or not"},
      {"GROUP_MEMBERS_IN_VIEW", "mean number of group members in view at visibility >= 0.5 over the stop frames"},
      {"REACQUIRE_S", "mean time from the robot stopping at an exhibit until every group member is tracked (s)"},
      {"VIP_IN_VIEW", "share of stop frames with the VIP in view at visibility >= 0.5"},
      {"VIP_CENTRED", "share of stop frames with the VIP in view within 20 degrees of the optical axis"},
      {"VIP_ID_KEPT", "share of stop frames (once the VIP was first tracked) in which the head follows the VIP"},
      {"VIP_FOLLOWED_OTHER", "share of those stop frames in which the head follows someone else"},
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

namespace {

// "event NAME: CHECK [SECONDS]".
Criterion ParseEventCriterion(const std::string& shown, std::string_view rest) {
  Criterion c;
  const size_t colon = rest.find(':');
  const std::string form =
      "criterion '" + shown + "' must read 'event NAME: CHECK' (CHECK one of ids_kept, same_id_within SECONDS, no_group_id)";
  if (colon == std::string_view::npos) throw InputError(form);
  c.event = std::string(TrimSpaces(rest.substr(0, colon)));
  if (c.event.empty() || c.event.find(' ') != std::string::npos) throw InputError(form);
  std::string_view check = TrimSpaces(rest.substr(colon + 1));
  const size_t space = check.find(' ');
  const std::string name(check.substr(0, space));
  const auto found = NamesOf(Criterion::EventCheck{}).Find(name);
  if (!found)
    throw InputError("criterion '" + shown + "': unknown event check '" + name +
                     "' (known: ids_kept, same_id_within, no_group_id)");
  c.check = *found;
  const std::string_view number = space == std::string_view::npos ? std::string_view() : TrimSpaces(check.substr(space));
  if (c.check == Criterion::EventCheck::kSameIdWithin) {
    const auto [ptr, error] = std::from_chars(number.data(), number.data() + number.size(), c.threshold);
    if (number.empty() || error != std::errc() || ptr != number.data() + number.size() || !(c.threshold > 0.0) ||
        !std::isfinite(c.threshold)) {
      throw InputError("criterion '" + shown + "': same_id_within needs a positive number of seconds, got '" +
                       std::string(number) + "'");
    }
  } else if (!number.empty()) {
    throw InputError("criterion '" + shown + "': " + name + " takes no value, got '" + std::string(number) + "'");
  }
  return c;
}

}  // namespace

Criterion ParseCriterion(std::string_view text) {
  const std::string shown(text);
  const std::string_view trimmed = TrimSpaces(text);
  if (trimmed.substr(0, 6) == "event ") return ParseEventCriterion(shown, trimmed.substr(6));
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
    if (c.OnEvent()) continue;
    Verdict v;
    v.criterion = c;
    v.value = std::numeric_limits<double>::quiet_NaN();
    v.margin_s = std::numeric_limits<double>::quiet_NaN();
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
    v.status = v.passed ? Verdict::Status::kPass : Verdict::Status::kFail;
    out.push_back(v);
  }
  return out;
}

}  // namespace tgrsim::harness
