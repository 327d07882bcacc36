#!/bin/bash
# cpack builds the Debian package; unpacked without installing, its own
# executable runs and finds its own presets.
# Usage: package_test.sh SOURCE_DIR BUILD_DIR SCRATCH
source "$(dirname "$0")/common.sh"
src=$1 build=$2 scratch=$3
need cpack
need dpkg-deb
need dpkg-shlibdeps  # CPACK_DEBIAN_PACKAGE_SHLIBDEPS (dpkg-dev)
fresh_scratch "$scratch"

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out" > "$scratch/cpack.log" 2>&1 \
    || fail "cpack failed: $(tail -20 "$scratch/cpack.log")"
deb=$(find "$scratch/out" -maxdepth 1 -name 'shadelab_*.deb' | head -1)
[[ -n $deb ]] || fail "cpack wrote no shadelab_*.deb: $(ls "$scratch/out")"

fields=$(dpkg-deb -f "$deb")
grep -q "^Section: graphics" <<< "$fields" || fail "the package's section is not graphics"
grep -q "^Maintainer: " <<< "$fields" || fail "the package has no maintainer"
# dpkg-shlibdeps found the libraries the executable links.
grep -q "^Depends: .*libc6" <<< "$fields" || fail "Depends was not computed by dpkg-shlibdeps: $(grep Depends <<< "$fields")"

dpkg-deb -x "$deb" "$scratch/root"
exe=$scratch/root/usr/bin/shadelab
[[ -x $exe ]] || fail "the package has no usr/bin/shadelab"
# The Python package where Debian's /usr/bin/python3 searches under /usr (when the module is built).
if [[ -f $build/python/shadelab/__init__.py ]]; then
    [[ -f $scratch/root/usr/lib/python3/dist-packages/shadelab/__init__.py ]] \
        || fail "the package has no usr/lib/python3/dist-packages/shadelab: $(cd "$scratch/root" && find usr/lib -maxdepth 3)"
fi
for f in usr/share/man/man1/shadelab.1.gz usr/share/doc/shadelab/copyright usr/share/doc/shadelab/changelog.gz; do
    [[ -f $scratch/root/$f ]] || echo "note: the package lacks $f" >&2
done
version=$("$exe" --version)
[[ $version == "shadelab "* ]] || fail "--version says: $version"
grep -q "^Version: ${version#shadelab }" <<< "$fields" || fail "package version differs from $version"
cd "$scratch"
"$exe" preset list > list.txt
expected=$(shipped_count "$src")
grep -qx "shipped presets: $scratch/root/usr/share/shadelab/presets" list.txt || fail "the unpacked binary reads $(sed -n 2p list.txt)"
grep -qx "$expected presets" list.txt || fail "the unpacked binary lists $(tail -1 list.txt), not $expected presets"
echo "ok: $(basename "$deb") unpacks and runs"
