#!/usr/bin/env bash
# The sampler comparison of docs/search.md (labels search, full): on search_spaces/crossing_lookalikes.yaml
# with ByteTrack, cross_entropy and random at a budget of 60 runs (rounds of 10), seeds 1-9; cross_entropy must
# find at least twice as many distinct failures as random, summed over the seeds (2026-12-21,
# association accuracy ranking the passes: 141 against 65, 2.17x; before that term, 77 against 41
# on seeds 1-6: docs/search.md, "Samplers compared").
#   samplers_compared_test.sh TGRSIM SOURCE_DIR SCRATCH_DIR
set -euo pipefail
tgrsim="$1"
source_dir="$2"
scratch="$3"
rm -rf "${scratch}"
TGRSIM="${tgrsim}" "${source_dir}/scripts/search_compare.sh" "${source_dir}/search_spaces/crossing_lookalikes.yaml" "${scratch}" \
  60 10 "1 2 3 4 5 6 7 8 9" "cross_entropy random" -- --tracker bytetrack
sum() { awk -F'|' -v s=" $1 " '$2 == s && $3 ~ /[0-9]/ { d += $7 } END { print d + 0 }' "${scratch}/table.md"; }
ce=$(sum cross_entropy)
random=$(sum random)
echo "distinct failures over 9 seeds: cross_entropy ${ce}, random ${random}"
(( ce >= 2 * random && ce > 0 )) || { echo "FAIL: cross_entropy found fewer than twice random's distinct failures"; exit 1; }
