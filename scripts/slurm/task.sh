#!/usr/bin/env bash
# One task of scripts/slurm/submit.sh's array: shard SLURM_ARRAY_TASK_ID of N.
#   task.sh TGRSIM KIND TARGET OUT N [TGRSIM ARGS...]
set -euo pipefail
tgrsim="$1"; kind="$2"; target="$3"; out="$4"; shards="$5"; shift 5
shard="${SLURM_ARRAY_TASK_ID:?task.sh runs as a task of a Slurm array job}"
echo "tgrsim ${kind} shard ${shard}/${shards} on $(hostname -s), started $(date -u +%FT%TZ)"
exec "${tgrsim}" "${kind}" "${target}" --out "${out}" --shard "${shard}/${shards}" "$@"
