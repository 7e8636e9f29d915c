#!/usr/bin/env bash
# Trains on one machine: the replay service, the learner, N actors and the
# evaluator as separate processes talking over DDS, with the default config
# (deploy/config/{default,train,cluster}.yaml). Shows one progress line;
# each process logs to RUN_DIR/logs/NAME.log. Ctrl-C (or --duration) stops
# everything cleanly: the learner writes a final checkpoint and the replay
# its snapshot. A process that dies is restarted with --resume (it rejoins
# from the last checkpoint/snapshot; the loss is logged). A fresh run's
# demonstration buffer B_d comes from replay.demo_file when it matches the
# settings; otherwise the replay records it on a thread of its own while
# training runs (B_d grows; the file is written when it is complete), or,
# with --demos-first, tools/record_demos makes the file on both cores first.
# Settings: a fresh run copies the three config files (those given, else
# deploy/config/'s) into RUN_DIR/config/, and every process, restarts and
# --resume included, reads those copies, so editing deploy/config/ during a
# run changes nothing in it. With --resume, a file given replaces its copy.
# --bridge sim also runs the robot bridge in the simulated lab on the live
# weights (suites r3, r6, r9 over and over; RUN_DIR/bridge/steps.jsonl).
# --secure LEVEL (auth, access, encrypt) runs every process with DDS-Security
# at that level, with the PKI of runs/security (deploy/security/make_pki.sh
# makes it when missing): the run's cluster.yaml copy gets transport.security.
# --roles runs only some of the processes (one machine's part of a lab run:
# deploy/run_host.sh sets it, and --first-actor, from a lab file).
#
#   deploy/run_local.sh --actors 2 [--resume] [--run-dir DIR] [--domain N]
#                       [--duration SECONDS] [--no-evaluator] [--no-build] [--demos-first]
#                       [--config F] [--train-config F] [--cluster-config F] [--bridge sim]
#                       [--roles replay,learner,actors,evaluator,bridge] [--first-actor K]
#                       [--secure auth|access|encrypt]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}

actors=2 resume="" run_dir="" domain="" duration=0 evaluator=1 build=1 demos_first=0 bridge=""
roles=replay,learner,actors,evaluator first_actor=0 secure=""
declare -A given=()
usage() { sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --actors) actors=$2; shift 2 ;;
    --resume) resume=--resume; shift ;;
    --run-dir) run_dir=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --no-evaluator) evaluator=0; shift ;;
    --no-build) build=0; shift ;;
    --demos-first) demos_first=1; shift ;;
    --config) given[world]=$2; shift 2 ;;
    --train-config) given[train]=$2; shift 2 ;;
    --cluster-config) given[cluster]=$2; shift 2 ;;
    --bridge) bridge=$2; shift 2 ;;
    --roles) roles=$2; shift 2 ;;
    --first-actor) first_actor=$2; shift 2 ;;
    --secure) secure=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run_local.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$actors" in ''|*[!0-9]*) echo "run_local.sh: --actors needs a number" >&2; exit 2 ;; esac
case "$first_actor" in ''|*[!0-9]*) echo "run_local.sh: --first-actor needs a number" >&2; exit 2 ;; esac
has_role() { [[ ",$roles," == *",$1,"* ]]; }
for r in ${roles//,/ }; do
  case "$r" in replay|learner|actors|evaluator|bridge) ;;
    *) echo "run_local.sh: --roles: '$r' is none of replay, learner, actors, evaluator, bridge" >&2; exit 2 ;;
  esac
done
case "$secure" in ''|auth|access|encrypt) ;;
  *) echo "run_local.sh: --secure takes auth, access or encrypt" >&2; exit 2 ;;
esac
has_role evaluator || evaluator=0
has_role bridge && bridge=sim
has_role actors || actors=0
case "$bridge" in ''|sim) ;; *) echo "run_local.sh: --bridge takes 'sim' (the real robot: build/robot_bridge/robot_bridge --live 1)" >&2; exit 2 ;; esac
[ "$build" = 1 ] && "$here/setup.sh" >/dev/null
cd "$root"
for f in "${given[@]}"; do
  [ -f "$f" ] || { echo "run_local.sh: config file '$f' not found" >&2; exit 2; }
done
cluster_file=${given[cluster]:-deploy/config/cluster.yaml}
run_dir=${run_dir:-$(sed -n 's/^run_dir: *"\{0,1\}\([^"#]*\)"\{0,1\}.*/\1/p' "$cluster_file" | head -n1)}
run_dir=${run_dir:-runs/cluster}
mkdir -p "$run_dir/logs"

# The run's own copies of its settings (see the header).
snap=$run_dir/config
declare -A default_file=([world]=default.yaml [train]=train.yaml [cluster]=cluster.yaml)
mkdir -p "$snap"
for key in world train cluster; do
  copy=$snap/${default_file[$key]}
  if [ -n "${given[$key]:-}" ]; then
    [ "$(realpath "${given[$key]}")" = "$(realpath -m "$copy")" ] || cp "${given[$key]}" "$copy"
  elif [ -z "$resume" ] || [ ! -f "$copy" ]; then
    cp "deploy/config/${default_file[$key]}" "$copy"
  fi
done
if [ -n "$secure" ]; then
  pki=$root/runs/security
  [ -f "$pki/ca_cert.pem" ] || "$here/security/make_pki.sh" "$pki" >&2
  # The run's own copy of cluster.yaml gets the level (Debian's python3-yaml).
  /usr/bin/python3 - "$snap/cluster.yaml" "$secure" "$pki" <<'PY'
import sys, yaml
path, level, pki = sys.argv[1:]
doc = yaml.safe_load(open(path)) or {}
transport = doc.get("transport") or {}
transport.update(security=level, security_dir=pki)
doc["transport"] = transport
open(path, "w").write("# run_local.sh --secure\n" + yaml.safe_dump(doc, sort_keys=False))
PY
fi
cfg=(--config "$snap/default.yaml" --train-config "$snap/train.yaml"
     --cluster-config "$snap/cluster.yaml")
common=("${cfg[@]}" --run-dir "$run_dir")
[ -n "$domain" ] && common+=(--domain "$domain")
# Eigen and OpenMP: one thread per process (2 cores are shared by all).
export OMP_NUM_THREADS=1

# --demos-first: the demonstration file made beforehand on both cores
# (nothing to do when it already matches the settings). Off by default: the
# learner's first update waited the 15-20 minutes the recording takes.
if [ -z "$resume" ] && [ "$demos_first" = 1 ] && has_role replay; then
  # In the background so that a stop (INT or TERM) during it stops it too.
  "$build_dir/tools/record_demos" "${cfg[@]}" --if-missing &
  recorder=$!
  trap 'kill -TERM "$recorder" 2>/dev/null; wait "$recorder" || true; echo "run_local.sh: stopped while recording B_d" >&2; exit 130' INT TERM
  wait "$recorder"
  trap - INT TERM
fi

declare -A pid cmd started fast_failures
start() {  # start NAME COMMAND...
  local name=$1; shift
  cmd[$name]="$*"
  started[$name]=$(date +%s)
  "$@" "${common[@]}" >>"$run_dir/logs/$name.log" 2>&1 &
  pid[$name]=$!
}
has_role replay && start replay "$build_dir/replay/replay" $resume
has_role learner && start learner "$build_dir/learner/learner" $resume
for ((i = first_actor; i < first_actor + actors; i++)); do
  start "actor$i" "$build_dir/actor/actor" --id "$i"
done
[ "$evaluator" = 1 ] && start evaluator nice -n 10 "$build_dir/evaluator/evaluator"
[ "$bridge" = sim ] && start bridge nice -n 10 "$build_dir/robot_bridge/robot_bridge" --sim 1 --live 1 --repeat 1 --pictures 0
"$build_dir/tools/monitor" "${common[@]}" 2> >(tee -a "$run_dir/logs/monitor.log" >&2) &
monitor=$!
echo "run_local.sh: ${!pid[*]}, run dir $run_dir, logs in $run_dir/logs (Ctrl-C stops)" >&2

stopping=0
stop_all() {
  stopping=1
  echo >&2
  echo "run_local.sh: stopping (final checkpoint and replay snapshot)" >&2
  if [ -n "${pid[learner]:-}" ]; then
    kill -INT "${pid[learner]}" 2>/dev/null || true
    wait "${pid[learner]}" 2>/dev/null || true
  fi
  for name in "${!pid[@]}"; do kill -INT "${pid[$name]}" 2>/dev/null || true; done
  for name in "${!pid[@]}"; do wait "${pid[$name]}" 2>/dev/null || true; done
  kill -INT "$monitor" 2>/dev/null || true
  wait "$monitor" 2>/dev/null || true
  echo "run_local.sh: stopped; checkpoint in $run_dir/checkpoint, replay snapshot in $run_dir/replay" >&2
}
trap 'stop_all; exit 0' INT TERM

began=$(date +%s)
while true; do
  sleep 1
  for name in "${!pid[@]}"; do
    if ! kill -0 "${pid[$name]}" 2>/dev/null; then
      status=0; wait "${pid[$name]}" || status=$?
      [ "$stopping" = 1 ] && continue
      if [ "$name" = learner ] && [ "$status" = 0 ]; then
        echo "run_local.sh: the learner finished (learner.max_updates reached)" >&2
        unset "pid[learner]"
        stop_all
        exit 0
      fi
      if [ $(( $(date +%s) - ${started[$name]} )) -lt 10 ]; then
        fast_failures[$name]=$(( ${fast_failures[$name]:-0} + 1 ))
      else
        fast_failures[$name]=0
      fi
      if [ "${fast_failures[$name]}" -ge 3 ]; then
        echo "run_local.sh: $name failed 3 times within 10 s of starting; giving up. Its log:" >&2
        tail -n 5 "$run_dir/logs/$name.log" >&2
        unset "pid[$name]"
        stop_all
        exit 1
      fi
      echo "$(date -u '+%F %T') run_local.sh: $name exited with status $status; restarting with --resume" \
        | tee -a "$run_dir/logs/$name.log" >&2
      # shellcheck disable=SC2086
      start "$name" ${cmd[$name]/ --resume/} $([ "$name" = replay ] || [ "$name" = learner ] && echo --resume)
    fi
  done
  if [ "$duration" -gt 0 ] && [ $(( $(date +%s) - began )) -ge "$duration" ]; then
    stop_all
    exit 0
  fi
done
