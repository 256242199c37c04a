#pragma once

// `tgrsim search` (docs/search.md): rounds of points drawn by a sampler, each run in memory and
// kept as runs/NNNNN.json; after each round the sampler learns from it and its state is saved
// (search.json), so that a killed search resumes and a sharded one (--shard i/N, one process per
// shard, then --merge) gives the same results. After the last round: results.csv, the failures
// as standalone scenario files with their shrunk versions (each replayed once), plots/ and report.md.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "harness/scenario.h"
#include "search/evaluation.h"
#include "search/space.h"

namespace tgrsim::search {

struct SearchOptions {
  std::filesystem::path out;  // the search folder
  std::string sampler{"cross_entropy"};
  uint64_t seed{1};
  int budget{40};      // runs
  int round_size{10};  // runs per round (the last round may be shorter)
  double elite_share{0.2};
  int shrink_steps{6};       // runs each failure's shrinking may take (0: not shrunk)
  bool failure_files{true};  // write, shrink and replay the failures (off: counting only, as in sampler comparisons)
  int shard{0};              // 1..shards: run this shard of the current round only; 0: everything
  int shards{1};
  bool merge{false};  // merge the current round (every shard done), then finish if it was the last
  // Applied to every run's scenario (the command's tracking flags); `adjust_text` names it for
  // the settings a resumed search must match.
  std::function<void(harness::Scenario&)> adjust;
  std::string adjust_text;
  std::function<void(const std::string&)> log;  // progress lines

  // Throws InputError naming a bad value (budget 0, a round size < 1, a shard outside 1..N, ...).
  void ValidateOrThrow() const;
};

// Where a search stands.
struct SearchStatus {
  int rounds{0};         // of the whole budget
  int rounds_done{0};    // merged
  bool finished{false};  // results.csv, failures, report written
  int runs_done{0};
  int failures{0};
  int distinct_failures{0};
};

// Runs (or resumes) the search; with a shard, only that shard's runs of the current round. Throws
// InputError for bad input before any run, and for a folder holding a search with other settings.
SearchStatus RunSearch(const SearchSpace& space, const SearchOptions& options);

// The bins per numeric parameter of the distinct-failure cells: two failures are the same when
// they fail the same way (FailureSignature::SameAs) in the same cell.
constexpr int kCellBins = 10;
int CountDistinctFailures(const SearchSpace& space, const std::vector<RunRecord>& records);

// The scenario a record's point makes, with the options' adjustment (tracking flags).
harness::Scenario ScenarioOf(const SearchSpace& space, const SearchOptions& options, const Point& u);

}  // namespace tgrsim::search
