#!/usr/bin/env bash
# Wall time of one small dataset made through Slurm with 1, 2 and 4 shards on a one-node cluster
# (tests/slurm/one_node_cluster.sh), side by side in one run, plus the one-process time.
#   bench/slurm/shard_throughput.sh TGRSIM [GROUPS] [DURATION_S]
set -euo pipefail
cd "$(dirname "$0")/../.."
tgrsim="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
groups="${2:-2}"
duration="${3:-8}"
scenario="$(pwd)/scenarios/casual_first_stops.yaml"
scratch="$(mktemp -d)"
# shellcheck source=../../tests/slurm/one_node_cluster.sh
source tests/slurm/one_node_cluster.sh
trap 'StopCluster; rm -rf "${scratch}"' EXIT
StartCluster "${scratch}/cluster" > /dev/null
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
start=$(now)
"${tgrsim}" dataset "${scenario}" --out "${scratch}/one" --groups "${groups}" --duration "${duration}" > /dev/null
echo "one process (no Slurm): $(since "${start}") s"
for shards in 1 2 4; do
  start=$(now)
  scripts/slurm/submit.sh dataset "${scenario}" --out "${scratch}/s${shards}" --shards "${shards}" --tgrsim "${tgrsim}" \
    --mem 300M --cpus-per-task 1 --time 30 -- --groups "${groups}" --duration "${duration}" > "${scratch}/submit.txt"
  ids="$(sed -n 's/^\(tasks\|merge\) \([0-9]*\).*/\2/p' "${scratch}/submit.txt" | paste -sd,)"
  while [[ -n "$(squeue -h -j "${ids}" 2> /dev/null)" ]]; do sleep 0.2; done
  echo "${shards} shard(s) through Slurm: $(since "${start}") s"
  "${tgrsim}" dataset --check "${scratch}/s${shards}" | tail -1
done
