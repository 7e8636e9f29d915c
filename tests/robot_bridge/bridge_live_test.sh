#!/usr/bin/env bash
# deploy/run_local.sh --bridge sim: the robot bridge runs in the simulated
# lab beside training, on the live weights: it logs the version it acts on
# and finishes episodes into RUN_DIR/bridge/steps.jsonl, the progress line
# lists it (its heartbeat); killed with -9, it is restarted by run_local.sh
# and acts again on weights not older than before; TERM stops it with the
# rest (exit 0).
#   tests/robot_bridge/bridge_live_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: bridge_live_test.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
id=$$
domain=$((1 + (id + 57) % 232))
dir=$(mktemp -d /tmp/flatslide_bridge_live.XXXXXX)
fail() { echo "bridge_live_test: FAILED: $*"; tail -n 20 "$dir/run/logs/bridge.log" "$dir/run_local.log" 2>/dev/null; exit 1; }
cleanup() {
  [ -n "${run_local:-}" ] && kill -TERM "$run_local" 2>/dev/null && wait "$run_local" 2>/dev/null
  pkill -9 -f "$dir/" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {domain_id: $domain, topic_prefix: "bridgelive$id"}
replay: {demo_episodes: 4, demo_file: "", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
YAML
FLATSLIDE_BUILD_DIR=$build "$root/deploy/run_local.sh" --actors 1 --no-build --no-evaluator --bridge sim \
  --cluster-config "$dir/cluster.yaml" >"$dir/run_local.log" 2>&1 &
run_local=$!
for _ in $(seq 120); do
  grep -q '"type": "episode"' "$dir/run/bridge/steps.jsonl" 2>/dev/null && break
  sleep 1
done
grep -q '"type": "episode"' "$dir/run/bridge/steps.jsonl" 2>/dev/null || fail "no bridge episode within 120 s"
grep -q 'acting on weights v[0-9]' "$dir/run/logs/bridge.log" || fail "the bridge never took live weights"
grep -m 1 "acting on weights" "$dir/run/logs/bridge.log"
grep -q "bridge0" "$dir/run_local.log" || fail "the progress line does not list the bridge"
grep -m 1 '"type": "episode"' "$dir/run/bridge/steps.jsonl"

latest_version() { grep -o 'acting on weights v[0-9]*' "$dir/run/logs/bridge.log" | grep -o '[0-9]*$' | sort -n | tail -n 1; }
episodes() { grep -c '"type": "episode"' "$dir/run/bridge/steps.jsonl"; }
before=$(latest_version) had=$(episodes)
bridge_pid=$(pgrep -f "robot_bridge/robot_bridge .*$dir/" | head -n 1)
[ -n "$bridge_pid" ] || fail "no bridge process to kill"
kill -9 "$bridge_pid"
echo "bridge_live_test: kill -9 bridge (it had acted on v$before, $had episodes)"
for _ in $(seq 120); do
  [ "$(grep -c 'bridge exited with status' "$dir/run/logs/bridge.log")" -ge 1 ] \
    && [ "$(episodes)" -gt "$had" ] && break
  sleep 1
done
grep -q 'bridge exited with status' "$dir/run/logs/bridge.log" || fail "run_local.sh did not restart the killed bridge"
[ "$(episodes)" -gt "$had" ] || fail "the restarted bridge finished no episode within 120 s"
after=$(grep -o 'acting on weights v[0-9]*' "$dir/run/logs/bridge.log" | tail -n 1 | grep -o '[0-9]*$')
[ "$after" -ge "$before" ] || fail "the restarted bridge acts on v$after, older than v$before"
echo "bridge_live_test: the restarted bridge acts on v$after"
kill -TERM "$run_local"
wait "$run_local"
status=$?
run_local=""
[ "$status" = 0 ] || fail "run_local.sh exited with $status after TERM"
echo "bridge_live_test: passed"
