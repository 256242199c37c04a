#!/usr/bin/env bash
# The renderer's speed side by side with another build, in one run (these machines are noisy):
# render_bench's tour rows, generate_bench's render and generate rows, and `tgrsim generate` on 10 s
# of the default tour (the figure the renderer-speed issue was measured with), each build in turn,
# ROUNDS times.
#   BASELINE="OTHER_BUILD [MORE_BUILDS]" bench/sim/render_side_by_side.sh [ROUNDS]
# OTHER_BUILD: the bench preset's build folder of another commit (build/bench of a worktree);
# several, separated by spaces, run in the order given after this build.
# BUILD: this build's (default build/bench). Without BASELINE only this build is measured.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${BUILD:-build/bench}"
rounds="${1:-2}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

builds=("${build}")
read -r -a baselines <<< "${BASELINE:-}"
builds+=("${baselines[@]}")

for round in $(seq "${rounds}"); do
  for b in "${builds[@]}"; do
    echo "== round ${round}: ${b} =="
    # the tour rows of both generations of render_bench (culled rows were named *_culled before)
    "${b}/bench/render_bench" --benchmark_filter='^Tour/' 2>/dev/null | grep -E '^Tour/' || true
    "${b}/bench/generate_bench" --benchmark_filter='RenderOnly|Generate/images' 2>/dev/null |
      grep -E '^(RenderOnly|Generate)' || true
    "${b}/apps/tgrsim" generate scenarios/tour_default.yaml --duration 10 --out "${work}/seq" 2>&1 | tail -1
  done
done
