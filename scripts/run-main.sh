#!/usr/bin/env bash
# The main job: installs only what the programs need (scripts/setup.sh main), builds only them (the
# main preset: no tests, benchmarks or Python module), and runs the default tour scenario
# (scenarios/tour_default.yaml: the whole casual tour at 1024 x 1024, TGRMPT on simulated
# detections) with `tgrsim run`, which prints the scores and the verdicts and writes its report to
# build/main/tour_default-report/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh main
exec build/main/apps/tgrsim run scenarios/tour_default.yaml --out build/main/tour_default-report
