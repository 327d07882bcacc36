# Shared by the install tests (sourced): failing, skipping, a scratch folder
# and an environment in which nothing but the installed files can be found.
set -euo pipefail

fail() { echo "FAIL: $*" >&2; exit 1; }
# CTest counts exit code 77 as skipped (SKIP_RETURN_CODE in CMakeLists.txt).
skip() { echo "SKIP: $*" >&2; exit 77; }
need() { command -v "$1" >/dev/null 2>&1 || skip "$1 is not installed (make test installs it)"; }

# A fresh scratch folder $1, and a home inside it: no user presets, no settings.
fresh_scratch() {
    rm -rf "$1"
    mkdir -p "$1/home"
    export HOME="$1/home" XDG_DATA_HOME="$1/home/data" XDG_CONFIG_HOME="$1/home/config"
    unset SHADELAB_PRESETS_DIR
}

# The number of presets the source tree ships, counted from the files themselves.
shipped_count() { find "$1/presets" -name '*.json' -type f | wc -l; }
