#pragma once

// Shrinking a failure (docs/search.md, "Shrinking"): smaller scenarios that still fail the same
// way (the same criterion, event and people), one run per attempt, within a budget of runs. The
// moves, in order: end the tour a second after the failing window; drop the scripted actions the
// failing event does not need; fewer people (a sixth member, trailing strangers nobody uses); move
// each searched parameter halfway back toward the base scenario's value (repeated while the
// budget lasts). A move is kept only when the run fails the same way and is no longer and has no
// more actors than the scenario it shrank.

#include <functional>
#include <string>
#include <vector>

#include "harness/scenario.h"
#include "search/evaluation.h"
#include "search/space.h"

namespace tgrsim::search {

struct ShrinkOutcome {
  harness::Scenario scenario;      // the smallest that failed the same way (the original if no move held)
  RunRecord record;                // its run
  std::vector<std::string> steps;  // the moves kept, in order ("duration_s 26 -> 14.5", ...)
  int runs{0};                     // attempts made
};

// People on stage: the group and the strangers.
int ActorCount(const harness::Scenario& scenario);

// Shrinks `failing` (whose run is `failure`, a kFail record) with at most `max_runs` runs of
// `evaluate` (which runs a scenario and assesses it).
ShrinkOutcome Shrink(const SearchSpace& space, const harness::Scenario& failing, const RunRecord& failure, int max_runs,
                     const std::function<RunRecord(const harness::Scenario&)>& evaluate);

}  // namespace tgrsim::search
