#!/bin/sh
# The small version of `make look` (docs/gltf.md, "Measured in Blender"): three classic
# materials, 96x96, 8 samples, each within the goal (Delta E mean <= 6, p95 <= 15).
# Usage: look_small.sh SOURCE_DIR SHADELAB. Exit 77 (CTest's skip) without Blender.
if ! command -v blender >/dev/null 2>&1; then
    echo "look: SKIPPED: blender is not installed (make look installs it)"
    exit 77
fi
out=$(mktemp -d) || exit 1
trap 'rm -rf "$out"' EXIT
blender -b --factory-startup --python-exit-code 2 -P "$1/tools/look/look.py" -- \
    --shadelab "$2" --out "$out" --size 96 --samples 8 --materials gold,jade,black-rubber --goal 2>&1 |
    grep -v '^Fra:\|^Saved:\|^ Time:\|^$'
exit "$(cat "$out/status" 2>/dev/null || echo 1)"
