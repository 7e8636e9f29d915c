#!/usr/bin/env bash
# deploy/offline_sweep.sh on a demonstration file of 4 episodes: two
# variants train and are scored, their table lines name them and their
# keys, each variant's train.yaml holds its values; a key train.yaml lacks
# is a clear error.
#   tests/tools/offline_sweep_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: offline_sweep_test.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d /tmp/flatslide_sweep.XXXXXX)
trap 'rm -rf "$dir"' EXIT
fail() { echo "offline_sweep_test: $*" >&2; exit 1; }
cat >"$dir/cluster.yaml" <<YAML
replay: {demo_episodes: 4, demo_file: "$dir/b_d.replay"}
YAML
"$build/tools/record_demos" --cluster-config "$dir/cluster.yaml" --threads 1 \
  >"$dir/record.log" 2>&1 || fail "record_demos failed: $(tail -3 "$dir/record.log")"
export FLATSLIDE_BUILD_DIR=$build
"$root/deploy/offline_sweep.sh" --out "$dir/sweep" --updates 6 --suites r3 --episodes 2 \
  --cluster-config "$dir/cluster.yaml" base=margin_weight:0 \
  both=margin_weight:2+bc_demo_unfiltered:true >"$dir/sweep.log" 2>&1 \
  || fail "the sweep failed: $(tail -5 "$dir/sweep.log")"
grep -q '^base (margin_weight:0): {"policy": "ours", "success_r3"' "$dir/sweep.log" \
  || fail "no table line for base: $(cat "$dir/sweep.log")"
grep -q '^both (margin_weight:2+bc_demo_unfiltered:true): {' "$dir/sweep.log" \
  || fail "no table line for both"
grep -qE '^  margin_weight: 2 ' "$dir/sweep/both/variant.yaml" || fail "margin_weight not set"
grep -qE '^  bc_demo_unfiltered: true ' "$dir/sweep/both/variant.yaml" || fail "bc_demo_unfiltered not set"
grep -q 'margin_weight: 2' "$dir/sweep/both/train.yaml" || fail "offline_train did not train with it"
if "$root/deploy/offline_sweep.sh" --out "$dir/bad" --updates 1 nokey=no_such_key:1 \
  >"$dir/bad.log" 2>&1; then
  fail "an unknown key was accepted"
fi
grep -q "train.yaml has no key 'no_such_key'" "$dir/bad.log" || fail "the error does not name the key"
echo "offline_sweep_test: passed"
