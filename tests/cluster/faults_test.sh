#!/usr/bin/env bash
# Crash tolerance on one host (kill -9, then restart):
#  1. an actor is killed: the learner keeps updating from the other one;
#     the restarted actor rejoins and acts on new weights;
#  2. the learner is killed and restarted with --resume: it continues from
#     its last checkpoint (the log says which update) and keeps updating;
#  3. the replay service is killed and restarted with --resume: it reloads
#     its last snapshot, the batches the actors sent meanwhile are reported
#     lost in its log, and the learner keeps updating;
#  4. the evaluator is killed mid-run and restarted: it rejoins with the
#     current weights (not older than the last it had) and scores them,
#     and the learner keeps updating.
#   tests/cluster/faults_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: faults_test.sh BUILD_DIR}
id=$$
domain=$((1 + (id + 101) % 232))
dir=$(mktemp -d /tmp/flatslide_faults.XXXXXX)
name=faults_test
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {domain_id: $domain, discovery: multicast, topic_prefix: "faults$id"}
replay: {demo_episodes: 4, demo_file: "", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 40}
evaluator: {every_versions: 3, suites: [r3], episodes_per_suite: 2}
YAML
evals() { grep -c ' r3: success' "$dir/evaluator.log"; }
rejoined_evaluator() { [ "$(grep -c 'first weights' "$dir/evaluator.log")" -ge 2 ]; }
scored_again() { [ "$(evals)" -gt "$scored" ]; }
updates() { grep -o '"updates":[0-9]*' "$dir/run/metrics.jsonl" | tail -n 1 | cut -d: -f2; }

start replay "$build/replay/replay"
start learner "$build/learner/learner"
start actor0 "$build/actor/actor" --id 0
start actor1 "$build/actor/actor" --id 1
start evaluator "$build/evaluator/evaluator"
monitor --until-updates 60 || fail "no training at the start"

echo "faults_test: kill -9 actor1"
kill -9 "${pid[actor1]}"; wait "${pid[actor1]}" 2>/dev/null
monitor --until-updates 130 || fail "training stopped without actor1"
start actor1 "$build/actor/actor" --id 1
monitor --until-weights 16 --actors 2 || fail "the restarted actor1 did not rejoin"

echo "faults_test: kill -9 learner"
kill -9 "${pid[learner]}"; wait "${pid[learner]}" 2>/dev/null
start learner "$build/learner/learner" --resume
wait_for 30 "the restarted learner to log whether it resumed" \
  grep -qE 'resumed .* at update [0-9]|no checkpoint in .*: starting fresh' "$dir/learner.log"
resumed=$(grep -o 'resumed .* at update [0-9]*' "$dir/learner.log" | grep -o '[0-9]*$' | tail -n 1)
[ -n "$resumed" ] && [ "$resumed" -ge 40 ] || fail "the learner did not resume from a checkpoint"
echo "faults_test: learner resumed at update $resumed"
monitor --until-updates $((resumed + 60)) || fail "training did not continue after the learner restart"

echo "faults_test: kill -9 replay"
kill -9 "${pid[replay]}"; wait "${pid[replay]}" 2>/dev/null
sleep 2  # the point: the replay stays down while the actors send batches it will report lost
start replay "$build/replay/replay" --resume
now=$(updates)
monitor --until-updates $(( ${now:-0} + 60 )) || fail "training did not continue after the replay restart"
grep -q 'resumed the snapshot' "$dir/replay.log" || fail "the replay did not reload its snapshot"
grep -q 'batches lost' "$dir/replay.log" || fail "the batches sent while the replay was down were not reported"
grep 'batches lost' "$dir/replay.log" | head -n 2

echo "faults_test: kill -9 evaluator"
wait_for 90 "a first evaluation" grep -q ' r3: success' "$dir/evaluator.log" \
  || fail "the evaluator scored nothing"
had=$(grep -o 'first weights: v[0-9]*\|v[0-9]* r3: success' "$dir/evaluator.log" | grep -o '[0-9]*' | sort -n | tail -n 1)
kill -9 "${pid[evaluator]}"; wait "${pid[evaluator]}" 2>/dev/null
scored=$(evals)
start evaluator "$build/evaluator/evaluator"
wait_for 60 "the restarted evaluator's first weights" rejoined_evaluator || fail "the restarted evaluator got no weights"
rejoined=$(grep -o 'first weights: v[0-9]*' "$dir/evaluator.log" | tail -n 1 | grep -o '[0-9]*$')
[ "$rejoined" -ge "$had" ] || fail "the restarted evaluator began at v$rejoined, older than v$had"
echo "faults_test: evaluator rejoined at v$rejoined (had v$had)"
now=$(updates)
monitor --until-updates $(( ${now:-0} + 60 )) || fail "training did not continue after the evaluator restart"
wait_for 90 "a score by the restarted evaluator" scored_again || fail "the restarted evaluator scored nothing"
echo "faults_test: passed"
