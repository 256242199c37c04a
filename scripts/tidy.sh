#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) over the project's sources with the release build's compile
# commands; prints the findings and exits non-zero when there are any.
#   scripts/tidy.sh [FILE...]     (default: every .cc outside tests/ and bench/)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD:-build/release}"
[[ -f "${build}/compile_commands.json" ]] || { echo "tidy: build ${build} first (scripts/build.sh)" >&2; exit 2; }
if [[ $# -gt 0 ]]; then files=("$@"); else mapfile -t files < <(git ls-files '*.cc' | grep -v -E '^(tests|bench)/'); fi
out="$(mktemp)"
trap 'rm -f "${out}"' EXIT
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "${build}" --quiet 2>/dev/null > "${out}" || true
if grep -E 'warning:|error:' "${out}"; then
  echo "tidy: $(grep -c -E 'warning:|error:' "${out}") findings in ${#files[@]} files" >&2
  exit 1
fi
echo "tidy: ${#files[@]} files, no findings"
