#!/usr/bin/env bash
# Writes that fail and external trackers that misbehave: every case must end with exit code 2, one
# message naming what failed, and nothing under the output's final name (nor a staging folder).
#   write_failure_test.sh TGRSIM WORK_DIR SCENARIO
# Cases: `ulimit -f` (the kernel refuses writes past a size) for generate, run, dataset and
# reid-data; a read-only output folder; an output path through a file; a tracker command that
# hangs (tracker_timeout_s), one that writes gigabytes (tracker_max_output_mb), one that prints
# binary garbage without end, one whose output file is binary garbage.
set -euo pipefail
bin="$(realpath "$1")" work="$2" scenario="$(realpath "$3")"
rm -rf "${work}"
mkdir -p "${work}"
cd "${work}"
fail() { echo "FAIL: $*" >&2; exit 1; }
cases=0

# expect_refusal NAME OUT_PATH PATTERN -- COMMAND...: exit 2, stderr one line matching PATTERN
# (grep -E), nothing at OUT_PATH, no staging folder beside it.
expect_refusal() {
  local name="$1" out="$2" pattern="$3"
  shift 4
  local status=0
  "$@" > "${name}.out" 2> "${name}.err" || status=$?
  [[ ${status} -eq 2 ]] || { cat "${name}.err" >&2; fail "${name}: exit ${status}, expected 2"; }
  local lines
  lines=$(grep -c . "${name}.err" || true)
  grep -Eq "${pattern}" "${name}.err" || { cat "${name}.err" >&2; fail "${name}: the message does not match '${pattern}'"; }
  [[ ! -e "${out}" ]] || fail "${name}: ${out} was written"
  if compgen -G "${out}.tmp-tgrsim-*" > /dev/null || compgen -G "${out}.old-tgrsim-*" > /dev/null; then
    fail "${name}: a staging folder of ${out} was left"
  fi
  echo "ok ${name}: exit 2, ${lines} line(s): $(head -c 300 "${name}.err" | head -1)"
  cases=$((cases + 1))
}

# 1. ulimit -f: bash counts in 1024-byte blocks; a 192 px JPEG frame is ~10 KB, a crop ~3 KB
expect_refusal ulimit_generate gen_out "(File too large|cannot be written)" -- \
  bash -c 'ulimit -f 4; exec "$0" generate "$1" --out gen_out' "${bin}" "${scenario}"
expect_refusal ulimit_run run_out "(File too large|cannot be written|write failed)" -- \
  bash -c 'ulimit -f 4; exec "$0" run "$1" --out run_out --no-video' "${bin}" "${scenario}"
expect_refusal ulimit_dataset dataset_out/TGRSIM-train/G01_original "(File too large|cannot be written)" -- \
  bash -c 'ulimit -f 4; exec "$0" dataset "$1" --out dataset_out --groups 1 --duration 1' "${bin}" "${scenario}"
expect_refusal ulimit_reid_data reid_out/manifests/G01_original.txt "(File too large|cannot be written)" -- \
  bash -c 'ulimit -f 1; exec "$0" reid-data "$1" --out reid_out --groups 1 --duration 1' "${bin}" "${scenario}"

# 2. a read-only output folder. Root may write anywhere, so as root the folder is made read-only
#    by a read-only bind mount in a private mount namespace.
mkdir -p readonly
if [[ $(id -u) -ne 0 ]]; then
  chmod a-w readonly
  expect_refusal readonly_generate readonly/seq "(Permission denied|Read-only)" -- "${bin}" generate "${scenario}" --out readonly/seq
  expect_refusal readonly_run readonly/report "(Permission denied|Read-only)" -- "${bin}" run "${scenario}" --out readonly/report --no-video
elif unshare -m true 2> /dev/null; then
  ro() { unshare -m bash -c 'mount --bind readonly readonly && mount -o remount,bind,ro readonly && exec "$@"' ro "$@"; }
  expect_refusal readonly_generate readonly/seq "Read-only file system" -- ro "${bin}" generate "${scenario}" --out readonly/seq
  expect_refusal readonly_run readonly/report "Read-only file system" -- ro "${bin}" run "${scenario}" --out readonly/report --no-video
else
  echo "skip read-only folder: root without a private mount namespace"
fi

# 3. an output path through a file
touch a_file
expect_refusal through_file_generate a_file/seq "a_file/seq" -- "${bin}" generate "${scenario}" --out a_file/seq
expect_refusal through_file_run a_file/report "a_file/report" -- "${bin}" run "${scenario}" --out a_file/report --no-video

# 4. external tracker commands, with a 2-second time limit and a 16 MB output limit
sed -e 's/^name: tiny$/name: tiny\ntracker_timeout_s: 2\ntracker_max_output_mb: 16/' "${scenario}" > limited.yaml
grep -q '^tracker_timeout_s: 2$' limited.yaml || fail "limited.yaml: the limits were not added"
hang_a=$((700000 + $$)) hang_b=$((800000 + $$))  # sleeps this test can find again by their argument
printf '#!/bin/sh\n# hangs, with a helper in the background\nsleep %d &\nexec sleep %d\n' "${hang_a}" "${hang_b}" > hang.sh
printf '#!/bin/sh\nhead -c 2000000000 /dev/zero > "$2"\n' > gigabytes.sh
printf '#!/bin/sh\nhead -c 200000000 /dev/urandom\n: > "$2"\n' > garbage_stdout.sh
printf '#!/bin/sh\nhead -c 100000 /dev/urandom > "$2"\n' > garbage_file.sh
chmod +x hang.sh gigabytes.sh garbage_stdout.sh garbage_file.sh

start=$(date +%s)
expect_refusal tracker_hangs hang_out "did not end within tracker_timeout_s = 2 s; its process group was ended" -- \
  "${bin}" run limited.yaml --out hang_out --no-video --tracker-command "${PWD}/hang.sh"
elapsed=$(($(date +%s) - start))
((elapsed < 60)) || fail "tracker_hangs: took ${elapsed} s"
sleep 0.2
pgrep -f "^sleep ${hang_b}\$" > /dev/null || pgrep -f "^sleep ${hang_a}\$" > /dev/null && fail "tracker_hangs: its processes still run"
# (and the check can see them: a sleep started here is found)
sleep "${hang_a}" &
sleep 0.1
pgrep -f "^sleep ${hang_a}\$" > /dev/null || fail "tracker_hangs: pgrep cannot see a running sleep"
kill %1

expect_refusal tracker_gigabytes gb_out "wrote a file larger than tracker_max_output_mb = 16 MB" -- \
  "${bin}" run limited.yaml --out gb_out --no-video --tracker-command "${PWD}/gigabytes.sh"
used_kb=$(du -sk . | cut -f1)
((used_kb < 100000)) || fail "tracker_gigabytes: ${used_kb} KB left on disk"

expect_refusal tracker_garbage_file garbage_out "tracker_input/tiny.txt:[0-9]+: " -- \
  "${bin}" run limited.yaml --out garbage_out --no-video --tracker-command "${PWD}/garbage_file.sh"

# 200 MB of binary on stdout: drained, its tail kept (masked in messages); the run itself goes on
status=0
"${bin}" run limited.yaml --out stdout_out --no-video --tracker-command "${PWD}/garbage_stdout.sh" > stdout.log 2> stdout.err || status=$?
[[ ${status} -eq 0 ]] || { cat stdout.err >&2; fail "garbage_stdout: exit ${status}, expected 0 (an empty output scores 0 and HOTA >= 0 holds)"; }
log_bytes=$(stat -c %s stdout_out/tracker_log.txt)
((log_bytes <= 65536)) || fail "garbage_stdout: tracker_log.txt holds ${log_bytes} bytes"
echo "ok garbage_stdout: exit 0, tracker_log.txt ${log_bytes} bytes"
cases=$((cases + 1))

echo "PASS: ${cases} cases"
