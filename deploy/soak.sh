#!/usr/bin/env bash
# A long run that looks for leaks, stalls and losses (issue 24's soak):
# deploy/run_local.sh with --actors N for --minutes M in RUN_DIR (default
# runs/soak, fresh), sampling every process's resident memory (/proc) every
# 5 s and logging every heartbeat (monitor --status-log). The replay's
# buffers hold at most --capacity transitions each (train.yaml's
# replay.capacity_transitions; default 8000, which both buffers reach in
# the first half at 8 actors), so the second half runs in the steady
# state of evictions that a long training run lives in; 0 keeps
# train.yaml's 200000, which a 30-minute soak does not fill. A fresh run's
# second half still holds the demonstration recorder filling B_d and the
# curriculum's shift to nine-object transitions; --resume continues an
# earlier soak's RUN_DIR (checkpoint, replay snapshot, its config copies;
# its logs and soak files moved aside), so that every figure comes from a
# run already in its steady state. At the end the
# last line is JSON (deploy/soak_report.py): per process its peak resident
# memory and its growth over the run's second half, the longest stall of
# the learner's updates and of each actor's steps, transitions published
# (actors) and received (replay) with lost and duplicated batches, restarts.
#   deploy/soak.sh [--actors 8] [--minutes 30] [--run-dir runs/soak] [--capacity 8000]
#                  [--resume] [--domain N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
actors=8 minutes=30 run_dir=runs/soak capacity=8000 resume=0 domain=()
while [ $# -gt 0 ]; do
  case "$1" in
    --actors) actors=$2; shift 2 ;;
    --minutes) minutes=$2; shift 2 ;;
    --run-dir) run_dir=$2; shift 2 ;;
    --capacity) capacity=$2; shift 2 ;;
    --resume) resume=1; shift ;;
    --domain) domain=(--domain "$2"); shift 2 ;;
    -h|--help) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "soak.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$actors" =~ ^[0-9]+$ && "$minutes" =~ ^[0-9]+$ && "$minutes" -gt 0 && "$capacity" =~ ^[0-9]+$ ]] \
  || { echo "soak.sh: --actors, --minutes and --capacity need numbers" >&2; exit 2; }
cd "$root"
if [ "$resume" = 1 ]; then
  [ -d "$run_dir/checkpoint" ] || { echo "soak.sh: --resume needs an earlier soak in $run_dir" >&2; exit 2; }
  aside=$(date +%s)
  for d in logs soak; do [ -e "$run_dir/$d" ] && mv "$run_dir/$d" "$run_dir/$d.$aside"; done
else
  [ -e "$run_dir" ] && { echo "soak.sh: $run_dir exists; give a fresh --run-dir" >&2; exit 2; }
fi
"$here/setup.sh" >/dev/null
mkdir -p "$run_dir/soak"
train=() again=()
if [ "$resume" = 1 ]; then
  again=(--resume)  # the run's own config copies, capacity included
elif [ "$capacity" -gt 0 ]; then
  sed "s/^\(  capacity_transitions:\) *[0-9]*/\1 $capacity/" deploy/config/train.yaml >"$run_dir/soak/train.yaml"
  grep -q "^  capacity_transitions: $capacity\b" "$run_dir/soak/train.yaml" \
    || { echo "soak.sh: no replay.capacity_transitions in deploy/config/train.yaml" >&2; exit 1; }
  train=(--train-config "$run_dir/soak/train.yaml")
fi

# Resident memory of the run's processes (their command lines name run_dir).
sample_rss() {
  while true; do
    local now; now=$(date +%s)
    for pid in $(pgrep -f -- "--run-dir $run_dir" || true); do
      local cmd exe id rss
      cmd=$(tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline") || continue
      exe=$(basename "${cmd%% *}")
      case "$exe" in replay|learner|actor|evaluator) ;; *) continue ;; esac
      id=$(sed -n 's/.*--id \([0-9]*\).*/\1/p' <<<"$cmd")
      rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || continue
      [ -n "$rss" ] && echo "$now $exe${id} $pid $rss"
    done >>"$run_dir/soak/rss.tsv"
    sleep 5
  done
}
sample_rss &
sampler=$!
"$build_dir/tools/monitor" --run-dir "$run_dir" "${domain[@]}" --log-lines \
  --status-log "$run_dir/soak/status.jsonl" >/dev/null 2>&1 &
status=$!
trap 'kill "$sampler" "$status" 2>/dev/null || true' EXIT
"$here/run_local.sh" --actors "$actors" --run-dir "$run_dir" --duration $((minutes * 60)) --no-build \
  "${again[@]}" "${train[@]}" "${domain[@]}"
kill "$sampler" "$status" 2>/dev/null || true
wait "$sampler" "$status" 2>/dev/null || true
/usr/bin/python3 "$here/soak_report.py" "$run_dir" --actors "$actors"
