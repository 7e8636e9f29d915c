#!/usr/bin/env bash
# Demo: builds, then the scripted expert clears a challenging scene (suite c6)
# and draws every step; pictures and masks land in out/demo/.
# Extra arguments go to run_episode (e.g. --suite deploy/suites/c9.yaml --index 4).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
"$here/setup.sh" >/dev/null
"$build_dir/tools/run_episode" --suite "$root/deploy/suites/c6.yaml" --index 0 \
  --out "$root/out/demo" "$@"
