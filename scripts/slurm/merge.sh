#!/usr/bin/env bash
# The job after every task of scripts/slurm/submit.sh's array succeeded: checks and joins.
#   merge.sh TGRSIM KIND TARGET OUT [TGRSIM ARGS...]
set -euo pipefail
tgrsim="$1"; kind="$2"; target="$3"; out="$4"; shift 4
case "${kind}" in
  dataset) exec "${tgrsim}" dataset --check "${out}";;  # exit 1 and the shards to rerun when incomplete
  experiment) exec "${tgrsim}" experiment "${target}" --out "${out}" "$@";;  # every shard cached: scores, tables
  search) exec "${tgrsim}" search "${target}" --out "${out}" --merge "$@";;  # the round merged; after the last, the results
  reid-data)
    echo "reid-data ${out}: $(find "${out}" -name '*.jpg' | wc -l) crops"
    ;;
esac
