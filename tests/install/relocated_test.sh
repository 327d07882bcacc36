#!/bin/bash
# cmake --install into a DESTDIR, move the prefix elsewhere, and use it from
# another folder: the presets must be found relative to the moved executable.
# Usage: relocated_test.sh SOURCE_DIR BUILD_DIR SCRATCH
source "$(dirname "$0")/common.sh"
src=$1 build=$2 scratch=$3
need cmake
fresh_scratch "$scratch"

DESTDIR="$scratch/stage" cmake --install "$build" --prefix /opt/shadelab > "$scratch/install.log"
# Out of the build tree, where a binary is offered the source tree.
elsewhere=$(mktemp -d "${TMPDIR:-/tmp}/shadelab-moved.XXXXXX")
trap 'rm -rf "$elsewhere"' EXIT
mv "$scratch/stage/opt/shadelab" "$elsewhere/p"
rm -rf "$scratch/stage"
p=$elsewhere/p
mkdir -p "$scratch/work" && cd "$scratch/work"

for f in bin/shadelab share/shadelab/presets/materials/gold.json share/shadelab/presets/rigs/teapots.json \
         share/doc/shadelab/README.md share/doc/shadelab/install.md share/doc/shadelab/preset.schema.json \
         share/bash-completion/completions/shadelab share/applications/shadelab.desktop \
         share/icons/hicolor/scalable/apps/shadelab.svg share/icons/hicolor/256x256/apps/shadelab.png; do
    [[ -f $p/$f ]] || fail "not installed: $f"
done

expected=$(shipped_count "$src")
"$p/bin/shadelab" preset list > list.txt
grep -qx "shipped presets: $p/share/shadelab/presets" list.txt || fail "preset list does not read the moved prefix: $(head -3 list.txt)"
grep -qx "$expected presets" list.txt || fail "preset list does not show the $expected shipped presets: $(tail -1 list.txt)"
for name in gold red-plastic teapots gouraud-missed-highlight; do
    grep -q "^$name " list.txt || fail "preset list lacks $name"
done

# render and export take a file here; library names are another change's.
gold=$p/share/shadelab/presets/materials/gold.json
"$p/bin/shadelab" render "$gold" -o gold.png --size 32 --quiet
[[ $(head -c 8 gold.png | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "render did not write a PNG"
"$p/bin/shadelab" export "$gold" -o gold.gltf
grep -q '"asset"' gold.gltf || fail "export did not write glTF"

"$p/bin/shadelab" --paths > paths.txt
grep -q "installed .*$p/share/shadelab/presets  (exists, used)" paths.txt || fail "--paths does not name the installed presets: $(cat paths.txt)"
grep -q "source tree" paths.txt && fail "--paths offers the source tree to an installed binary"

# An explicit SHADELAB_PRESETS_DIR wins over the installed presets.
mkdir -p mine/materials && cp "$gold" mine/materials/only-mine.json
SHADELAB_PRESETS_DIR=$PWD/mine "$p/bin/shadelab" preset list > mine.txt
grep -qx "1 presets" mine.txt || fail "SHADELAB_PRESETS_DIR did not win: $(tail -1 mine.txt)"
echo "ok: $expected presets from the moved prefix $p"
