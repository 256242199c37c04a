#!/usr/bin/env bash
# SIGKILL at seeded random moments: `tgrsim KIND` (generate, run, dataset, reid-data) is killed at
# KILLS points spread over its measured run time. After every kill, what the output folder shows as
# complete must equal an uninterrupted run's output (a folder under its final name, a dataset
# sequence with its manifest, a re-id sequence's manifest and the crops it lists); every 10th kill
# the command then runs to the end and must produce exactly the uninterrupted output and leave no
# staging folder or temporary file of the killed runs behind.
#   kill_test.sh KIND TGRSIM WORK_DIR SCENARIO [SEED] [KILLS]
set -euo pipefail
kind="$1" bin="$(realpath "$2")" work="$3" scenario="$(realpath "$4")" seed="${5:-16}" kills="${6:-20}"
rm -rf "${work}"
mkdir -p "${work}/ref" "${work}/live"
cd "${work}"

case "${kind}" in
  generate) args=(generate "${scenario}");;
  run) args=(run "${scenario}" --no-video);;
  dataset) args=(dataset "${scenario}" --groups 1 --duration 0.4);;  # 5 sequences of 10 frames
  reid-data) args=(reid-data "${scenario}" --groups 1 --duration 0.4 --every 1);;
  *) echo "kill_test.sh: unknown command '${kind}'" >&2; exit 2;;
esac

fail() { echo "FAIL (${kind}): $*" >&2; exit 1; }
now() { date +%s.%N; }

# files whose content is a measurement of the run (timings), not its output
differs() {  # differs A B: whether two outputs differ in anything but timings
  ! diff -r -q -x metrics.json -x summary.txt "$1" "$2" > /dev/null
}

# What a killed writer may leave under the final names must be complete (run in live/; the
# uninterrupted output is ref/out: a generated sequence is named by its folder).
check_after_kill() {
  case "${kind}" in
    generate|run)
      if [[ -e out ]] && differs ../ref/out out; then fail "kill $1: out/ exists and differs from the uninterrupted output"; fi;;
    dataset)
      local seq
      for seq in out/TGRSIM-*/*; do
        [[ -d "${seq}" ]] || continue
        [[ "${seq}" == *tgrsim-* ]] && continue  # a staging folder
        [[ -f "${seq}/manifest.json" ]] || fail "kill $1: ${seq} is under its final name without a manifest"
        if differs "../ref/${seq}" "${seq}"; then fail "kill $1: ${seq} differs from the uninterrupted output"; fi
      done;;
    reid-data)
      local manifest file
      for manifest in out/manifests/*.txt; do
        [[ -f "${manifest}" ]] || continue
        cmp -s "${manifest}" "../ref/${manifest}" || fail "kill $1: ${manifest} differs"
        while read -r file; do
          cmp -s "out/${file}" "../ref/out/${file}" || fail "kill $1: ${file}, listed in ${manifest}, is missing or differs"
        done < "${manifest}"
      done;;
  esac
}

leftovers() {  # staging folders and temporaries of any writer, beside and inside out/
  find . \( -name '*.tmp-tgrsim-*' -o -name '*.old-tgrsim-*' -o -name '.tgrsim-staging' \) -print
}

# the uninterrupted run, timed
start=$(now)
(cd ref && "${bin}" "${args[@]}" --out out > ../ref.log 2>&1) || { cat ref.log >&2; fail "the uninterrupted run failed"; }
seconds=$(awk -v a="${start}" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }')
echo "${kind}: an uninterrupted run takes ${seconds} s; ${kills} kills at seeded moments in it"

cd live
RANDOM="${seed}"
mid_run=0 completions=0 left_behind=0
for ((k = 1; k <= kills; ++k)); do
  delay=$(awk -v t="${seconds}" -v r="${RANDOM}" 'BEGIN { printf "%.3f", t * (0.03 + 0.97 * r / 32767) }')
  "${bin}" "${args[@]}" --out out > run.log 2>&1 &
  pid=$!
  sleep "${delay}"
  if kill -KILL "${pid}" 2> /dev/null; then mid_run=$((mid_run + 1)); fi
  wait "${pid}" 2> /dev/null || true
  check_after_kill "${k}"
  if [[ -n "$(leftovers)" ]]; then left_behind=$((left_behind + 1)); fi
  if ((k % 10 == 0)); then
    "${bin}" "${args[@]}" --out out > run.log 2>&1 || { cat run.log >&2; fail "the run after kill ${k} failed"; }
    differs ../ref/out out && fail "the run after kill ${k} differs from the uninterrupted output"
    if [[ -n "$(leftovers)" ]]; then fail "the run after kill ${k} left: $(leftovers | tr '\n' ' ')"; fi
    completions=$((completions + 1))
  fi
done
((mid_run >= kills * 3 / 4)) || fail "only ${mid_run} of ${kills} kills landed while the command ran"
echo "PASS (${kind}): ${mid_run} of ${kills} kills landed mid-run (${left_behind} left staging behind); ${completions} runs after them completed, equal to the uninterrupted output, no leftovers"
