// tgrsim-eval: the evaluator's program (`tgrsim eval`); metrics and MOTChallenge files only.
#include <malloc.h>

#include "apps/command_main.h"
#include "apps/eval_command.h"

int main(int argc, char** argv) {
  // Scoring allocates and frees large per-sequence buffers; served from the heap rather than as
  // fresh zeroed pages each time, a 4 x 5000-frame evaluation takes about a third less wall time
  // (bench/metrics/trackeval_side_by_side.sh, measured 0.14-0.15 s -> 0.10-0.11 s).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return tgrsim::apps::RunCommandLine(argc, argv, tgrsim::apps::AddEvalCommand);
}
