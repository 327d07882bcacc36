#!/bin/bash
# The bash completion loads, and completes subcommands, options, enum values
# and library preset names, asking the executable it completes.
# Usage: completion_test.sh SOURCE_DIR SHADELAB_EXE SCRATCH
source "$(dirname "$0")/common.sh"
src=$1 exe=$2 scratch=$3
fresh_scratch "$scratch"
script=$src/packaging/shadelab.bash-completion

out=$(bash -c "source '$script'; complete -p shadelab")
[[ $out == "complete -F _shadelab shadelab" ]] || fail "complete -p says: $out"

# Completes the words of "$@" (the last is the one being typed) as bash would.
complete_words() {
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _shadelab; printf "%s\n" "${COMPREPLY[@]}"' \
        _ "$script" "$exe" "$@"
}
# The offers are kept before grep reads them: grep -q leaving early would make
# the writer's SIGPIPE fail the pipeline (pipefail).
has() {
    local want=$1 offers; shift
    offers=$(complete_words "$@")
    grep -qx -- "$want" <<< "$offers" || fail "completing '$*' does not offer $want: $(tr '\n' ' ' <<< "$offers")"
}
lacks() {
    local not=$1 offers; shift
    offers=$(complete_words "$@")
    if grep -qx -- "$not" <<< "$offers"; then fail "completing '$*' offers $not"; fi
}

has render re
lacks preset re
has export ex
has export-mtl ex
has list preset l
has --shading render gold.json --sh
has phong render gold.json --shading p
has gouraud render gold.json --shading g
has blinn-phong render gold.json --specular-model b
has gold render go
lacks gold.json render go
has gouraud-missed-highlight preset show gou
# A user preset is a library name too.
mkdir -p "$XDG_DATA_HOME/shadelab/presets"
cp "$src/presets/materials/gold.json" "$XDG_DATA_HOME/shadelab/presets/my-gold.json"
has my-gold render my
echo "ok: completion of subcommands, options, choices and presets"
