#!/usr/bin/env bash
# One seed of the learning campaign, start to figures: trains the defaults
# with world seed N by deploy/run_local.sh --actors 2 for --minutes, then
# scores the final weights on the six suites (100 episodes each, two
# processes), tallies the steps of its r9 and c9 episodes (tools/step_tally)
# and draws the learning curve (tools/plot_metrics). Every figure lands in
# RUN_DIR: eval_r.txt, eval_c.txt (last line JSON: success_, actions_,
# actions_success_<suite>), tally.txt, curve.png, logs/. --post-only redoes
# the scoring of a run that is already trained. --demos-first records the
# seed's demonstration file before training (run_local.sh --demos-first:
# cluster.yaml's replay.demo_file, replaced when made for another seed;
# about 20 minutes on both cores, nothing when it matches), so that every
# seed starts with all of B_d; without it a seed whose file does not match
# records B_d while it trains, and seeds are not comparable.
#
#   deploy/campaign.sh --seed N [--minutes 120] [--run-dir runs/seedN]
#                      [--episodes 100] [--post-only] [--demos-first]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build_dir=${FLATSLIDE_BUILD_DIR:-$root/build}

seed="" minutes=120 run_dir="" episodes=100 post_only=0 demos_first=""
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed=$2; shift 2 ;;
    --minutes) minutes=$2; shift 2 ;;
    --run-dir) run_dir=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --post-only) post_only=1; shift ;;
    --demos-first) demos_first=--demos-first; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "campaign.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "campaign.sh: --seed needs a number, got '$seed'" >&2; exit 2; }
[[ "$minutes" =~ ^[0-9]+$ ]] && [ "$minutes" -gt 0 ] \
  || { echo "campaign.sh: --minutes needs a positive number, got '$minutes'" >&2; exit 2; }
[[ "$episodes" =~ ^[0-9]+$ ]] && [ "$episodes" -gt 0 ] \
  || { echo "campaign.sh: --episodes needs a positive number, got '$episodes'" >&2; exit 2; }
run_dir=${run_dir:-runs/seed$seed}
cd "$root"

if [ "$post_only" = 0 ]; then
  [ -e "$run_dir" ] && { echo "campaign.sh: $run_dir exists (--post-only scores it)" >&2; exit 2; }
  mkdir -p "$run_dir"
  # The defaults with only the seed changed.
  sed -E "s/^seed: *[0-9]+/seed: $seed/" deploy/config/default.yaml >"$run_dir/seed.yaml"
  grep -q "^seed: $seed\b" "$run_dir/seed.yaml" || { echo "campaign.sh: no seed line in default.yaml" >&2; exit 1; }
  "$here/setup.sh" >/dev/null
  # shellcheck disable=SC2086
  "$here/run_local.sh" --actors 2 --run-dir "$run_dir" --duration $((minutes * 60)) --no-build $demos_first \
    --config "$run_dir/seed.yaml"
fi

[ -d "$run_dir/checkpoint" ] || { echo "campaign.sh: no checkpoint in $run_dir" >&2; exit 1; }
world=(--config "$run_dir/config/default.yaml")
echo "campaign.sh: scoring $run_dir/checkpoint ($episodes episodes per suite)" >&2
"$build_dir/tools/evaluate" --checkpoint "$run_dir/checkpoint" "${world[@]}" --episodes "$episodes" \
  --suites r3,r6,r9 >"$run_dir/eval_r.txt" 2>&1 &
eval_r=$!
"$build_dir/tools/evaluate" --checkpoint "$run_dir/checkpoint" "${world[@]}" --episodes "$episodes" \
  --suites c3,c6,c9 >"$run_dir/eval_c.txt" 2>&1 &
eval_c=$!
wait "$eval_r" && wait "$eval_c" || { echo "campaign.sh: evaluate failed (see $run_dir/eval_*.txt)" >&2; exit 1; }
"$build_dir/tools/step_tally" --checkpoint "$run_dir/checkpoint" "${world[@]}" --suites r9,c9 \
  --episodes "$episodes" >"$run_dir/tally.txt" 2>&1
"$build_dir/tools/plot_metrics" "$run_dir/metrics.jsonl" --out "$run_dir/curve.png" \
  --title "$run_dir, seed $seed" >/dev/null
tail -n 1 "$run_dir/eval_r.txt" "$run_dir/eval_c.txt"
grep -v '^{' "$run_dir/tally.txt" | grep -E '_(step_limit|success):'
echo "campaign.sh: figures in $run_dir (eval_r.txt, eval_c.txt, tally.txt, curve.png)" >&2
