#!/usr/bin/env bash
# Submits a sharded tgrsim job to Slurm: an array job whose task i of N runs
# `tgrsim KIND TARGET --out DIR --shard i/N [ARGS]`, then a job that starts when every task has
# succeeded (--dependency=afterok) and merges: `tgrsim dataset --check DIR` (dataset), the scoring
# run that writes the tables (experiment), a crop count (reid-data). Prints both job ids.
# A search (KIND search) runs in rounds: one array and one merge job per round, chained (the
# array of round r starts after the merge of round r-1, which refits the sampler and saves its
# state); resubmitting the same command resumes a killed search where it stopped.
#
#   scripts/slurm/submit.sh KIND TARGET --out DIR --shards N [options] [-- TGRSIM ARGS...]
#     KIND            dataset | experiment | reid-data | search
#     TARGET          the scenario (dataset, reid-data), experiment file or search space (search)
#     --out DIR       output folder on a filesystem every node sees
#     --shards N      tasks in the array (default 4)
#     --rerun LIST    only these shards (e.g. 2 or 1,3: what `tgrsim dataset --check` names)
#     --tgrsim PATH   the tgrsim program (default: build/release/apps/tgrsim of this checkout)
#     --partition P   Slurm partition (default: the cluster's default)
#     --time T        time limit per task (default 08:00:00: a whole 1024 px tour takes ~3.2 min here)
#     --mem M         memory per task (default 1G: a 1024 px tour peaks at 330 MiB, docs/benchmarks.md)
#     --cpus-per-task C   (default 2: rendering and the image writer run side by side)
#     --sbatch "OPTS" more sbatch options for both jobs (quoted, split on spaces)
#     --rounds R      search: rounds to chain (budget / round size, rounded up; default 1)
#   Everything after -- goes to tgrsim (e.g. -- --groups 18 --duration 60; a search:
#   -- --budget 40 --round-size 10 --sampler cross_entropy --tracker bytetrack).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
usage() { sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
fail() { echo "submit.sh: $*" >&2; exit 2; }

[[ $# -ge 2 ]] || usage
kind="$1"; target="$2"; shift 2
case "${kind}" in dataset|experiment|reid-data|search) ;; *) fail "KIND must be dataset, experiment, reid-data or search, got '${kind}'";; esac
out=""; shards=4; rerun=""; tgrsim="${here}/../../build/release/apps/tgrsim"
partition=""; time_limit="08:00:00"; mem="1G"; cpus=2; extra_sbatch=""; tgrsim_args=(); rounds=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="${2:?--out needs a folder}"; shift 2;;
    --shards) shards="${2:?--shards needs a number}"; shift 2;;
    --rerun) rerun="${2:?--rerun needs shard numbers}"; shift 2;;
    --tgrsim) tgrsim="${2:?--tgrsim needs a path}"; shift 2;;
    --partition) partition="${2:?}"; shift 2;;
    --time) time_limit="${2:?}"; shift 2;;
    --mem) mem="${2:?}"; shift 2;;
    --cpus-per-task) cpus="${2:?}"; shift 2;;
    --sbatch) extra_sbatch="${2:?}"; shift 2;;
    --rounds) rounds="${2:?--rounds needs a number}"; shift 2;;
    --) shift; tgrsim_args=("$@"); break;;
    *) fail "unknown option '$1' (see the header of scripts/slurm/submit.sh)";;
  esac
done
[[ -n "${out}" ]] || fail "--out DIR is required"
[[ "${shards}" =~ ^[1-9][0-9]*$ ]] || fail "--shards must be a whole number >= 1, got '${shards}'"
[[ "${rounds}" =~ ^[1-9][0-9]*$ ]] || fail "--rounds must be a whole number >= 1, got '${rounds}'"
[[ "${rounds}" == 1 || "${kind}" == search ]] || fail "--rounds is for a search only"
[[ -f "${target}" ]] || fail "${target}: no such file"
[[ -x "${tgrsim}" ]] || fail "${tgrsim}: not an executable (build it, or give --tgrsim)"
for command in sbatch squeue; do
  command -v "${command}" > /dev/null || fail "${command} is not on PATH (is this a Slurm login node?)"
done
array="1-${shards}"
if [[ -n "${rerun}" ]]; then
  [[ "${rerun}" =~ ^[0-9]+(,[0-9]+)*$ ]] || fail "--rerun must list shard numbers like 2 or 1,3, got '${rerun}'"
  for shard in ${rerun//,/ }; do
    (( shard >= 1 && shard <= shards )) || fail "--rerun shard ${shard} is outside 1..${shards}"
  done
  array="${rerun}"
fi

target="$(cd "$(dirname "${target}")" && pwd)/$(basename "${target}")"
tgrsim="$(cd "$(dirname "${tgrsim}")" && pwd)/$(basename "${tgrsim}")"
mkdir -p "${out}/slurm-logs"
out="$(cd "${out}" && pwd)"
common=(--parsable --mem "${mem}" --cpus-per-task "${cpus}" --time "${time_limit}")
[[ -n "${partition}" ]] && common+=(--partition "${partition}")
# shellcheck disable=SC2206  # the extra options are words
[[ -n "${extra_sbatch}" ]] && common+=(${extra_sbatch})

if [[ "${kind}" == search ]]; then
  # one array and one merge per round, each after the previous merge; a job whose dependency can
  # no longer be met (a task failed) is cancelled, not left pending
  after=()
  for round in $(seq "${rounds}"); do
    tasks=$(sbatch "${common[@]}" "${after[@]}" --job-name "tgrsim-search-r${round}" --array "${array}" \
      --output "${out}/slurm-logs/%A_%a.out" \
      "${here}/task.sh" "${tgrsim}" "${kind}" "${target}" "${out}" "${shards}" "${tgrsim_args[@]}")
    tasks="${tasks%%;*}"
    merge=$(sbatch "${common[@]}" --job-name "tgrsim-search-r${round}-merge" --dependency "afterok:${tasks}" --kill-on-invalid-dep=yes \
      --output "${out}/slurm-logs/%j_merge.out" \
      "${here}/merge.sh" "${tgrsim}" "${kind}" "${target}" "${out}" "${tgrsim_args[@]}")
    merge="${merge%%;*}"
    after=(--dependency "afterok:${merge}" --kill-on-invalid-dep=yes)
    echo "round ${round}: tasks ${tasks} (array ${array} of ${shards}), merge ${merge}"
  done
  echo "tasks ${tasks} (the last round's)"
  echo "merge ${merge} (the last round's: writes results.csv, failures/, report.md)"
  echo "logs  ${out}/slurm-logs/"
  exit 0
fi
tasks=$(sbatch "${common[@]}" --job-name "tgrsim-${kind}" --array "${array}" \
  --output "${out}/slurm-logs/%A_%a.out" \
  "${here}/task.sh" "${tgrsim}" "${kind}" "${target}" "${out}" "${shards}" "${tgrsim_args[@]}")
tasks="${tasks%%;*}"
merge=$(sbatch "${common[@]}" --job-name "tgrsim-${kind}-merge" --dependency "afterok:${tasks}" \
  --output "${out}/slurm-logs/%j_merge.out" \
  "${here}/merge.sh" "${tgrsim}" "${kind}" "${target}" "${out}" "${tgrsim_args[@]}")
merge="${merge%%;*}"
echo "tasks ${tasks} (array ${array} of ${shards})"
echo "merge ${merge} (after every task succeeded)"
echo "logs  ${out}/slurm-logs/"
