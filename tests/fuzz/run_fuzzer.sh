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
"${no_aslr[@]}" "$fuzzer" "${dict_option[@]}" "${extra[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "$scratch" "$corpus"
