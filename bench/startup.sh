#!/bin/bash
# Start-up cost of the shadelab executable (docs/startup.md): each command runs
# once to warm the caches, then RUNS times; prints a Markdown table of the
# median wall time (bash's $EPOCHREALTIME around the run: no timer process in
# between) and the peak resident memory (GNU time's %M, the largest of 3 runs).
#
# Usage: bench/startup.sh [SHADELAB] [RUNS]   (default build/release/editor/shadelab, 20)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/release/editor/shadelab}")
runs=${2:-20}
gold=$root/presets/materials/gold.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A user library of its own, so that imports and listings do not touch the real one.
export HOME=$work/home XDG_CONFIG_HOME=$work/home/.config XDG_DATA_HOME=$work/home/.local/share
mkdir -p "$HOME" "$work/mtl"
"$exe" export-mtl "$gold" -o "$work/gold.mtl" > /dev/null

commands=(
  "--version"
  "preset list"
  "preset show gold"
  "preset validate $gold"
  "export $gold -o $work/gold.gltf"
  "export-mtl $gold -o $work/out.mtl"
  "import $work/gold.mtl -o $work/mtl --force"
  "render $gold -o $work/gold.png --size 256"
  "import $work/gold.png -o $work/from_png.json"
  "render $gold -o $work/gold.exr --size 256"
)

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "| command | median wall (ms) | peak RSS (MiB) |"
echo "| --- | ---: | ---: |"
for command in "${commands[@]}"; do
  read -r -a args <<< "$command"
  "$exe" "${args[@]}" > /dev/null 2>&1  # warm-up
  times=()
  for ((i = 0; i < runs; ++i)); do
    t0=$EPOCHREALTIME
    "$exe" "${args[@]}" > /dev/null 2>&1
    t1=$EPOCHREALTIME
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", (b - a) * 1000 }')")
  done
  ms=$(printf '%s\n' "${times[@]}" | median)
  kib=0
  for ((i = 0; i < 3; ++i)); do
    k=$(/usr/bin/time -f %M "$exe" "${args[@]}" 2>&1 > /dev/null | tail -1)
    ((k > kib)) && kib=$k
  done
  shown=${command//$work\//}
  shown=${shown//$root\//}
  printf '| `shadelab %s` | %s | %.1f |\n' "$shown" "$ms" "$(awk -v k="$kib" 'BEGIN { print k / 1024 }')"
done
