#!/usr/bin/env bash
# Times `tgrsim eval` and TrackEval as whole processes on the same files, side by side in one run
# (HOTA, CLEAR, Identity; MOTChallenge preprocessing in both), and prints both HOTA figures so that
# it is plain they did the same work.
#   bench/metrics/trackeval_side_by_side.sh TRACKEVAL_DIR [CASE] [RUNS]
# TRACKEVAL_DIR: a checkout of TrackEval's public source, outside the project, run with Debian's
# python3-numpy and python3-scipy (numpy 1.24 dropped the np.float / np.int aliases TrackEval
# uses; they are put back before it is imported). CASE: TrackEval4x5000 (default) or TGRDBTest.
# BASELINE=OTHER_BUILD adds a row for the tgrsim of another build (an older commit), in the same run.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${BUILD:-build/bench}"
trackeval="$(cd "$1" && pwd)"
case_name="${2:-TrackEval4x5000}"
runs="${3:-5}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
"${build}/bench/evaluate_bench" --write-case "${case_name}" "${work}/case"

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
# Runs a command `runs` times; prints the wall times (ms) and keeps the last output.
time_runs() {
  local label="$1"; shift
  local times=()
  for _ in $(seq "${runs}"); do
    local start; start=$(now_ms)
    "$@" > "${work}/${label}.out" 2>&1
    times+=($(( $(now_ms) - start )))
  done
  echo "${label}: ${times[*]} ms (runs)"
}

time_runs tgrsim "${build}/apps/tgrsim" eval --gt-folder "${work}/case/gt" --trackers-folder "${work}/case/trackers" \
  --benchmark BENCH --split test --metrics HOTA,CLEAR,Identity --preproc
if [[ -n "${BASELINE:-}" ]]; then
  time_runs baseline "${BASELINE}/apps/tgrsim" eval --gt-folder "${work}/case/gt" --trackers-folder "${work}/case/trackers" \
    --benchmark BENCH --split test --metrics HOTA,CLEAR,Identity --preproc
fi
time_runs trackeval /usr/bin/python3 -c "
import sys, runpy, numpy as np
np.float, np.int, np.bool = float, int, bool
sys.argv = ['run_mot_challenge.py', '--GT_FOLDER', '${work}/case/gt', '--TRACKERS_FOLDER', '${work}/case/trackers',
            '--BENCHMARK', 'BENCH', '--SPLIT_TO_EVAL', 'test', '--METRICS', 'HOTA', 'CLEAR', 'Identity',
            '--USE_PARALLEL', 'False', '--PLOT_CURVES', 'False']
sys.path.insert(0, '${trackeval}')
runpy.run_path('${trackeval}/scripts/run_mot_challenge.py', run_name='__main__')"
echo "tgrsim's COMBINED row:"; grep -m1 -E "COMBINED" "${work}/tgrsim.out" || tail -3 "${work}/tgrsim.out"
echo "TrackEval's HOTA COMBINED row:"; grep -m1 -E "^COMBINED" "${work}/trackeval.out" || tail -3 "${work}/trackeval.out"
