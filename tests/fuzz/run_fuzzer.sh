#!/usr/bin/env bash
# run_fuzzer.sh FUZZER CORPUS ARTIFACTS   fuzz for $SHADELAB_FUZZ_SECONDS (default 20) seconds
# run_fuzzer.sh --replay FUZZER DIR...    run every input file in DIR... once
# The committed corpus is only read: new inputs go to a scratch folder.
set -euo pipefail
# ASan's start-up segfaults in about one run of four when the kernel randomises
# 32 address bits (vm.mmap_rnd_bits = 32): run the fuzzers with randomisation off.
no_aslr=()
setarch "$(uname -m)" -R true 2>/dev/null && no_aslr=(setarch "$(uname -m)" -R)
if [ "$1" = "--replay" ]; then
  fuzzer=$2; shift 2
  files=$(find "$@" -type f ! -name '.gitkeep' 2>/dev/null | sort)
  [ -n "$files" ] || { echo "no inputs to replay"; exit 0; }
  # shellcheck disable=SC2086
  exec "${no_aslr[@]}" "$fuzzer" -runs=1 $files
fi
fuzzer=$1 corpus=$2 artifacts=$3
seconds=${SHADELAB_FUZZ_SECONDS:-20}
# The time is split in two runs: the first at libFuzzer's default lengths
# (small inputs, many executions), the second with inputs up to
# SHADELAB_FUZZ_MAX_LEN bytes (default 1 MiB) and no slow growth of lengths,
# so that every target also meets large inputs (docs/reliability.md).
max_len=${SHADELAB_FUZZ_MAX_LEN:-1048576}
small_seconds=$(( (seconds + 1) / 2 ))
large_seconds=$(( seconds - small_seconds ))
# A dictionary beside the corpus (tests/fuzz/<name>.dict) teaches the fuzzer the format's words.
dict="$(dirname "$corpus")/../$(basename "$corpus").dict"
dict_option=()
[ -f "$dict" ] && dict_option=(-dict="$dict")
# libFuzzer flags of one target (tests/fuzz/<name>.options: one a line, # comments).
options="$(dirname "$corpus")/../$(basename "$corpus").options"
extra=()
[ -f "$options" ] && mapfile -t extra < <(grep -v '^[[:space:]]*\(#\|$\)' "$options")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$artifacts"
echo "fuzzing $(basename "$fuzzer") for ${seconds}s from $corpus; crashes go to $artifacts"
run() {
  "${no_aslr[@]}" "$fuzzer" "${dict_option[@]}" "${extra[@]}" "$@" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$scratch" "$corpus"
}
echo "default lengths: ${small_seconds}s"
run -max_total_time="$small_seconds"
if [ "$large_seconds" -gt 0 ]; then
  echo "inputs up to $max_len bytes: ${large_seconds}s"
  run -max_total_time="$large_seconds" -max_len="$max_len" -len_control=0
fi
