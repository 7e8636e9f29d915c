#!/usr/bin/env bash
# deploy/run_local.sh keeps its own copies of the settings: after it has
# started, a key its binaries do not know is added to the cluster file it was
# given and an actor is killed with -9; run_local.sh restarts the actor, which
# reads RUN_DIR/config/ (not the edited file), rejoins and acts on new
# weights, and a TERM then stops the run cleanly (exit 0, final checkpoint).
# Then a TERM during --demos-first's recording of B_d stops it at once.
#   tests/cluster/run_local_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: run_local_test.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
id=$$
domain=$((1 + (id + 171) % 232))
dir=$(mktemp -d /tmp/flatslide_run_local.XXXXXX)
name=run_local_test
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
# run_local.sh in the background ignores SIGINT: TERM it (it stops its
# children), then remove whatever is left of this test's processes.
stop_run_local() {
  if [ -n "${pid[run_local]:-}" ]; then
    kill -TERM "${pid[run_local]}" 2>/dev/null
    wait_exit 10 "${pid[run_local]}" || echo "$name: run_local.sh still running 10 s after TERM"
  fi
  pkill -9 -f "$dir/"
  cleanup
}
trap stop_run_local EXIT
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {domain_id: $domain, topic_prefix: "runlocal$id"}
replay: {demo_episodes: 4, demo_file: "$dir/b_d.replay", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
YAML
snap_monitor() {  # monitor against the run's own copy of the settings
  "$build/tools/monitor" --cluster-config "$dir/run/config/cluster.yaml" --log-lines --timeout 90 "$@" 2>&1 | tail -n 1
  return "${PIPESTATUS[0]}"
}

FLATSLIDE_BUILD_DIR=$build "$root/deploy/run_local.sh" --actors 2 --no-build --no-evaluator \
  --cluster-config "$dir/cluster.yaml" >"$dir/run_local.log" 2>&1 &
pid[run_local]=$!
for _ in $(seq 60); do [ -f "$dir/run/config/cluster.yaml" ] && break; sleep 1; done
cmp -s "$dir/cluster.yaml" "$dir/run/config/cluster.yaml" || fail "no copy of the cluster file in RUN_DIR/config"
snap_monitor --until-updates 60 || fail "no training at the start"

version=$(snap_monitor --until-updates 1 | grep -o 'w v[0-9]*' | grep -o '[0-9]*$')
[ -n "$version" ] || fail "no weights version in the progress line"
echo "not_a_key: 1" >>"$dir/cluster.yaml"
actor1=$(pgrep -f "actor/actor --id 1 .*$dir/run/config/cluster.yaml" | head -n 1)
[ -n "$actor1" ] || fail "actor1 is not running with the run's copy of the settings"
echo "run_local_test: cluster file edited; kill -9 actor1 ($actor1)"
kill -9 "$actor1"
for _ in $(seq 30); do grep -q 'actor1 exited' "$dir/run_local.log" && break; sleep 1; done
grep -q 'actor1 exited' "$dir/run_local.log" || fail "run_local.sh did not see actor1 die"
snap_monitor --until-weights $((version + 5)) --actors 2 || fail "the restarted actor1 did not rejoin"
grep -q 'not_a_key' "$dir/run/logs/actor1.log" && fail "the restarted actor read the edited file"

kill -TERM "${pid[run_local]}"
wait "${pid[run_local]}"; status=$?
unset "pid[run_local]"
[ "$status" = 0 ] || fail "run_local.sh exited with $status after TERM"
[ -d "$dir/run/checkpoint" ] || fail "no final checkpoint"

# A TERM while --demos-first records B_d stops the recording too (exit 130,
# no file written, no recorder left running).
sed -i 's/demo_episodes: 4,/demo_episodes: 100000,/' "$dir/cluster.yaml"
sed -i "/not_a_key/d" "$dir/cluster.yaml"
rm -f "$dir/b_d.replay" "$dir/b_d.replay.txt"
FLATSLIDE_BUILD_DIR=$build "$root/deploy/run_local.sh" --actors 2 --no-build --no-evaluator \
  --demos-first --run-dir "$dir/rec" --cluster-config "$dir/cluster.yaml" >"$dir/recording.log" 2>&1 &
pid[run_local]=$!
for _ in $(seq 100); do pgrep -f "record_demos .*$dir/rec/" >/dev/null && break; sleep 0.1; done
pgrep -f "record_demos .*$dir/rec/" >/dev/null || fail "no record_demos for --demos-first"
sleep 1
kill -TERM "${pid[run_local]}"
wait_exit 10 "${pid[run_local]}" || fail "run_local.sh still recording 10 s after TERM"
wait "${pid[run_local]}"; status=$?
unset "pid[run_local]"
[ "$status" = 130 ] || fail "run_local.sh exited with $status after TERM while recording"
pgrep -f "record_demos .*$dir/rec/" >/dev/null && fail "record_demos still running after the stop"
[ ! -e "$dir/b_d.replay" ] || fail "a cut recording wrote the demonstration file"
echo "run_local_test: passed"
