#!/usr/bin/env bash
# End to end on one host with real processes: replay, learner and 2 actors,
# then an evaluator that joins late. Passes when
#  - the learner makes 150 updates and both actors act on weights v5+;
#  - the late evaluator's first weights are the current ones (not v1) and it
#    scores a later version;
#  - after a clean stop, what each actor published equals what the replay
#    received from it, with no batch lost or duplicated;
#  - weights of another architecture from a foreign publisher are refused
#    (logged) and training goes on;
#  - a resumed learner continues from its checkpoint's update count;
#  - evaluate scores the checkpoint with the train.yaml the learner wrote;
#    the learner also wrote the cluster settings it ran with.
#   tests/cluster/e2e_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: e2e_test.sh BUILD_DIR}
id=$$
domain=$((1 + (id + 53) % 232))
dir=$(mktemp -d /tmp/flatslide_e2e.XXXXXX)
name=e2e_test
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {domain_id: $domain, topic_prefix: "e2e$id"}
replay: {demo_episodes: 4, demo_file: "$dir/b_d.replay", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
evaluator: {every_versions: 3, suites: [r3], episodes_per_suite: 2}
YAML

start replay "$build/replay/replay"
start learner "$build/learner/learner"
start actor0 "$build/actor/actor" --id 0
start actor1 "$build/actor/actor" --id 1
monitor --until-updates 150 --until-weights 5 --actors 2 || fail "training did not advance"

start evaluator "$build/evaluator/evaluator"
for _ in $(seq 60); do grep -q 'v[0-9]* r3: success' "$dir/evaluator.log" && break; sleep 1; done
first=$(grep -o 'first weights: v[0-9]*' "$dir/evaluator.log" | grep -o '[0-9]*$')
[ -n "$first" ] && [ "$first" -gt 1 ] || fail "the late evaluator did not get the current weights"
grep -q 'v[0-9]* r3: success' "$dir/evaluator.log" || fail "the evaluator scored nothing"
echo "e2e_test: late evaluator's first weights v$first; $(grep -o 'v[0-9]* r3: success.*' "$dir/evaluator.log" | head -n 1)"

# A foreign publisher on the weights topic (another architecture): the
# actors refuse its packets, log why, and training goes on. It publishes
# for 10 s (an actor starved of CPU, the suite beside a training run, may
# poll only after the learner's newer packets have pushed 2 s worth of
# foreign ones out of its reader's history) and exits by itself, as it
# always did (killed as soon as actor0 had refused one, the actors once did
# not reach the learner's next weights within 90 s; not understood).
"$build/tests/transport/transport_probe" publish --domain "$domain" --prefix "e2e$id" --seconds 10 \
  >"$dir/probe.log" 2>&1 &
pid[probe]=$!
for _ in $(seq 60); do grep -q 'refused weights .*architecture differs' "$dir/actor0.log" && break; sleep 0.5; done
wait "${pid[probe]}" 2>/dev/null; unset "pid[probe]"
grep -q 'refused weights .*architecture differs' "$dir/actor0.log" || fail "the actor took foreign weights"
monitor --until-weights "$(( first + 3 ))" --actors 2 || fail "training stopped after the foreign weights"
echo "e2e_test: foreign weights refused: $(grep -o 'refused weights v[0-9]*' "$dir/actor0.log" | head -n 1)"

stop actor0; stop actor1
# The actors' last batches may still be in flight. Nothing to poll: the
# replay tallies what it received only when it stops, so a fixed grace.
sleep 1
stop replay
published=$(cat "$dir/actor0.log" "$dir/actor1.log" | grep -o 'published [0-9]* transitions' | awk '{s += $2} END {print s + 0}')
received=$(grep -o 'received from actor [0-9]*: [0-9]* transitions' "$dir/replay.log" | awk '{s += $5} END {print s + 0}')
echo "e2e_test: actors published $published transitions, the replay received $received"
[ "$published" = "$received" ] && [ "$published" -gt 0 ] || fail "published != received"
grep -q 'lost batches 0, duplicates 0' "$dir/replay.log" || fail "batches were lost or duplicated"
grep -q "demonstrations written to $dir/b_d.replay" "$dir/replay.log" || fail "the replay did not write replay.demo_file"

stop learner
at=$(grep -o 'checkpoint at update [0-9]*' "$dir/learner.log" | tail -n 1 | grep -o '[0-9]*$')
start learner "$build/learner/learner" --resume
for _ in $(seq 20); do grep -q 'resumed' "$dir/learner.log" && break; sleep 0.5; done
grep -q "resumed .* at update $at," "$dir/learner.log" || fail "the learner did not resume at update $at"
echo "e2e_test: learner resumed at update $at"

# The learner wrote its settings beside the checkpoint; evaluate reads them.
"$build/tools/evaluate" --checkpoint "$dir/run/checkpoint" --suites r3 --episodes 1 \
  >"$dir/evaluate.out" 2>"$dir/evaluate.err" || fail "evaluate could not score the checkpoint"
grep -q "agent settings from $dir/run/train.yaml" "$dir/evaluate.err" \
  || fail "evaluate did not read the run's train.yaml"
grep -q "^  domain_id: $domain\$" "$dir/run/cluster.yaml" \
  || fail "the learner did not write the run's cluster settings to run/cluster.yaml"

# A fresh replay takes B_d from the file the first one wrote.
start replay2 "$build/replay/replay"
for _ in $(seq 20); do grep -q 'in B_d, from' "$dir/replay2.log" && break; sleep 0.5; done
grep -q "4 demonstrations (.*), [0-9]* transitions in B_d, from $dir/b_d.replay" "$dir/replay2.log" \
  || fail "a fresh replay did not load replay.demo_file"
echo "e2e_test: a fresh replay loaded $(grep -o '[0-9]* transitions in B_d, from' "$dir/replay2.log"); passed"
