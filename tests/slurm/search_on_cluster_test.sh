#!/usr/bin/env bash
# A search through Slurm on a one-node cluster (ctest label slurm): scripts/slurm/submit.sh search
# chains, per round, an array of 2 shards and a merge (which refits the sampler and saves its
# state); results.csv equals the one-process search's byte for byte. Every daemon it starts is
# stopped by pid when it ends.
#   search_on_cluster_test.sh TGRSIM SOURCE_DIR SCRATCH_DIR
set -euo pipefail
tgrsim="$1"
source_dir="$2"
scratch="$3"
space="${source_dir}/tests/search/spaces/tiny_crossing.yaml"
search_args=(--budget 3 --round-size 2 --sampler cross_entropy --seed 5 --tracker bytetrack --no-failure-files --quiet)
submit="${source_dir}/scripts/slurm/submit.sh"
rm -rf "${scratch}"
mkdir -p "${scratch}"
# shellcheck source=one_node_cluster.sh
source "${source_dir}/tests/slurm/one_node_cluster.sh"
trap StopCluster EXIT
StartCluster "${scratch}/cluster"

wait_jobs() {
  for _ in $(seq 1800); do
    [[ -z "$(squeue -h -j "$1" 2> /dev/null)" ]] && return 0
    sleep 0.5
  done
  echo "jobs $1 did not finish" >&2
  return 1
}

echo "== one process"
"${tgrsim}" search "${space}" --out "${scratch}/reference" "${search_args[@]}"

echo "== two shards per round through Slurm"
start=$(date +%s)
"${submit}" search "${space}" --out "${scratch}/sharded" --shards 2 --rounds 2 --tgrsim "${tgrsim}" --mem 600M \
  --cpus-per-task 1 --time 20 -- "${search_args[@]}" | tee "${scratch}/submit.txt"
jobs=$(sed -n 's/^round [0-9]*: tasks \([0-9]*\) .*, merge \([0-9]*\)$/\1,\2/p' "${scratch}/submit.txt" | paste -sd,)
wait_jobs "${jobs}"
echo "through Slurm: $(( $(date +%s) - start )) s"
last_merge=$(sed -n 's/^merge \([0-9]*\) .*/\1/p' "${scratch}/submit.txt")
grep -q "3 runs" "${scratch}"/sharded/slurm-logs/"${last_merge}"_merge.out || {
  cat "${scratch}"/sharded/slurm-logs/*; echo "the last merge did not finish the search" >&2; exit 1; }
cmp "${scratch}/reference/results.csv" "${scratch}/sharded/results.csv"
echo "the search through Slurm equals the one-process search"
