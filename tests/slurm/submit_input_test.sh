#!/usr/bin/env bash
# scripts/slurm/submit.sh refuses bad input with one message and exit code 2, before submitting
# anything: a shard count that is not a partition, an unknown kind, a missing file, a rerun list
# outside the shards, and Slurm missing from PATH. Needs no cluster.
#   submit_input_test.sh SOURCE_DIR TGRSIM
set -uo pipefail
source_dir="$1"
tgrsim="$2"
submit="${source_dir}/scripts/slurm/submit.sh"
scenario="${source_dir}/scenarios/casual_first_stops.yaml"
scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT
failures=0
expect() {  # expect MESSAGE_REGEX COMMAND...
  local pattern="$1"; shift
  local err status
  err="$("$@" 2>&1 > /dev/null)"; status=$?
  if [[ ${status} -ne 2 ]] || ! grep -Eq -e "${pattern}" <<< "${err}" || [[ $(wc -l <<< "${err}") -ne 1 ]]; then
    echo "FAIL: $* -> exit ${status}, '${err}' (expected exit 2 and one line matching '${pattern}')"
    failures=$((failures + 1))
  fi
}
out="${scratch}/out"
expect "--shards must be a whole number >= 1, got '0'" "${submit}" dataset "${scenario}" --out "${out}" --shards 0 --tgrsim "${tgrsim}"
expect "--shards must be a whole number >= 1, got '3/2'" "${submit}" dataset "${scenario}" --out "${out}" --shards 3/2 --tgrsim "${tgrsim}"
expect "KIND must be dataset, experiment, reid-data or search, got 'render'" "${submit}" render "${scenario}" --out "${out}"
expect "nope.yaml: no such file" "${submit}" dataset "${scratch}/nope.yaml" --out "${out}" --tgrsim "${tgrsim}"
expect "--rerun shard 5 is outside 1..4" "${submit}" dataset "${scenario}" --out "${out}" --shards 4 --rerun 5 --tgrsim "${tgrsim}"
expect "--rounds is for a search only" "${submit}" dataset "${scenario}" --out "${out}" --rounds 2 --tgrsim "${tgrsim}"
expect "--rounds must be a whole number >= 1, got 'x'" "${submit}" search "${scenario}" --out "${out}" --rounds x --tgrsim "${tgrsim}"
expect "--out DIR is required" "${submit}" dataset "${scenario}" --tgrsim "${tgrsim}"
# a PATH with the shell tools the script uses and no Slurm
mkdir -p "${scratch}/bin"
for tool in bash dirname basename mkdir sed; do ln -s "$(command -v "${tool}")" "${scratch}/bin/${tool}"; done
expect "sbatch is not on PATH" env PATH="${scratch}/bin" "${submit}" dataset "${scenario}" --out "${out}" --tgrsim "${tgrsim}"
[[ ! -e "${out}" ]] || { echo "FAIL: bad input created ${out}"; failures=$((failures + 1)); }
# tgrsim's own refusals of the shard spec
for spec in 3/2 0/0; do
  expect "shard must be i/N with 1 <= i <= N, got ${spec}" "${tgrsim}" dataset "${scenario}" --out "${out}" --shard "${spec}"
done
expect "not a tgrsim dataset" "${tgrsim}" dataset --check "${scratch}"
[[ ${failures} -eq 0 ]] && echo "submit.sh and dataset refuse bad input: all hold"
exit $(( failures > 0 ))
