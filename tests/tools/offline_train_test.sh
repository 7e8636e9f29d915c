#!/usr/bin/env bash
# offline_train on a demonstration file of 4 episodes made by record_demos:
# it reads the file, trains, scores, and writes what evaluate reads back
# (whose parts of a suite, --from, add up to the whole); a
# demonstration file that does not match the settings is a clear error.
#   tests/tools/offline_train_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: offline_train_test.sh BUILD_DIR}
dir=$(mktemp -d /tmp/flatslide_offline.XXXXXX)
trap 'rm -rf "$dir"' EXIT
fail() { echo "offline_train_test: $*" >&2; exit 1; }
cat >"$dir/cluster.yaml" <<YAML
replay: {demo_episodes: 4, demo_file: "$dir/b_d.replay"}
YAML
"$build/tools/record_demos" --cluster-config "$dir/cluster.yaml" --threads 1 \
  >"$dir/record.log" 2>&1 || fail "record_demos failed: $(tail -3 "$dir/record.log")"
"$build/tools/offline_train" --cluster-config "$dir/cluster.yaml" --out "$dir/out" \
  --updates 40 --batch 16 --eval-every 20 --suites r3 --episodes 2 >"$dir/train.log" 2>&1 \
  || fail "offline_train failed: $(tail -3 "$dir/train.log")"
grep -q "transitions of 4 demonstrations from $dir/b_d.replay" "$dir/train.log" \
  || fail "offline_train did not read the 4 demonstrations"
[ "$(grep -c '"type":"eval"' "$dir/out/metrics.jsonl")" = 2 ] || fail "not 2 evaluations in metrics.jsonl"
grep -q '"type":"update"' "$dir/out/metrics.jsonl" || fail "no update line in metrics.jsonl"
"$build/tools/evaluate" --checkpoint "$dir/out/checkpoint" --suites r3 --episodes 2 \
  >"$dir/eval.log" 2>&1 || fail "evaluate could not score the checkpoint: $(tail -3 "$dir/eval.log")"
grep -q "agent settings from $dir/out/train.yaml" "$dir/eval.log" \
  || fail "evaluate did not read offline_train's train.yaml"
# Parts of a suite scored apart (--from) add up to the whole pass.
for part in "0 4" "0 2" "2 2"; do
  set -- $part
  "$build/tools/evaluate" --checkpoint "$dir/out/checkpoint" --suites r3 --from "$1" --episodes "$2" \
    2>/dev/null | tail -n 1 >"$dir/part_$1_$2.json" || fail "evaluate --from $1 --episodes $2 failed"
done
/usr/bin/python3 - "$dir" <<'PY' || fail "the parts of r3 do not add up to the whole"
import json, sys
d = sys.argv[1]
whole, a, b = (json.load(open(f"{d}/part_{p}.json")) for p in ("0_4", "0_2", "2_2"))
keys = ("episodes_r3", "successes_r3", "action_sum_r3", "success_action_sum_r3")
assert whole["episodes_r3"] == 4, whole
assert all(whole[k] == a[k] + b[k] for k in keys), (whole, a, b)
PY
if "$build/tools/evaluate" --checkpoint "$dir/out/checkpoint" --suites r3 --from 100 \
  >"$dir/from.log" 2>&1; then
  fail "evaluate --from 100 scored a suite of 100 scenes"
fi
grep -q "suite r3 has 100 scenes" "$dir/from.log" || fail "--from 100's error does not name the suite"
cat >"$dir/other.yaml" <<YAML
replay: {demo_episodes: 5, demo_file: "$dir/b_d.replay"}
YAML
if "$build/tools/offline_train" --cluster-config "$dir/other.yaml" --out "$dir/out2" \
  --updates 1 >"$dir/other.log" 2>&1; then
  fail "a demonstration file of 4 episodes was taken for 5"
fi
grep -q "b_d.replay" "$dir/other.log" || fail "the mismatch error does not name the file"
echo "offline_train_test: passed"
