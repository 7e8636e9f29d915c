#!/usr/bin/env bash
# deploy/reproduce.sh end to end on short runs (label "long", about 7
# minutes): a baseline (no demonstrations to record) trained for one
# minute by run_local.sh, interrupted and resumed on the way, scored on 5
# episodes per suite; its result file and the tables name it; a second
# call trains nothing again. Then Table 3
# of a one-minute nine-object baseline: its weights through the robot
# bridge in the simulated lab and the evaluator, 2 scenes of r9, c9, n9.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
id=pdqn_paper_n3_noalg1_er_s1
# A domain of its own: a training run beside it keeps domain 0.
args=(table1 --only "$id" --budget 1 --episodes 5 --results "$tmp/results" --work "$tmp/work"
      --domain $((100 + $$ % 100)))
# Interrupted 20 s into its training (SIGTERM, as a Ctrl-C): no result,
# a checkpoint, the seconds done kept; the rerun resumes for the rest.
FLATSLIDE_BUILD_DIR=${1:-$root/build} "$root/deploy/reproduce.sh" "${args[@]}" 2>"$tmp/err" &
campaign=$!
trained=$tmp/work/$id/trained_s
for _ in $(seq 240); do
  [ "$(cat "$trained" 2>/dev/null || echo 0)" -ge 20 ] && break
  kill -0 $campaign 2>/dev/null || break
  sleep 1
done
kill -TERM $campaign
status=0; wait $campaign || status=$?
[ "$status" = 130 ] || { cat "$tmp/err"; echo "interrupted campaign exited $status, not 130" >&2; exit 1; }
[ ! -e "$tmp/results/runs/$id.json" ] || { echo "an interrupted run has a result" >&2; exit 1; }
test -d "$tmp/work/$id/checkpoint" || { echo "no checkpoint after the interrupt" >&2; exit 1; }
done_s=$(cat "$trained")
[ "$done_s" -ge 20 ] && [ "$done_s" -lt 60 ] || { echo "trained_s $done_s after the interrupt" >&2; exit 1; }
FLATSLIDE_BUILD_DIR=${1:-$root/build} "$root/deploy/reproduce.sh" "${args[@]}" 2>>"$tmp/err"
grep -q "resumed .* at update" "$tmp/work/$id/logs/learner.log" \
  || { echo "the rerun did not resume the learner's checkpoint" >&2; exit 1; }
test -s "$tmp/results/runs/$id.json" || { cat "$tmp/err"; echo "no result file" >&2; exit 1; }
/usr/bin/python3 - "$tmp/results/runs/$id.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["method"] == "pdqn" and r["objects"] == 3, r
assert 0 <= r["eval"]["success_r3"] <= 100 and "actions_c3" in r["eval"], r["eval"]
assert r["env_steps"] > 0 and r["updates"] > 0, r
PY
grep -q "Runs done: 1 of" "$tmp/results/table1.md"
began=$(date +%s)
FLATSLIDE_BUILD_DIR=${1:-$root/build} "$root/deploy/reproduce.sh" "${args[@]}" 2>>"$tmp/err"
[ $(( $(date +%s) - began )) -lt 30 ] || { echo "the finished run was trained again" >&2; exit 1; }

id9=pdqn_paper_n9_noalg1_er_s1
args9=(table3 --only "$id9" --budget 1 --episodes 3 --bridge-episodes 2 --results "$tmp/results"
       --work "$tmp/work" --domain $((100 + $$ % 100)))
FLATSLIDE_BUILD_DIR=${1:-$root/build} "$root/deploy/reproduce.sh" "${args9[@]}" 2>>"$tmp/err" \
  || { cat "$tmp/err"; exit 1; }
/usr/bin/python3 - "$tmp/results/runs/$id9.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["table3"]
assert t["episodes"] == 2, t
for side in ("bridge", "evaluator"):
    for suite in ("r9", "c9", "n9"):
        assert 0 <= t[side][f"success_{suite}"] <= 100 and f"actions_{suite}" in t[side], t
PY
grep -q "| P-DQN | [0-9]" "$tmp/results/table3.md" || { cat "$tmp/results/table3.md"; exit 1; }
echo "reproduce_smoke_test: ok"
