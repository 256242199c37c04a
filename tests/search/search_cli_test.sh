#!/usr/bin/env bash
# `tgrsim search` end to end on a tiny space (tests/search/spaces/tiny_crossing.yaml, 160 px, 2
# rounds of 2 and 1 runs, ByteTrack under test; label search):
#   1. bad spaces and flags are refused before any run: exit 2, one line naming the file and line,
#      nothing written;
#   2. the search writes results.csv, failures/ (each failure and its shrunk version replayed once),
#      report.md and plots/; a failure file fails again under `tgrsim run` (exit 1), a shrunk one
#      too, and neither is longer nor has more actors; a failure file whose fingerprint was altered
#      exits 5;
#   3. the same search in two shards per round, merged round by round (each step a new process that
#      resumes from search.json), gives a byte-identical results.csv;
#   4. so does the search killed (SIGKILL) after its second run and started again.
#   search_cli_test.sh TGRSIM SOURCE_DIR SCRATCH_DIR
set -euo pipefail
tgrsim="$1"
source_dir="$2"
scratch="$3"
spaces="${source_dir}/tests/search/spaces"
rm -rf "${scratch}"
mkdir -p "${scratch}"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

echo "== 1. bad input"
expect_refusal() {  # expect_refusal PATTERN ARGS...
  local pattern="$1"; shift
  local err status
  set +e
  err="$("${tgrsim}" search "$@" --out "${scratch}/refused" 2>&1 > /dev/null)"; status=$?
  set -e
  if [[ ${status} -ne 2 ]] || ! grep -Eq -e "${pattern}" <<< "${err}" || [[ $(wc -l <<< "${err}") -ne 1 ]]; then
    fail "search $* -> exit ${status}, '${err}' (expected exit 2 and one line matching '${pattern}')"
  fi
  [[ ! -e "${scratch}/refused" ]] || { fail "search $* wrote ${scratch}/refused"; rm -rf "${scratch}/refused"; }
}
expect_refusal "bad_unknown_key.yaml:4: unknown key path 'script.actions\[0\].sped_mps'" "${spaces}/bad_unknown_key.yaml"
expect_refusal "bad_empty_range.yaml:3: .*the range \[1.5, 1.5\] is empty" "${spaces}/bad_empty_range.yaml"
expect_refusal "bad_low_above_high.yaml:4: .*the range \[0.6, 0.4\] is empty" "${spaces}/bad_low_above_high.yaml"
expect_refusal "bad_choice.yaml:3: parameter script.actions\[0\].side: the value up is not valid: .*side must be one of" "${spaces}/bad_choice.yaml"
expect_refusal "bad_extreme.yaml:3: .*the value 0.5 is not valid: .*distance_m must lie in \[0.8, 10\], got 0.5" "${spaces}/bad_extreme.yaml"
expect_refusal "bad_unknown_figure.yaml:6: .*HOTTA" "${spaces}/bad_unknown_figure.yaml"
expect_refusal "bad_unknown_event.yaml:5: objective: .*unknown event 'cross_p5_p4'" "${spaces}/bad_unknown_event.yaml"
expect_refusal "--budget must lie in 1..1000000, got 0" "${spaces}/tiny_crossing.yaml" --budget 0
expect_refusal "--sampler must be halton, cross_entropy or random, got 'sobol'" "${spaces}/tiny_crossing.yaml" --sampler sobol
expect_refusal "--shard must be i/N with 1 <= i <= N, got 3/2" "${spaces}/tiny_crossing.yaml" --shard 3/2

# every shipped space is valid
for space in "${source_dir}"/search_spaces/*.yaml; do
  "${tgrsim}" search "${space}" --check --tracker bytetrack > /dev/null || fail "search ${space} --check"
done

echo "== 2. a tiny search"
search_args=(--budget 3 --round-size 2 --sampler cross_entropy --seed 3 --tracker bytetrack --quiet)
start=$(date +%s)
"${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${scratch}/one" "${search_args[@]}" --shrink-steps 2
echo "one process: $(( $(date +%s) - start )) s"
one="${scratch}/one"
for file in results.csv timings.csv failures.csv report.md plots/failures_per_run.png plots/scatter.png search.json; do
  [[ -s "${one}/${file}" ]] || fail "the search wrote no ${file}"
done
[[ $(wc -l < "${one}/results.csv") -eq 4 ]] || fail "results.csv has $(wc -l < "${one}/results.csv") lines, not a header and 3 runs"
cat "${one}/failures.csv"
failed_runs=$(grep -c ',fail,' "${one}/results.csv" || true)
[[ ${failed_runs} -ge 1 ]] || fail "no run failed: ByteTrack loses the covered id in this close, slow crossing"
[[ $(($(wc -l < "${one}/failures.csv") - 1)) -eq ${failed_runs} ]] || fail "failures.csv does not list every failing run"
# every failure and every shrunk failure replayed; shrunk ones no longer and with no more actors
/usr/bin/python3 - "${one}/failures.csv" <<'PY' || failures=$((failures + 1))
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row["replayed"] != "yes" or row["shrunk_replayed"] != "yes":
        sys.exit("FAIL: not replayed: " + str(row))
    if int(row["shrunk_frames"]) > int(row["frames"]) or int(row["shrunk_actors"]) > int(row["actors"]):
        sys.exit("FAIL: shrunk failure is bigger: " + str(row))
PY
read -r file shrunk < <(/usr/bin/python3 -c 'import csv, sys; r = next(csv.DictReader(open(sys.argv[1]))); print(r["file"], r["shrunk_file"])' \
  "${one}/failures.csv")
file="${one}/${file}"
shrunk="${one}/${shrunk}"
for scenario in "${file}" "${shrunk}"; do
  set +e
  "${tgrsim}" run "${scenario}" --no-video --out "${scratch}/replay-$(basename "${scenario}" .yaml)" > "${scratch}/replay.txt" 2>&1
  status=$?
  set -e
  [[ ${status} -eq 1 ]] || { cat "${scratch}/replay.txt"; fail "tgrsim run ${scenario} exited ${status}, not 1 (fails again)"; }
  grep -q "REPLAY reproduced" "${scratch}/replay.txt" || fail "tgrsim run ${scenario}: the replay's fingerprints differ"
done
sed 's/^\(  tracks_hash: \).*/\10123456789abcdef/' "${file}" > "${scratch}/altered.yaml"
set +e
"${tgrsim}" run "${scratch}/altered.yaml" --no-video --out "${scratch}/replay-altered" > /dev/null 2>&1
status=$?
set -e
[[ ${status} -eq 5 ]] || fail "a failure file with an altered tracks_hash exited ${status}, not 5"

echo "== 3. two shards per round, merged round by round"
two="${scratch}/two"
start=$(date +%s)
for round in 1 2; do
  "${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${two}" "${search_args[@]}" --shrink-steps 0 --shard 1/2 > /dev/null
  "${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${two}" "${search_args[@]}" --shrink-steps 0 --shard 2/2 > /dev/null
  "${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${two}" "${search_args[@]}" --shrink-steps 0 --merge
done
echo "sharded: $(( $(date +%s) - start )) s"
cmp "${one}/results.csv" "${two}/results.csv" || fail "the sharded search's results.csv differs from the one-process search's"
# a folder of another search is refused
expect_other() {
  set +e
  err="$("${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${two}" --budget 3 --round-size 2 --seed 4 --quiet 2>&1 > /dev/null)"
  status=$?
  set -e
  [[ ${status} -eq 2 && "${err}" == *"holds a search with other settings"* ]] || fail "another search in the same folder: exit ${status}, '${err}'"
}
expect_other

echo "== 4. killed after its second run, started again"
killed="${scratch}/killed"
"${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${killed}" "${search_args[@]}" --no-failure-files &
pid=$!
for _ in $(seq 1200); do
  [[ -e "${killed}/runs/00002.json" ]] && break
  kill -0 "${pid}" 2> /dev/null || break
  sleep 0.1
done
kill -9 "${pid}" 2> /dev/null || fail "the search ended before it could be killed"
wait "${pid}" 2> /dev/null || true
[[ ! -e "${killed}/results.csv" ]] || fail "a killed search left results.csv"
"${tgrsim}" search "${spaces}/tiny_crossing.yaml" --out "${killed}" "${search_args[@]}" --no-failure-files
cmp "${one}/results.csv" "${killed}/results.csv" || fail "the resumed search's results.csv differs from the uninterrupted one's"

[[ ${failures} -eq 0 ]] && echo "tgrsim search: all hold"
exit $(( failures > 0 ))
