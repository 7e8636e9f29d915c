#!/usr/bin/env bash
# One machine's part of a run across a lab's machines: reads the lab file
# (hosts, addresses, roles; deploy/config/lab.example.yaml), writes this
# host's cluster file (the lab's cluster_config with every host as a DDS
# peer and this host's address; build/tools/lab_host) and runs
# deploy/run_local.sh with this host's roles and actor ids: the same
# supervision (a log per process, restarts with --resume, the progress
# line, Ctrl-C with a final checkpoint on the learner's host). Run the same
# command on every machine of the lab, the replay's and learner's first.
#
#   deploy/run_host.sh --lab FILE [--host NAME] [run_local.sh options:
#                      --resume --run-dir DIR --duration S --no-build --demos-first
#                      --config F --train-config F]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
lab="" host=$(hostname -s) pass=() build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --lab) lab=$2; shift 2 ;;
    --host) host=$2; shift 2 ;;
    --no-build) build=0; pass+=("$1"); shift ;;
    --actors|--roles|--first-actor|--cluster-config|--bridge|--no-evaluator)
      echo "run_host.sh: $1 comes from the lab file" >&2; exit 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) pass+=("$1"); shift ;;
  esac
done
[ -n "$lab" ] || { echo "run_host.sh: --lab FILE is required (see --help)" >&2; exit 2; }
[ -f "$lab" ] || { echo "run_host.sh: lab file '$lab' not found" >&2; exit 2; }
[ "$build" = 1 ] && "$here/setup.sh" >/dev/null
mkdir -p "$root/runs"
cluster_file=$root/runs/lab_$host.cluster.yaml
plan=$("$build_dir/tools/lab_host" --lab "$lab" --host "$host" --cluster-out "$cluster_file")
roles=$(sed -n 's/^roles=//p' <<<"$plan")
actors=$(sed -n 's/^actors=//p' <<<"$plan")
first=$(sed -n 's/^first_actor=//p' <<<"$plan")
roles=${roles//bridge_sim/bridge}
[ "$actors" -gt 0 ] && roles=${roles:+$roles,}actors
ids=""
[ "$actors" -gt 0 ] && ids=" (actor ids $first to $((first + actors - 1)))"
echo "run_host.sh: host $host runs ${roles//,/, }$ids" >&2
exec "$here/run_local.sh" --roles "$roles" --actors "$actors" --first-actor "$first" \
  --cluster-config "$cluster_file" "${pass[@]}"
