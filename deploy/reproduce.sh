#!/usr/bin/env bash
# Reproduces the paper's Tables 1 to 3 and Figure 4, every method on equal
# terms (deploy/reproduce/reproduce.py; docs/learning.md "Reproducing the
# paper"): trains each run with deploy/run_local.sh --actors 2 for --budget
# minutes, scores it on its suites (100 episodes each), keeps its figures
# in results/runs/<id>.json, and writes results/table1.md, table2.md,
# table3.md (nine-object weights through the robot bridge in the simulated
# lab) and fig4.png. Rerun the same command to continue after a stop;
# finished runs are never repeated.
#
#   deploy/reproduce.sh table1|table2|fig4|table3|all [--budget MIN] [--seeds N]
#                       [--seeds-small N] [--episodes N] [--bridge-episodes N] [--max-runs N]
#                       [--only ID] [--domain N]
#   deploy/reproduce.sh list|report
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# Debian's interpreter: its modules are the ones setup.sh installs (a python3
# earlier on PATH, e.g. pyenv's, may lack them).
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" -c 'import yaml, matplotlib' 2>/dev/null \
  || { echo "reproduce.sh: python3-yaml and python3-matplotlib are missing (deploy/setup.sh installs them)" >&2; exit 1; }
case " $* " in
  *" list "*|*" report "*|*" -h "*|*" --help "*) ;;
  *) "$here/setup.sh" >/dev/null ;;
esac
exec "$py" "$here/reproduce/reproduce.py" "$@"
