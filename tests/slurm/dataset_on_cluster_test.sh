#!/usr/bin/env bash
# A sharded dataset through Slurm on a one-node cluster (ctest label slurm):
#   1. the chain of scripts/slurm/submit.sh (4 array tasks, then `dataset --check`) gives the same
#      bytes as the dataset made in one process (ground truth, seqinfo, seqmaps, images);
#   2. a shard cancelled mid-run (scancel) is what `dataset --check` names; rerunning only that
#      shard (submit.sh --rerun) completes the dataset, equal to the one-process one again.
# Every daemon it starts is stopped by pid when it ends.
#   dataset_on_cluster_test.sh TGRSIM SOURCE_DIR SCRATCH_DIR
set -euo pipefail
tgrsim="$1"
source_dir="$2"
scratch="$3"
scenario="${source_dir}/scenarios/casual_first_stops.yaml"
plan_args=(--groups 2 --duration 2)  # 10 sequences of 50 frames
submit="${source_dir}/scripts/slurm/submit.sh"
rm -rf "${scratch}"
mkdir -p "${scratch}"
# shellcheck source=one_node_cluster.sh
source "${source_dir}/tests/slurm/one_node_cluster.sh"
trap StopCluster EXIT
StartCluster "${scratch}/cluster"

# Waits until none of the given jobs is queued or running.
wait_jobs() {
  for _ in $(seq 1200); do
    [[ -z "$(squeue -h -j "$1" 2> /dev/null)" ]] && return 0
    sleep 0.5
  done
  echo "jobs $1 did not finish" >&2
  return 1
}
job_id() { sed -n "s/^$1 \([0-9]*\).*/\1/p" "$2"; }
same_as_reference() {
  diff -r -x manifest.json -x dataset.json -x slurm-logs "${scratch}/reference" "$1"
}

echo "== one process"
start=$(date +%s)
"${tgrsim}" dataset "${scenario}" --out "${scratch}/reference" "${plan_args[@]}" > /dev/null
echo "one process: $(( $(date +%s) - start )) s"

echo "== 1. four shards through Slurm"
start=$(date +%s)
"${submit}" dataset "${scenario}" --out "${scratch}/sharded" --shards 4 --tgrsim "${tgrsim}" --mem 300M --cpus-per-task 1 \
  --time 20 -- "${plan_args[@]}" | tee "${scratch}/submit1.txt"
tasks=$(job_id tasks "${scratch}/submit1.txt")
merge=$(job_id merge "${scratch}/submit1.txt")
wait_jobs "${tasks},${merge}"
echo "four shards: $(( $(date +%s) - start )) s"
grep -q "10 of 10 sequences complete" "${scratch}"/sharded/slurm-logs/"${merge}"_merge.out
same_as_reference "${scratch}/sharded"
echo "sharded dataset equals the one-process dataset"

echo "== 2. one shard cancelled mid-run"
"${submit}" dataset "${scenario}" --out "${scratch}/cancelled" --shards 4 --tgrsim "${tgrsim}" --mem 300M --cpus-per-task 1 \
  --time 20 -- "${plan_args[@]}" | tee "${scratch}/submit2.txt"
tasks=$(job_id tasks "${scratch}/submit2.txt")
merge=$(job_id merge "${scratch}/submit2.txt")
# cancel task 2 once it has written at least one frame of its first sequence
for _ in $(seq 600); do
  if compgen -G "${scratch}/cancelled/TGRSIM-*/*.tmp-tgrsim-*/img1/*" > /dev/null &&
     [[ "$(squeue -h -j "${tasks}_2" -o '%t' 2> /dev/null)" == "R" ]]; then
    break
  fi
  sleep 0.2
done
scancel "${tasks}_2"
# the merge job waits for every task to succeed: it can never start now
for _ in $(seq 600); do
  [[ -z "$(squeue -h -j "${tasks}" 2> /dev/null)" ]] && break
  sleep 0.5
done
scancel "${merge}" 2> /dev/null || true
wait_jobs "${tasks},${merge}"
if "${tgrsim}" dataset --check "${scratch}/cancelled" > "${scratch}/check2.txt"; then
  echo "--check called a dataset with a cancelled shard complete" >&2
  exit 1
fi
cat "${scratch}/check2.txt"
grep -q "rerun shards: 2/4$" "${scratch}/check2.txt"
"${submit}" dataset "${scenario}" --out "${scratch}/cancelled" --shards 4 --rerun 2 --tgrsim "${tgrsim}" --mem 300M \
  --cpus-per-task 1 --time 20 -- "${plan_args[@]}" | tee "${scratch}/submit3.txt"
wait_jobs "$(job_id tasks "${scratch}/submit3.txt"),$(job_id merge "${scratch}/submit3.txt")"
"${tgrsim}" dataset --check "${scratch}/cancelled"
same_as_reference "${scratch}/cancelled"
echo "the rerun shard completed the dataset; it equals the one-process dataset"
