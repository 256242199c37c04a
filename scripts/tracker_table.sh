#!/usr/bin/env bash
# Every tracker of the project on one generated tour, in one table (docs/tracker.md, "Full tours").
#   [DETECTIONS=learned] [EMBEDDERS="learned builtin"] scripts/tracker_table.sh SCENARIO.yaml OUT_DIR [TGRSIM]
# Renders the tour once (tgrsim generate), embeds its crops once per embedder (tgrsim track
# --export-features), runs every tracker variant on those boxes and features, and scores each with
# `tgrsim eval --events`. Writes OUT_DIR/table.md and OUT_DIR/<variant>.json; OUT_DIR/seq holds the
# tour (about 0.5 GB for a full tour at 1024 x 1024). DETECTIONS picks the detection source of
# every variant (default sim: the simulated detector; learned: models/detector.onnx, run once in
# the export, the trackers without appearance then take the same boxes from its files); EMBEDDERS
# the embedders exported (variants of an embedder not exported are left out).
set -euo pipefail
scenario="${1:?usage: scripts/tracker_table.sh SCENARIO.yaml OUT_DIR [TGRSIM]}"
out="${2:?usage: scripts/tracker_table.sh SCENARIO.yaml OUT_DIR [TGRSIM]}"
tgrsim="${3:-$(dirname "$0")/../build/release/apps/tgrsim}"
mkdir -p "${out}/tracks"
seq="${out}/seq"
if [[ ! -f "${seq}/seqinfo.ini" ]]; then
  "${tgrsim}" generate "${scenario}" --out "${seq}"
fi

detections="${DETECTIONS:-sim}"
embedders="${EMBEDDERS:-learned builtin}"
# features once per embedder; the variants then track on them
for embedder in ${embedders}; do
  if [[ ! -f "${out}/features_${embedder}/det_hs.npy" ]]; then
    /usr/bin/time -f "${embedder}: %e s, %M kB" "${tgrsim}" track "${seq}" --embedder "${embedder}" \
      --detections "${detections}" --export-features "${out}/features_${embedder}" \
      --out "${out}/tracks/tgrmpt_${embedder}.txt"
  fi
done
features() { echo "features:${out}/features_$1/det_wb.npy,${out}/features_$1/det_hs.npy"; }
# trackers without appearance: the simulated detector reruns (the same boxes, seeded); another
# source's boxes come from the first export's files
first_embedder="${embedders%% *}"
plain="--detections ${detections}"
if [[ "${detections}" != sim ]]; then plain="--detections $(features "${first_embedder}")"; fi

declare -A variants=(
  [tgrmpt_learned]="--detections $(features learned)"
  [tgrmpt_learned_wb]="--detections $(features learned) --features wb"
  [tgrmpt_learned_hs]="--detections $(features learned) --features hs"
  [tgrmpt_builtin]="--detections $(features builtin)"
  [deepsort_learned]="--detections $(features learned) --tracker deepsort"
  [deepsort_builtin]="--detections $(features builtin) --tracker deepsort"
  [bytetrack]="${plain} --tracker bytetrack"
  [ocsort]="${plain} --tracker ocsort"
  [botsort_learned]="--detections $(features learned) --tracker botsort"
  [botsort_builtin]="--detections $(features builtin) --tracker botsort"
  [sort]="${plain} --tracker sort"
)
order=(tgrmpt_learned tgrmpt_learned_wb tgrmpt_learned_hs tgrmpt_builtin deepsort_learned deepsort_builtin bytetrack ocsort
       botsort_learned botsort_builtin sort)
kept=()
for name in "${order[@]}"; do
  # a variant of an embedder (tgrmpt_learned_wb: learned) runs only when that embedder was exported
  if [[ "${name}" =~ _(learned|builtin) ]] && [[ " ${embedders} " != *" ${BASH_REMATCH[1]} "* ]]; then continue; fi
  kept+=("${name}")
done
order=("${kept[@]}")
for name in "${order[@]}"; do
  # shellcheck disable=SC2086  # the variant's flags are words
  "${tgrsim}" track "${seq}" ${variants[${name}]} --out "${out}/tracks/${name}.txt" >/dev/null
  "${tgrsim}" eval --gt "${seq}/gt/gt.txt" --pred "${out}/tracks/${name}.txt" --events --json "${out}/${name}.json" >/dev/null
done

/usr/bin/python3 - "${out}" "${order[@]}" <<'EOF'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
rows = ["| tracker | HOTA | TGR_HOTA | DetA | AssA | MOTA | IDF1 | IDSW | re-appearances with their id back |",
        "|---|---|---|---|---|---|---|---|---|"]
for name in names:
    j = json.load(open(f"{out}/{name}.json"))
    s = next(v for k, v in j.items() if k != "events")
    seq = next(v for k, v in s.items() if k != "COMBINED")
    e = j["events"]
    back = round((e["REAPPEAR_SAME_ID"] or 0) * e["REAPPEARANCES"])
    rows.append(f"| {name} | {seq['HOTA']:.3f} | {seq['TGR_HOTA']:.3f} | {seq['DetA']:.3f} | {seq['AssA']:.3f} | {seq['MOTA']:.3f} | "
                f"{seq['IDF1']:.3f} | {int(seq['IDSW'])} | {back} of {e['REAPPEARANCES']} |")
open(f"{out}/table.md", "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
EOF
