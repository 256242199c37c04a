#!/usr/bin/env bash
# The test job: sets up, builds and runs every test, in the release build and again under
# AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/run-tests.sh [ctest arguments...]   e.g. -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
for preset in release asan; do
  echo "== ${preset} =="
  scripts/build.sh "${preset}"
  ctest --preset "${preset}" -j "$(nproc)" "$@"
done
