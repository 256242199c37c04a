#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics/evaluator.h"

namespace tgrsim::metrics {

// One scalar field under its TrackEval name.
struct NamedValue {
  std::string name;   // e.g. "HOTA", "IDSW", "TGR_AssA"
  double value{0.0};  // a fraction, or a count
  bool is_count{false};
};

// One metric family's summary fields, in TrackEval's column order.
struct FieldGroup {
  std::string metric;  // "HOTA", "CLEAR", "Identity", "Count", "TGR_HOTA", "TGRP_HOTA"
  std::vector<NamedValue> fields;
};

// Returns the summary fields of every computed family (per-alpha arrays reduced to their mean).
std::vector<FieldGroup> SummaryFields(const SequenceScores& scores);

// Returns TrackEval-style tables (one per metric family and tracker), fractions x100 with
// 3 decimals, counts as integers.
std::string FormatTables(const std::vector<TrackerEvaluation>& evaluations);

// Returns {tracker: {sequence or "COMBINED": {field: value}}}: TrackEval's field names, fractions
// as fractions, counts as integers, plus "per_alpha" arrays for the HOTA families.
nlohmann::json ToJson(const std::vector<TrackerEvaluation>& evaluations);

}  // namespace tgrsim::metrics
