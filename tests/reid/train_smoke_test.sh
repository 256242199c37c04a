#!/usr/bin/env bash
# The training script cannot rot: a tiny crop set from `tgrsim reid-data` (2 groups, 3 s tours),
# one short epoch of reid/train.py, ONNX export, and the C++ parity test (OpenCV DNN against
# PyTorch's embeddings of the fixture crops, batch against single crops) on the fresh models.
#   train_smoke_test.sh TGRSIM_BINARY TRACKER_TEST_BINARY SOURCE_DIR
set -euo pipefail
tgrsim=$1
tracker_test=$2
source_dir=$3
scratch=$(mktemp -d "${TMPDIR:-/tmp}/tgrsim-reid-smoke.XXXXXX")
trap 'rm -rf "${scratch}"' EXIT
"${tgrsim}" reid-data "${source_dir}/scenarios/same_cloth_first_stops.yaml" --out "${scratch}/crops" \
  --groups 2 --duration 3 --every 5
/usr/bin/python3 "${source_dir}/reid/train.py" --data "${scratch}/crops" --out "${scratch}/models" --epochs 1 \
  --threads 1 --fixtures "${scratch}/fixtures"
test -s "${scratch}/models/reid_wb.onnx" && test -s "${scratch}/models/reid_hs.onnx" && test -s "${scratch}/models/reid_card.json"
TGRSIM_REID_TEST_MODELS="${scratch}/models" TGRSIM_REID_TEST_FIXTURES="${scratch}/fixtures" \
  "${tracker_test}" --gtest_filter='ShippedModelsTest.*'
