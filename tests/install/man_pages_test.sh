#!/bin/bash
# The generated man pages render, carry their subcommand's options, and there
# is one for every subcommand the executable has.
# Usage: man_pages_test.sh BUILD_DIR SHADELAB_EXE
source "$(dirname "$0")/common.sh"
build=$1 exe=$2
man_dir=$build/packaging/man
[[ -d $man_dir ]] || skip "no man pages were built (help2man was not installed at configure time)"

render_page() {
    if command -v man >/dev/null 2>&1; then MANWIDTH=80 man -l "$1" 2>/dev/null
    elif command -v groff >/dev/null 2>&1; then zcat -f "$1" | groff -man -Tutf8 2>/dev/null
    else skip "neither man nor groff is installed"
    fi
}

# Every subcommand the parser knows has its page.
"$exe" --completion-listing=commands | awk -F'\t' '$1 == "command" && $2 != "" && $2 !~ / / {print $2}' > commands.txt
[[ -s commands.txt ]] || fail "the executable lists no subcommand"
while read -r command; do
    [[ -f $man_dir/shadelab-$command.1.gz ]] || fail "no man page for the subcommand $command"
done < commands.txt

page=$(render_page "$man_dir/shadelab.1.gz")
grep -q "^NAME" <<< "$page" || fail "shadelab(1) has no NAME section"
grep -q "shadelab - a Phong" <<< "$page" || fail "shadelab(1) does not name the program"
grep -q "SHADELAB_PRESETS_DIR" <<< "$page" || fail "shadelab(1) does not describe SHADELAB_PRESETS_DIR"
grep -q -- "--paths" <<< "$page" || fail "shadelab(1) lacks --paths"

page=$(render_page "$man_dir/shadelab-render.1.gz")
grep -q "^SHADELAB-RENDER(1)" <<< "$page" || fail "shadelab-render(1) has the wrong title: $(head -1 <<< "$page")"
grep -q -- "--shading" <<< "$page" || fail "shadelab-render(1) lacks --shading"
# The option list comes from the executable's own --help.
help=$("$exe" render --help)
while read -r option; do
    grep -q -- "$option" <<< "$page" || fail "shadelab-render(1) lacks $option of render --help"
done < <(grep -o -- '--[a-z][a-z-]*' <<< "$help" | sort -u)
echo "ok: $(wc -l < commands.txt) subcommand pages and shadelab(1)"
