#pragma once

// One run of a search: the scenario at a point, run in memory, and what the search keeps of it
// (runs/NNNNN.json, a row of results.csv): each objective term's figure and margin, whether the
// scripted events' premises held and by how much, the verdict and, for a failure, what failed.

#include <limits>
#include <string>
#include <vector>

#include "harness/run.h"
#include "search/sampler.h"
#include "search/space.h"

namespace tgrsim::search {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TermResult {
  double value{kNaN};   // the figure (a figure criterion) or the margin in seconds (an event criterion)
  std::string status;   // PASS, FAIL, INCONCLUSIVE, NOT JUDGED
  double margin{kNaN};  // scaled: > 0 passed by this much, < 0 failed by this much; NaN: not judged
};

// How a run ends for the search.
enum class RunVerdict {
  kPass,     // every scripted event happened and every objective term passed
  kFail,     // every scripted event happened and a term failed: a counterexample
  kPremise,  // an event did not happen (or a term judged nothing): neither, counted apart
};
const NameTable<RunVerdict>& NamesOf(RunVerdict);  // "pass", "fail", "premise"

// What failed: the failing term with the lowest margin, on which event and people. A shrunk failure
// must fail the same way: the same criterion, event and people.
struct FailureSignature {
  std::string criterion;    // its text
  std::string event;        // "" for a figure criterion
  std::string event_kind;   // the event's action ("cross"), "" for a figure criterion
  std::vector<int> people;  // the event's ground-truth ids
  int last_frame{0};        // the end of the window it was judged on

  std::string Text() const;  // "event cross_p5_p3: ids_kept [cross P3,P5]"
  bool SameAs(const FailureSignature& other) const {
    return criterion == other.criterion && event == other.event && people == other.people;
  }
};

struct RunRecord {
  int index{0};                     // 1-based, in the order the sampler drew
  int round{0};                     // 1-based
  Point u;                          // the point in the unit cube
  std::vector<std::string> values;  // each parameter's value, as results.csv writes it
  std::vector<TermResult> terms;    // per objective term
  bool premise_held{false};
  double premise_slack{kNaN};  // the least room any scripted event's premise had (< 0: it failed)
  double robustness{kNaN};     // the least term margin (premise held); < 0: a failure
  double ranking{0.0};         // what the sampler sorts by (lower: nearer to, or further past, a failure)
  RunVerdict verdict{RunVerdict::kPass};
  FailureSignature failure;  // kFail only
  int frames{0};
  std::string ground_truth_hash;
  std::string tracks_hash;
  double seconds{0.0};  // wall time (timings.csv; never in results.csv)
};

// The record of a finished run: margins, premise, verdict, signature (index, round, u and values
// are the caller's).
RunRecord Assess(const SearchSpace& space, const harness::Scenario& scenario, const harness::RunResult& result);

// Runs the scenario in memory and assesses it.
RunRecord EvaluateScenario(const SearchSpace& space, const harness::Scenario& scenario);

// A record as JSON text (runs/NNNNN.json) and back; FromJson throws InputError naming `label`.
std::string RecordToJson(const RunRecord& record);
RunRecord RecordFromJson(const std::string& text, const std::string& label);

}  // namespace tgrsim::search
