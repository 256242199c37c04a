#pragma once

#include <cstdint>
#include <vector>

#include "dataset/mot_file.h"
#include "metrics/eval_sequence.h"

namespace tgrsim::metrics::testing {

// A box row for tests: frame (1-based), id and box; gt rows get consider flag 1 and class 1.
dataset::MotRow Box(int frame_index, int id, double x, double y, double w, double h);

// Random but plausible ground truth and tracker output for property tests.
struct RandomCase {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  int seq_length{0};
};

// Generates people walking with jittered tracker boxes, misses, id switches and false positives.
RandomCase MakeRandomCase(uint64_t seed, int num_people, int seq_length);

// Prepares rows with preprocessing off.
EvalSequence Prepare(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int seq_length);

}  // namespace tgrsim::metrics::testing
