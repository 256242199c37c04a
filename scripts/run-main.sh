#!/usr/bin/env bash
# The main job: sets up, builds, and scores the real TUD sequences (MOT15, a real tracker's output)
# with `tgrsim eval`, printing TrackEval-style tables and writing build/release/tud-eval.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
data=tests/data/mot/tud
build/release/apps/tgrsim eval \
  --gt-folder "${data}/gt" --trackers-folder "${data}/trackers" --benchmark TUD \
  --json build/release/tud-eval.json
