#!/usr/bin/env bash
# The detector's training script cannot rot: a tiny frame set from `tgrsim det-data` (2 groups, 3 s
# tours, every 10th frame), five steps of detector/train.py, ONNX export, and the C++ parity test
# (OpenCV DNN against PyTorch's outputs on the fixture frames) on the fresh model.
#   train_smoke_test.sh TGRSIM_BINARY TRACKER_TEST_BINARY SOURCE_DIR
set -euo pipefail
tgrsim=$1
tracker_test=$2
source_dir=$3
scratch=$(mktemp -d "${TMPDIR:-/tmp}/tgrsim-detector-smoke.XXXXXX")
trap 'rm -rf "${scratch}"' EXIT
"${tgrsim}" det-data "${source_dir}/scenarios/same_cloth_first_stops.yaml" --out "${scratch}/data" \
  --groups 2 --duration 3 --every 10
/usr/bin/python3 "${source_dir}/detector/train.py" --data "${scratch}/data" --out "${scratch}/models" --epochs 1 \
  --max-steps 5 --threads 1 --fixtures "${scratch}/fixtures"
test -s "${scratch}/models/detector.onnx" && test -s "${scratch}/models/detector_card.json"
for k in 0 1 2; do
  test -s "${scratch}/fixtures/frame_${k}.png" && test -s "${scratch}/fixtures/heatmap_${k}.npy" \
    && test -s "${scratch}/fixtures/boxes_${k}.npy"
done
test -s "${scratch}/fixtures/fixtures.json"
TGRSIM_DETECTOR_TEST_MODEL="${scratch}/models/detector.onnx" TGRSIM_DETECTOR_TEST_FIXTURES="${scratch}/fixtures" \
  "${tracker_test}" --gtest_filter='LearnedDetectorModelTest.*'
