# Shared by the process tests (source it after setting `build`, `dir` and
# `name`): start/stop processes against $dir/cluster.yaml, wait on the
# monitor, fail with every log's tail, clean up on exit.
declare -A pid
cleanup() {  # SIGINT first: a process that exits cleanly removes its /dev/shm segment
  for p in "${pid[@]}"; do kill -INT "$p" 2>/dev/null; done
  sleep 2
  for p in "${pid[@]}"; do kill -9 "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  rm -rf "$dir"
}
trap cleanup EXIT
export OMP_NUM_THREADS=1
start() {  # start NAME PROGRAM ARGS...
  local name=$1; shift
  "$@" --cluster-config "$dir/cluster.yaml" >>"$dir/$name.log" 2>&1 &
  pid[$name]=$!
}
stop() { kill -INT "${pid[$1]}"; wait "${pid[$1]}"; unset "pid[$1]"; }
monitor() {  # monitor [--until-updates N] [--until-weights V --actors N]
  "$build/tools/monitor" --cluster-config "$dir/cluster.yaml" --log-lines --timeout 90 "$@" 2>&1 | tail -n 1
  return "${PIPESTATUS[0]}"
}
fail() { echo "$name: FAILED: $*"; for f in "$dir"/*.log; do echo "--- $f"; tail -n 8 "$f"; done; exit 1; }
