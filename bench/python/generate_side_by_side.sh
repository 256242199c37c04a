#!/usr/bin/env bash
# The Python module's generation loop side by side with `tgrsim generate`, in one run (these
# machines are noisy): DURATION_S seconds of the default tour, with images (the module's RGB arrays
# against the CLI's img1/ JPEGs) and without (--no-images / images=False), ROUNDS times in turn;
# prints each way's frames per second of wall time (start-up included).
#   bench/python/generate_side_by_side.sh [ROUNDS] [DURATION_S]
# BUILD: the build folder (default build/release: apps/tgrsim and python/).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${BUILD:-build/release}"
rounds="${1:-2}"
duration_s="${2:-20}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
export PYTHONPATH="${build}/python"

loop() {  # images: True or False
  /usr/bin/python3 - "$1" "${duration_s}" <<'PY'
import sys
import tgrsim
scenario = tgrsim.Scenario.load("scenarios/tour_default.yaml", overrides={"duration_s": float(sys.argv[2])})
frames = 0
for frame in tgrsim.Generator(scenario, images=sys.argv[1] == "True"):
    frames += 1
print(frames)
PY
}

timed() {  # label, command...: prints label, frames, fps
  local label="$1"
  shift
  local start end frames
  start=$(date +%s.%N)
  frames=$("$@")
  end=$(date +%s.%N)
  awk -v l="${label}" -v f="${frames}" -v s="${start}" -v e="${end}" 'BEGIN { printf "%-26s %6d frames %7.1f fps\n", l, f, f / (e - s) }'
}

cli() {  # extra flags: prints the frame count
  "${build}/apps/tgrsim" generate scenarios/tour_default.yaml --duration "${duration_s}" --out "${work}/seq" "$@" >/dev/null 2>&1
  wc -l <"${work}/seq/gt/frames.csv" | awk '{ print $1 - 1 }'
}

for round in $(seq "${rounds}"); do
  echo "== round ${round} =="
  timed "tgrsim generate" cli
  timed "python Generator" loop True
  timed "tgrsim generate --no-images" cli --no-images
  timed "python Generator(images=False)" loop False
done
