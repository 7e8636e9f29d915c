#!/usr/bin/env bash
# The test command: setup (packages + Release build), then the CI suite.
# Extra arguments go to ctest, e.g.  deploy/test.sh -L unit  or  -R Masks.
# Tests labelled "long" are excluded unless FLATSLIDE_LONG=1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
"$here/setup.sh"
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
exclude=(-LE long)
[ "${FLATSLIDE_LONG:-0}" = 1 ] && exclude=()
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "${exclude[@]}" "$@"
