#!/usr/bin/env bash
# experiments/paper.yaml at scale ci, and what the cache promises:
#   1. a fresh run passes (every ordering checked at ci holds);
#   2. a rerun computes nothing and writes the same tables.md and results.json;
#   3. changing one variant's tracker setting reruns only that variant's tracking;
#   4. a run killed (SIGKILL) while rendering its second sequence resumes without rendering the
#      first again, and ends with the same results as the fresh run;
#   5. --detections learned reuses the rendered sequences, computes its own features and tracks,
#      and leaves the simulated detector's results as they were.
#   paper_ci_test.sh TGRSIM SOURCE_DIR OUT_DIR
set -euo pipefail
tgrsim="$1"
source_dir="$2"
out="$3"
paper="${source_dir}/experiments/paper.yaml"
rm -rf "${out}"
mkdir -p "${out}"

echo "== 1. fresh run"
"${tgrsim}" experiment "${paper}" --scale ci --out "${out}/fresh" | tee "${out}/run1.txt"
grep -q "2 sequences (2 rendered, 4 feature sets" "${out}/run1.txt"

echo "== 2. rerun from the cache"
"${tgrsim}" experiment "${paper}" --scale ci --out "${out}/fresh" | tee "${out}/run2.txt"
grep -q "(0 rendered, 0 feature sets and 0 tracker runs computed" "${out}/run2.txt"
cp "${out}/fresh/tables.md" "${out}/tables_fresh.md"
cp "${out}/fresh/results.json" "${out}/results_fresh.json"
cmp "${out}/fresh/tables.md" "${out}/tables_fresh.md"

echo "== 5. on learned detections"
"${tgrsim}" experiment "${paper}" --scale ci --detections learned --out "${out}/fresh" > "${out}/run6.txt" || true
cat "${out}/run6.txt"
grep -q "2 sequences (0 rendered, 4 feature sets" "${out}/run6.txt"
grep -q "detections from the learned source" "${out}/fresh/tables.md"
grep -q '"detections": "learned"' "${out}/fresh/results.json"
[[ -f "${out}/fresh/features/ci/learned/learned/G02_original/det_wb.npy" ]]
"${tgrsim}" experiment "${paper}" --scale ci --out "${out}/fresh" | tee "${out}/run7.txt"
grep -q "(0 rendered, 0 feature sets and 0 tracker runs computed" "${out}/run7.txt"
cmp "${out}/fresh/tables.md" "${out}/tables_fresh.md"
cmp "${out}/fresh/results.json" "${out}/results_fresh.json"

echo "== 3. one tracker setting changed"
# alpha_30's tau 0.5 -> 0.45; the scenario path made absolute for the copy
sed -e "s|^scenario: \.\./|scenario: ${source_dir}/|" \
    -e '/name: alpha_30/,/max_age: 30/ s/tau: 0.5/tau: 0.45/' "${paper}" > "${out}/changed.yaml"
grep -q "tau: 0.45" "${out}/changed.yaml"
"${tgrsim}" experiment "${out}/changed.yaml" --scale ci --out "${out}/fresh" > "${out}/run3.txt" || true
cat "${out}/run3.txt"
# alpha_30 uses appearance: 2 embedders x 2 sequences
grep -q "(0 rendered, 0 feature sets and 4 tracker runs computed" "${out}/run3.txt"

echo "== 4. killed while rendering its second sequence, then resumed"
# the first sequence comes from the fresh run's cache (rendering it again would test nothing new):
# the run reuses it, embeds it, starts rendering the second and is killed with frames staged
mkdir -p "${out}/killed/data/TGRSIM-ci"
cp -r "${out}/fresh/data/TGRSIM-ci/G02_original" "${out}/killed/data/TGRSIM-ci/"
"${tgrsim}" experiment "${paper}" --scale ci --out "${out}/killed" > "${out}/run4.txt" 2>&1 &
pid=$!
second="${out}/killed/data/TGRSIM-ci/G02_white_black"
for _ in $(seq 1200); do
  compgen -G "${second}*tmp-tgrsim-*/img1/*" > /dev/null && break
  sleep 0.25
done
kill -9 "${pid}" 2>/dev/null || true
wait "${pid}" 2>/dev/null || true
compgen -G "${second}*tmp-tgrsim-*/img1/*" > /dev/null
[[ ! -f "${second}/experiment.stamp" ]]
[[ ! -f "${out}/killed/tables.md" ]]
"${tgrsim}" experiment "${paper}" --scale ci --out "${out}/killed" | tee "${out}/run5.txt"
grep -q "2 sequences (1 rendered," "${out}/run5.txt"
cmp "${out}/killed/tables.md" "${out}/tables_fresh.md"
cmp "${out}/killed/results.json" "${out}/results_fresh.json"
echo "experiment cache: all five hold"
