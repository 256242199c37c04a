#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/name_table.h"

namespace tgrsim::harness {

// One pass criterion of a scenario: "METRIC OP NUMBER", e.g. "TGR_HOTA >= 0.6", "IDSW <= 5",
// "REAPPEAR_SAME_ID >= 0.8". METRIC is a field the evaluator reports (TrackEval's names: HOTA,
// DetA, AssA, MOTA, IDF1, IDSW, TGR_HOTA, ...) or a harness figure (HarnessFigureNames()).
//
// Or, on a scripted event (harness/scripted_events.h), "event NAME: CHECK": ids_kept (every actor
// holds after the event the id it held before), same_id_within SECONDS (the actor's id from before
// its absence is back, and held, within SECONDS of its return), no_group_id (a stranger never gets
// an id a group member held).
struct Criterion {
  enum class Op { kAtLeast, kAtMost, kAbove, kBelow };
  enum class EventCheck { kIdsKept, kSameIdWithin, kNoGroupId };
  std::string metric;  // empty for an event criterion
  Op op{Op::kAtLeast};
  double threshold{0.0};  // same_id_within: the seconds
  std::string event;      // the event an event criterion judges ("": a figure criterion)
  EventCheck check{EventCheck::kIdsKept};

  bool OnEvent() const { return !event.empty(); }
  std::string Text() const;  // "TGR_HOTA >= 0.6", "event swap_p2_p3: ids_kept"
};
const NameTable<Criterion::EventCheck>& NamesOf(Criterion::EventCheck);

// Parses one criterion; throws InputError naming the text and what is wrong (an unknown metric,
// an operator other than >=, <=, >, <, a threshold that is not a finite number, an unknown event
// check). Whether an event criterion's event exists is checked against the scenario's script.
Criterion ParseCriterion(std::string_view text);

// The harness's own figures a criterion may name, with what they mean.
const std::map<std::string, std::string>& HarnessFigureNames();

// Every metric name a criterion may use (the evaluator's fields and the harness figures).
const std::vector<std::string>& CriterionMetricNames();

// One criterion judged on a run's figures, or on an event's window of the id timeline.
struct Verdict {
  // kInconclusive: it judged no frame (never a pass); kNotJudged: its event's premise did not hold.
  enum class Status { kPass, kFail, kInconclusive, kNotJudged };
  Criterion criterion;
  double value{0.0};  // NaN when the figure could not be computed (e.g. no re-appearance happened)
  bool passed{false};
  Status status{Status::kFail};
  int first_frame{0};  // the window judged (1-based, inclusive; the whole run for a figure)
  int last_frame{0};
  int frames_judged{0};  // frames that gave evidence (an event criterion: frames the person was matched)
  double margin_s{0.0};  // an event criterion: how far from failing (s; negative: by how much it failed; NaN: n/a)
  std::string detail;    // an event criterion: the ids before and after, what was judged
};
const NameTable<Verdict::Status>& NamesOf(Verdict::Status);  // "PASS", "FAIL", "INCONCLUSIVE", "NOT JUDGED"

// Judges every figure criterion (event criteria are left to JudgeEvents); a figure that is missing
// or NaN fails its criterion.
std::vector<Verdict> Judge(const std::vector<Criterion>& criteria, const std::map<std::string, double>& figures);

}  // namespace tgrsim::harness
