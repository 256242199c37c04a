#!/usr/bin/env bash
# Installs what is missing, then configures and builds one CMake preset (default: release). The
# main preset (the main job's: the programs alone) needs only the main set of packages.
#   scripts/build.sh [preset]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
if [[ "${preset}" == main ]]; then scripts/setup.sh main; else scripts/setup.sh all; fi
cmake --preset "${preset}" >/dev/null
cmake --build --preset "${preset}" -j "$(nproc)"
