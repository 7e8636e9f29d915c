#!/usr/bin/env bash
# The imitation ceiling of agent variants: each variant is train.yaml with
# some agent/observation keys changed, trained on the demonstration file
# alone (tools/offline_train, one process per variant, two at a time), then
# scored by tools/evaluate on --suites with --episodes each. Prints one
# table line per variant; everything lands in OUT/NAME/.
#
#   deploy/offline_sweep.sh [--out runs/sweep] [--updates 8000]
#       [--suites r9,c9] [--episodes 100] [--cluster-config F]
#       NAME=KEY:VALUE[+KEY:VALUE...] ...
# e.g. deploy/offline_sweep.sh base=margin_weight:0 margin=margin_weight:1 \
#        unfiltered=margin_weight:1+bc_demo_unfiltered:true
# KEY is a key of train.yaml's agent or observation section, written as it
# is there (ego_channels:[true,true,true,true,false] for a list, no spaces).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}
out=runs/sweep updates=8000 suites=r9,c9 episodes=100 cluster=()
variants=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --updates) updates=$2; shift 2 ;;
    --suites) suites=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --cluster-config) cluster=(--cluster-config "$2"); shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *=*) variants+=("$1"); shift ;;
    *) echo "offline_sweep.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#variants[@]} -gt 0 ] || { echo "offline_sweep.sh: no variant (NAME=KEY:VALUE+...)" >&2; exit 2; }
cd "$root"
mkdir -p "$out"

# train.yaml with the variant's keys replaced; fails naming a key it lacks.
make_config() {
  local spec=$1 file=$2
  cp deploy/config/train.yaml "$file"
  local IFS=+
  for kv in $spec; do
    local key=${kv%%:*} value=${kv#*:}
    grep -qE "^  $key:" "$file" || { echo "offline_sweep.sh: train.yaml has no key '$key'" >&2; return 1; }
    sed -i -E "s|^(  $key:) *[^#]*(#.*)?$|\\1 ${value//,/, } \\2|" "$file"
  done
}

run_variant() {
  local name=$1 dir=$out/$1
  mkdir -p "$dir"
  "$build_dir/tools/offline_train" --out "$dir" --updates "$updates" --eval-every "$updates" \
    --suites "$suites" --episodes 20 --train-config "$dir/variant.yaml" "${cluster[@]}" \
    >"$dir/train.log" 2>&1
  "$build_dir/tools/evaluate" --checkpoint "$dir/checkpoint" --suites "$suites" \
    --episodes "$episodes" >"$dir/eval.txt" 2>&1
}

pids=()
for v in "${variants[@]}"; do
  name=${v%%=*}
  mkdir -p "$out/$name"
  make_config "${v#*=}" "$out/$name/variant.yaml"
  run_variant "$name" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done
for v in "${variants[@]}"; do
  name=${v%%=*}
  printf '%s (%s): %s\n' "$name" "${v#*=}" "$(tail -n 1 "$out/$name/eval.txt")"
done
