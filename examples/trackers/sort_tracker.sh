#!/bin/sh
# An external tracker for `tgrsim run --tracker-command`, to show the protocol:
#   COMMAND SEQUENCE_DIR OUTPUT_FILE
# SEQUENCE_DIR holds seqinfo.ini, img1/000001.jpg ... and the scenario's simulated detections in
# det/det_wb.txt and det/det_hs.txt (MOTChallenge detection rows: frame, -1, x, y, w, h, conf, -1,
# -1, -1; boxes 1-based). The tracker writes MOTChallenge tracker rows to OUTPUT_FILE and exits 0.
# This one runs tgrsim's own SORT on the detection files; $TGRSIM names the binary (default: tgrsim
# on PATH). Replace the line below with your tracker.
set -eu
exec "${TGRSIM:-tgrsim}" track "$1" --detections files --tracker sort --out "$2"
