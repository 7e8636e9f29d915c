#!/usr/bin/env bash
# The test command: setup (packages + Release build), then the CI suite.
# Extra arguments go to ctest, e.g.  deploy/test.sh -L unit  or  -R Masks.
# Tests labelled "long" are excluded unless FLATSLIDE_LONG=1. Without extra
# arguments, the fuzz harnesses then run for FLATSLIDE_FUZZ_RUNS inputs each
# (deploy/fuzz.sh; default 5000, 0 = skip), a clang build in build-fuzz/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
"$here/setup.sh"
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
exclude=(-LE long)
[ "${FLATSLIDE_LONG:-0}" = 1 ] && exclude=()
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "${exclude[@]}" "$@"
runs=${FLATSLIDE_FUZZ_RUNS:-5000}
if [ $# -eq 0 ] && [ "$runs" != 0 ]; then
  "$here/fuzz.sh" --runs "$runs"
fi
