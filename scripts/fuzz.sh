#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each for SECONDS (default
# 30) on a seed corpus made from the project's test data and example files, with its dictionary, a
# per-input time limit and an RSS limit. New corpus entries stay in build/fuzz/corpus/<target>/;
# a crash input is written to build/fuzz/findings/<target>/ and the script exits 1. The inputs of
# earlier findings (tests/data/fuzz_regressions/<target>/) are replayed first. CI runs it with 20 s.
#   scripts/fuzz.sh [SECONDS] [TARGET ...]      targets: mot_text seqinfo seqmap npy yaml tracker_output
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
targets=("$@")
all_targets=(mot_text seqinfo seqmap npy yaml tracker_output)
[[ ${#targets[@]} -gt 0 ]] || targets=("${all_targets[@]}")
scripts/setup.sh > /dev/null
cmake --preset fuzz > /dev/null
cmake --build build/fuzz --target "${targets[@]/#/fuzz_}"

corpus_root=build/fuzz/corpus
# seed corpus: a selector byte (which parser or kind) and then a real file
seed() {  # seed TARGET SELECTOR FILE...
  local target="$1" selector="$2"; shift 2
  mkdir -p "${corpus_root}/${target}"
  local file
  for file in "$@"; do
    [[ -f "${file}" ]] || continue
    { printf "\\x$(printf %02x "${selector}")"; head -c 65536 "${file}"; } > "${corpus_root}/${target}/seed_${selector}_$(basename "$(dirname "${file}")")_$(basename "${file}")"
  done
}
for target in "${targets[@]}"; do
  case "${target}" in
    mot_text)
      seed mot_text 0 tests/data/mot/*/gt/*/*/gt/gt.txt
      seed mot_text 1 tests/data/mot/*/trackers/*/*/data/*.txt;;
    seqinfo)
      mkdir -p "${corpus_root}/seqinfo"
      for f in tests/data/mot/*/gt/*/*/seqinfo.ini; do cp "${f}" "${corpus_root}/seqinfo/seed_$(basename "$(dirname "${f}")").ini"; done;;
    seqmap)
      mkdir -p "${corpus_root}/seqmap"
      for f in tests/data/mot/*/gt/seqmaps/*.txt; do cp "${f}" "${corpus_root}/seqmap/seed_$(basename "${f}")"; done;;
    tracker_output)
      mkdir -p "${corpus_root}/tracker_output"
      for f in tests/data/mot/*/trackers/*/*/data/*.txt; do
        head -c 65536 "${f}" > "${corpus_root}/tracker_output/seed_$(basename "$(dirname "$(dirname "${f}")")")_$(basename "${f}")"
      done;;
    npy)
      seed npy 0 tests/data/npy/*.npy
      seed npy 1 tests/data/npy/*.npy
      seed npy 2 tests/data/npy/*.txt;;
    yaml)
      seed yaml 0 scenarios/*.yaml
      seed yaml 1 examples/*.yaml
      seed yaml 3 experiments/*.yaml
      mkdir -p "${corpus_root}/yaml"
      printf '\x02model: equidistant\nwidth_px: 512\nheight_px: 512\nfx_px: 163\nfy_px: 163\ncx_px: 255.5\ncy_px: 255.5\nfov_deg: 180\n' \
        > "${corpus_root}/yaml/seed_camera.yaml"
      printf '\x04TGR_HOTA >= 0.6' > "${corpus_root}/yaml/seed_criterion";;
    *) echo "fuzz.sh: unknown target '${target}' (${all_targets[*]})" >&2; exit 2;;
  esac
done

status=0
for target in "${targets[@]}"; do
  findings="build/fuzz/findings/${target}"
  mkdir -p "${findings}"
  # every input found so far first (each run once), then the time-limited search
  regressions=(tests/data/fuzz_regressions/"${target}"/*)
  if [[ -f "${regressions[0]}" ]]; then
    if ! build/fuzz/fuzz/"fuzz_${target}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 "${regressions[@]}" \
         > "build/fuzz/${target}.replay.log" 2>&1; then
      status=1
      echo "fuzz_${target}: a regression input fails again (log: build/fuzz/${target}.replay.log)"
    fi
    echo "== fuzz_${target}: ${#regressions[@]} regression inputs replayed"
  fi
  echo "== fuzz_${target}: ${seconds} s"
  if ! build/fuzz/fuzz/"fuzz_${target}" "${corpus_root}/${target}" -dict="fuzz/dicts/${target}.dict" \
       -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 \
       -artifact_prefix="${findings}/" -print_final_stats=1 2> "build/fuzz/${target}.log"; then
    status=1
    echo "fuzz_${target}: a finding, in ${findings}/ (log: build/fuzz/${target}.log)"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|cov: " "build/fuzz/${target}.log" | tail -3
done
exit "${status}"
