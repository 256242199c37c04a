#!/usr/bin/env bash
# The report's overlay video side by side in one run (these machines are noisy): `tgrsim run` of
# the default tour for DURATION_S seconds with the shipped overlay (H.264, 512 px wide), with the
# earlier one (MPEG-4 part 2 at the frame's size: --overlay-width 0 --overlay-mpeg4) and with no
# video, ROUNDS times in turn; prints each run's wall time and overlay.mp4's size.
#   bench/harness/overlay_side_by_side.sh [ROUNDS] [DURATION_S]
# BUILD: the build folder whose apps/tgrsim runs (default build/release).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${BUILD:-build/release}"
rounds="${1:-2}"
duration_s="${2:-60}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

declare -A flags=(
  [h264_512]=""
  [mpeg4_full]="--overlay-width 0 --overlay-mpeg4"
  [no_video]="--no-video"
)
printf '%-6s %-11s %8s %10s\n' round overlay wall_s video_mb
for round in $(seq "${rounds}"); do
  for way in h264_512 mpeg4_full no_video; do
    rm -rf "${work}/report"
    start=$(date +%s.%N)
    # shellcheck disable=SC2086  # the flags are words
    "${build}/apps/tgrsim" run scenarios/tour_default.yaml --duration "${duration_s}" --out "${work}/report" \
      ${flags[${way}]} >/dev/null 2>&1 || true  # a shortened tour may fail its criteria
    end=$(date +%s.%N)
    bytes=$(stat -c %s "${work}/report/overlay.mp4" 2>/dev/null || echo 0)
    awk -v r="${round}" -v w="${way}" -v s="${start}" -v e="${end}" -v b="${bytes}" \
      'BEGIN { printf "%-6s %-11s %8.1f %10.2f\n", r, w, e - s, b / 1e6 }'
  done
done
