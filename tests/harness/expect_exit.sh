#!/usr/bin/env bash
# expect_exit.sh CODE COMMAND [ARGS...]: runs the command and passes when it exits with CODE. With
# CODE 4 (a scripted event not realised) it also checks that the summary passed no criterion.
set -uo pipefail
want=$1
shift
output=$("$@" 2>&1)
got=$?
printf '%s\n' "$output"
if [[ $got -ne $want ]]; then
  echo "expect_exit.sh: expected exit code $want, got $got" >&2
  exit 1
fi
if [[ $want -eq 4 ]] && grep -qE '^  PASS  ' <<<"$output"; then
  echo "expect_exit.sh: a criterion passed although the scenario's premise failed" >&2
  exit 1
fi
exit 0
