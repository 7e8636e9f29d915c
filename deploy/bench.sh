#!/usr/bin/env bash
# Runs benchmark NAME (builds first). The last line of its output is one JSON
# object with its figures. Extra arguments go to the benchmark.
#   deploy/bench.sh sim | expert | masks | learner | transport ...   deploy/bench.sh --list
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
list() { find "$build_dir" -name '*_bench' -type f -executable -printf '%f\n' | sed 's/_bench$//' | sort; }
if [ $# -lt 1 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  echo "usage: deploy/bench.sh NAME [ARGS...]   (NAME: one of the built benchmarks; --list)"
  exit $([ $# -lt 1 ] && echo 2 || echo 0)
fi
"$here/setup.sh" >/dev/null
if [ "$1" = "--list" ]; then list; exit 0; fi
name=$1; shift
bin=$(find "$build_dir" -name "${name}_bench" -type f -executable | head -n 1)
if [ -z "$bin" ]; then
  echo "bench.sh: no benchmark named '$name'; built ones: $(list | tr '\n' ' ')" >&2
  exit 2
fi
# One thread: the figures are per core.
export OMP_NUM_THREADS=1
exec "$bin" "$@"
