# Shared by the process tests (source it after setting `build`, `dir` and
# `name`): start/stop processes against $dir/cluster.yaml, wait on the
# monitor or on a condition, fail with every log's tail, clean up on exit.
declare -A pid
# wait_for SECONDS WHAT COMMAND...: runs COMMAND every 0.2 s until it
# succeeds; after SECONDS says that WHAT did not happen and returns 1 (the
# caller's own check then fails with its sentence).
wait_for() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    if [ "$SECONDS" -ge "$deadline" ]; then
      echo "$name: waited $seconds s in vain for $what"
      return 1
    fi
    sleep 0.2
  done
}
# wait_exit SECONDS PID...: returns once none of the PIDs (children of this
# shell, reaped by it) runs, or 1 after SECONDS.
wait_exit() {
  local deadline=$((SECONDS + $1))
  shift
  while kill -0 "$@" 2>/dev/null; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.1
  done
}
cleanup() {  # SIGINT first: a process that exits cleanly removes its /dev/shm segment
  for p in "${pid[@]}"; do kill -INT "$p" 2>/dev/null; done
  wait_exit 5 "${pid[@]}" || echo "$name: still running 5 s after SIGINT, killed: ${!pid[*]}"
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
