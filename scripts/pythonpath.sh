#!/usr/bin/env bash
# Prints the folder of the built Python module `tgrsim` (a build preset's python/; default release),
# for PYTHONPATH:  PYTHONPATH=$(scripts/pythonpath.sh) /usr/bin/python3 -c "import tgrsim"
#   scripts/pythonpath.sh [preset]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
folder="${root}/build/${1:-release}/python"
if ! compgen -G "${folder}/tgrsim*.so" >/dev/null; then
  echo "pythonpath: no module in ${folder}; build it first: scripts/build.sh ${1:-release}" >&2
  exit 1
fi
echo "${folder}"
