#!/usr/bin/env bash
# The main job: sets up, builds, and runs the default tour scenario (scenarios/tour_default.yaml:
# the whole casual tour at 1024 x 1024, TGRMPT on simulated detections) with `tgrsim run`, which
# prints the scores and the verdicts and writes its report to build/release/tour_default-report/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
exec build/release/apps/tgrsim run scenarios/tour_default.yaml --out build/release/tour_default-report
