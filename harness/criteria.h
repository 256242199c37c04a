#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tgrsim::harness {

// One pass criterion of a scenario: "METRIC OP NUMBER", e.g. "TGR_HOTA >= 0.6", "IDSW <= 5",
// "REAPPEAR_SAME_ID >= 0.8". METRIC is a field the evaluator reports (TrackEval's names: HOTA,
// DetA, AssA, MOTA, IDF1, IDSW, TGR_HOTA, ...) or a harness figure (HarnessFigureNames()).
struct Criterion {
  enum class Op { kAtLeast, kAtMost, kAbove, kBelow };
  std::string metric;
  Op op{Op::kAtLeast};
  double threshold{0.0};

  std::string Text() const;  // "TGR_HOTA >= 0.6"
};

// Parses one criterion; throws InputError naming the text and what is wrong (an unknown metric,
// an operator other than >=, <=, >, <, a threshold that is not a finite number).
Criterion ParseCriterion(std::string_view text);

// The harness's own figures a criterion may name, with what they mean.
const std::map<std::string, std::string>& HarnessFigureNames();

// Every metric name a criterion may use (the evaluator's fields and the harness figures).
const std::vector<std::string>& CriterionMetricNames();

// One criterion judged on a run's figures.
struct Verdict {
  Criterion criterion;
  double value{0.0};  // NaN when the figure could not be computed (e.g. no re-appearance happened)
  bool passed{false};
};

// Judges every criterion; a figure that is missing or NaN fails its criterion.
std::vector<Verdict> Judge(const std::vector<Criterion>& criteria, const std::map<std::string, double>& figures);

}  // namespace tgrsim::harness
