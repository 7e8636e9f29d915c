"""deploy/reproduce.sh: the paper's Tables 1 to 3 and Figure 4, by one command.

Trains every run the asked tables need (plan.py), one at a time with
deploy/run_local.sh, scores each on its suites with tools/evaluate, keeps
each finished run's figures in results/runs/<id>.json (committed: a later
session never trains it again), and writes results/table1.md,
results/table2.md, results/table3.md and results/fig4.png from whatever
runs are done. Table 3 drives each nine-object run's weights through the
robot bridge in the simulated lab (runner.py through_bridge).
Rerunning the command continues where it stopped (a run in progress
resumes from its checkpoint for the rest of its budget).
"""
import argparse
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plan import TABLES, plan  # noqa: E402
import report  # noqa: E402
from progress import Progress, scoring_minutes  # noqa: E402
from runner import Runner  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def parse(argv):
    p = argparse.ArgumentParser(prog="deploy/reproduce.sh", description=__doc__.split("\n\n")[0])
    p.add_argument("what", nargs="+", choices=TABLES + ("all", "report", "list"),
                   help="tables to reproduce; report: only redraw from results/runs; "
                        "list: the planned runs and which are done")
    p.add_argument("--budget", type=float, default=30, help="minutes of training per run (30)")
    p.add_argument("--seeds", type=int, default=2, help="seeds at nine objects (2)")
    p.add_argument("--seeds-small", type=int, default=1, help="seeds at three and six objects (1)")
    p.add_argument("--episodes", type=int, default=100, help="episodes per suite when scoring")
    p.add_argument("--actors", type=int, default=2, help="actor processes per run (2)")
    p.add_argument("--bridge-episodes", type=int, default=20,
                   help="Table 3: scenes per suite through the bridge and the evaluator (20)")
    p.add_argument("--max-runs", type=int, default=0, help="stop after training this many (0: all)")
    p.add_argument("--only", default="", help="train only the planned run of this id (see list)")
    p.add_argument("--domain", type=int, default=0,
                   help="DDS domain of the runs (0; another run on this network needs another)")
    p.add_argument("--results", default=os.path.join(ROOT, "results"))
    p.add_argument("--work", default=os.path.join(ROOT, "runs", "reproduce"))
    a = p.parse_args(argv)
    if a.budget <= 0 or a.seeds < 1 or a.seeds_small < 1 or a.episodes < 1 or a.bridge_episodes < 1:
        p.error("--budget, --seeds, --seeds-small, --episodes and --bridge-episodes must be positive")
    return a


def tables_of(what):
    if "all" in what or "report" in what or "list" in what:
        return TABLES
    return tuple(t for t in TABLES if t in what)


def check_cores(actors):
    """One run fills the machine (its actors, one thread each, beside the
    learner, which the replay's rate limit paces to them), so runs go one
    at a time and a run's actors may not outnumber the cores."""
    cores = os.cpu_count() or 1
    if actors > cores:
        sys.exit(f"reproduce.sh: --actors {actors} needs {actors} cores (one thread each) and "
                 f"this machine has {cores}; runs go one at a time, so at most {cores} actors")
    return cores


def commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def list_runs(runs, runner):
    for r in runs:
        state = ("done, Table 3 pending" if runner.needs_table3(r)
                 else "done" if runner.done(r) else "pending")
        print(f"{state:<7} {r.id}")
    done = sum(runner.done(r) for r in runs)
    print(f"{done} of {len(runs)} runs done")


def main(argv):
    a = parse(argv)
    tables = tables_of(a.what)
    runs = plan(tables, a.seeds, a.seeds_small)
    runner = Runner(ROOT, a.work, a.results, int(a.budget * 60), a.actors, a.episodes, None,
                    a.domain, a.bridge_episodes if "table3" in tables else 0)
    if "list" in a.what:
        return list_runs(runs, runner)
    if "report" not in a.what:
        check_cores(a.actors)
        pending = [r for r in runs if not runner.done(r) and a.only in ("", r.id)]
        if a.only and not any(r.id == a.only for r in runs):
            sys.exit(f"reproduce.sh: no planned run '{a.only}' (deploy/reproduce.sh list)")
        if a.max_runs:
            pending = pending[:a.max_runs]
        progress = Progress(runs, pending, a.budget, scoring_minutes(runner, runs))
        runner.progress = progress
        head = commit()
        for run in [r for r in runs if runner.needs_table3(r) and a.only in ("", r.id)]:
            runner.add_table3(run)
            sys.stderr.write(f"\nreproduce: {run.id}: Table 3 added -> {runner.result_path(run)}\n")
        for i, run in enumerate(pending):
            progress.index = i
            began = time.time()
            runner.run(run, head)
            sys.stderr.write(f"\nreproduce: {run.id} done in {(time.time() - began) / 60:.1f} min"
                             f" -> {runner.result_path(run)}\n")
            progress.scoring = scoring_minutes(runner, runs)
            report.write(a.results, runs, tables)
    for path in report.write(a.results, runs, tables):
        print(path)


def stop_on_term(_signum, _frame):
    """SIGTERM stops the campaign as Ctrl-C does (the run in progress
    checkpoints; the same command continues)."""
    raise KeyboardInterrupt


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, stop_on_term)
    try:
        main(sys.argv[1:])
    except KeyboardInterrupt:
        sys.stderr.write("\nreproduce: stopped; the same command continues\n")
        sys.exit(130)
    except RuntimeError as e:
        sys.stderr.write(f"\nreproduce: {e}\n")
        sys.exit(1)
