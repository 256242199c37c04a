#pragma once

// What a finished search writes besides its runs (docs/search.md, "Output"): results.csv (one row
// per run; byte-identical for a seed and a space), timings.csv, failures.csv, plots/ and report.md.

#include <filesystem>
#include <string>
#include <vector>

#include "search/evaluation.h"
#include "search/space.h"

namespace tgrsim::search {

// A failure written as a scenario file, and its shrunk version.
struct FailureFile {
  int index{0};             // the run
  std::string file;         // failures/NAME.yaml (relative to the search folder)
  std::string shrunk_file;  // failures/NAME-shrunk.yaml
  FailureSignature signature;
  double robustness{0.0};
  bool replayed{false};  // ran again: same ground truth, same tracks, failed the same way
  bool shrunk_replayed{false};
  std::vector<std::string> shrink_steps;
  int shrink_runs{0};
  int frames{0};
  int shrunk_frames{0};
  int actors{0};
  int shrunk_actors{0};
};

std::string FormatResultsCsv(const SearchSpace& space, const std::vector<RunRecord>& records);
std::string FormatTimingsCsv(const std::vector<RunRecord>& records);
std::string FormatFailuresCsv(const std::vector<FailureFile>& failures);

// How strongly each parameter moves the robustness: the correlation ratio (eta squared) of the
// robustness of the runs whose premise held over the parameter's bins; NaN with fewer than 4 runs.
std::vector<double> ParameterInfluence(const SearchSpace& space, const std::vector<RunRecord>& records);

// A share's 95% Wilson score interval.
struct Interval {
  double low{0.0};
  double high{1.0};
};
Interval WilsonInterval(int successes, int trials);

struct SearchReportInput {
  std::string sampler;
  uint64_t seed{0};
  int budget{0};
  std::string adjust_text;  // the tracking flags
};

// report.md and plots/ (failures_per_run.png, scatter.png) into `dir`.
void WriteSearchReport(const SearchSpace& space, const SearchReportInput& input, const std::vector<RunRecord>& records,
                       const std::vector<FailureFile>& failures, const std::filesystem::path& dir);

}  // namespace tgrsim::search
