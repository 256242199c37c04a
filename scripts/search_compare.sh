#!/usr/bin/env bash
# Samplers side by side on one search space (docs/search.md, "Samplers compared"): each sampler
# with each seed at the same budget, failures counted only (--no-failure-files), then a table of
# runs, premises held, failures and distinct failures per search and the mean per sampler.
#   scripts/search_compare.sh SPACE OUT_DIR BUDGET ROUND_SIZE "SEEDS" "SAMPLERS" [-- TGRSIM SEARCH FLAGS...]
#   e.g. scripts/search_compare.sh search_spaces/crossing_lookalikes.yaml /tmp/cmp 30 6 "1 2 3" \
#          "cross_entropy random" -- --embedder builtin
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 6 ]] || { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
space="$1"; out="$2"; budget="$3"; round_size="$4"; seeds="$5"; samplers="$6"; shift 6
[[ "${1:-}" == "--" ]] && shift
tgrsim="${TGRSIM:-build/release/apps/tgrsim}"
mkdir -p "${out}"
table="${out}/table.md"
echo "| sampler | seed | runs | premise held | failures | distinct failures | wall time (s) |" > "${table}"
echo "|---|---|---|---|---|---|---|" >> "${table}"
for sampler in ${samplers}; do
  for seed in ${seeds}; do
    dir="${out}/${sampler}-seed${seed}"
    start=$(date +%s)
    "${tgrsim}" search "${space}" --out "${dir}" --budget "${budget}" --round-size "${round_size}" --sampler "${sampler}" \
      --seed "${seed}" --no-failure-files --quiet "$@" > "${dir}.txt"
    seconds=$(( $(date +%s) - start ))
    held=$(awk -F, 'NR > 1 && $3 != "premise"' "${dir}/results.csv" | wc -l)
    failed=$(awk -F, 'NR > 1 && $3 == "fail"' "${dir}/results.csv" | wc -l)
    distinct=$(sed -n 's/.* failures, \([0-9]*\) distinct$/\1/p' "${dir}.txt")
    echo "| ${sampler} | ${seed} | ${budget} | ${held} | ${failed} | ${distinct} | ${seconds} |" | tee -a "${table}"
  done
done
echo >> "${table}"
echo "| sampler | mean failures | mean distinct failures |" >> "${table}"
echo "|---|---|---|" >> "${table}"
for sampler in ${samplers}; do
  awk -F'|' -v s=" ${sampler} " '$2 == s { n++; f += $6; d += $7 } END { if (n) printf "| %s | %.1f | %.1f |\n", s, f / n, d / n }' "${table}" >> "${table}"
done
# the curves: mean distinct failures after each sixth of the budget (plots/failures_per_run.csv)
echo >> "${table}"
header="| sampler |"; rule="|---|"
checkpoints=()
for k in 1 2 3 4 5 6; do checkpoints+=($(( (budget * k + 5) / 6 ))); done
for c in "${checkpoints[@]}"; do header+=" after ${c} runs |"; rule+="---|"; done
echo "Mean distinct failures found so far:" >> "${table}"
echo >> "${table}"
echo "${header}" >> "${table}"; echo "${rule}" >> "${table}"
for sampler in ${samplers}; do
  row="| ${sampler} |"
  for c in "${checkpoints[@]}"; do
    mean=$(for seed in ${seeds}; do awk -F, -v c="${c}" 'NR > 1 && $1 == c { print $3 }' "${out}/${sampler}-seed${seed}/plots/failures_per_run.csv"; done |
      awk '{ s += $1; n++ } END { if (n) printf "%.1f", s / n }')
    row+=" ${mean} |"
  done
  echo "${row}" >> "${table}"
done
cat "${table}"
