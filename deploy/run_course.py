#!/usr/bin/env python3
"""The course of a distributed run, from its files (Python 3 standard library).

Usage: deploy/run_course.py RUN_DIR [--after-updates N] [--last-versions V]
                            [--by-targets MINUTES]

- Curriculum, from RUN_DIR/logs/monitor.log: minutes at each mu, the first
  minute at each mu, and how often mu changed. A resumed run restarts the
  monitor's clock; the parts are added end to end.
- Episodes, from RUN_DIR/metrics.jsonl: per object count, how training
  episodes (not demo-state starts) with more than N updates behind them
  ended (success, fell, step_limit), in percent; where the episode lines say
  which were greedy (runs after commit 7f8c752), greedy and exploring
  episodes apart.
- With --by-targets: greedy episodes (not demo-state starts) per target
  count and window of MINUTES of the learner's clock (the "time" of the
  update lines before each episode's update count), how they ended.
- Evaluations, from RUN_DIR/evals.jsonl: per suite, the mean success over
  the evaluator's evaluations of weight versions within V of the last
  (default 1500), a steadier figure of the run's end than one snapshot.
"""
import bisect
import collections
import json
import re
import sys

LINE = re.compile(r"\[(\d\d):(\d\d):(\d\d)\] episodes \d+ \| updates (\d+).*?\| mu (\d+)")


def monitor_course(path):
    """(seconds since the run's start, mu) for every progress line."""
    points, base, previous = [], 0, -1
    for h, m, s, _updates, mu in LINE.findall(open(path, errors="replace").read()):
        t = int(h) * 3600 + int(m) * 60 + int(s)
        if t < previous:  # the clock restarted: a resumed part
            base += previous
        previous = t
        points.append((base + t, int(mu)))
    return points


def print_curriculum(points):
    at, first, changes = collections.defaultdict(float), {}, 0
    for (t0, mu0), (t1, mu1) in zip(points, points[1:]):
        at[mu0] += t1 - t0
        changes += mu0 != mu1
    for t, mu in points:
        first.setdefault(mu, t)
    print(f"run: {points[-1][0] / 60:.1f} min, mu changed {changes} times")
    for mu in sorted(at):
        print(f"mu {mu}: {at[mu] / 60:.1f} min in all, first at minute {first[mu] / 60:.1f}")


def ended(counts):
    """'N episodes; end share%, ...' of a Counter of episode ends."""
    total = sum(counts.values())
    shares = ", ".join(f"{k} {100 * v / total:.0f}%" for k, v in sorted(counts.items()))
    return f"{total} episodes; {shares}"


def print_episodes(path, after_updates):
    ends = collections.defaultdict(collections.Counter)
    for line in open(path):
        e = json.loads(line)
        if e.get("type") != "episode" or e["demo_start"] or e["updates"] <= after_updates:
            continue
        kind = {True: "greedy", False: "exploring"}.get(e.get("greedy"), "training")
        ends[(kind, e["objects"])][e["end"]] += 1
    print(f"training episodes after update {after_updates} (no demo-state starts):")
    for kind, n in sorted(ends):
        print(f"{kind}, {n} objects: {ended(ends[(kind, n)])}")


def print_by_targets(path, minutes):
    updates, times, episodes = [], [], []
    for line in open(path):
        e = json.loads(line)
        if e.get("type") == "update" and "time" in e:
            updates.append(e["updates"])
            times.append(e["time"])
        elif e.get("type") == "episode" and e.get("greedy") and not e["demo_start"]:
            episodes.append(e)
    if not times:
        print("run_course: no update lines with a time", file=sys.stderr)
        return
    ends = collections.defaultdict(collections.Counter)
    for e in episodes:
        i = min(bisect.bisect_left(updates, e["updates"]), len(times) - 1)
        window = int((times[i] - times[0]) / 60 // minutes)
        ends[(window, e["targets"])][e["end"]] += 1
    print(f"greedy episodes by target count, {minutes:g}-minute windows of the learner's clock:")
    for window, targets in sorted(ends):
        print(f"minutes {window * minutes:g}-{(window + 1) * minutes:g}, {targets} targets: "
              f"{ended(ends[(window, targets)])}")


def print_evaluations(path, last_versions):
    try:
        rows = [json.loads(line) for line in open(path) if line.strip()]
    except OSError as e:
        print(f"run_course: {e}", file=sys.stderr)
        return
    rows = [r for r in rows if r.get("type") == "eval"]
    if not rows:
        return
    newest = max(r["weights_version"] for r in rows)
    by_suite = collections.defaultdict(list)
    for r in rows:
        if r["weights_version"] >= newest - last_versions:
            by_suite[r["suite"]].append(r)
    print(f"evaluations of weight versions {newest - last_versions}-{newest}:")
    for suite, evals in sorted(by_suite.items()):
        episodes = sum(r["episodes"] for r in evals)
        wins = sum(r["success_rate"] * r["episodes"] for r in evals)
        print(f"{suite}: {len(evals)} evaluations, {episodes} episodes, "
              f"success {100 * wins / episodes:.1f}%")


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) >= 2 else 2
    run = argv[1]
    after = int(argv[argv.index("--after-updates") + 1]) if "--after-updates" in argv else 0
    points = monitor_course(f"{run}/logs/monitor.log")
    if not points:
        print(f"run_course: no progress lines in {run}/logs/monitor.log", file=sys.stderr)
        return 1
    print_curriculum(points)
    print_episodes(f"{run}/metrics.jsonl", after)
    if "--by-targets" in argv:
        print_by_targets(f"{run}/metrics.jsonl", float(argv[argv.index("--by-targets") + 1]))
    last = int(argv[argv.index("--last-versions") + 1]) if "--last-versions" in argv else 1500
    print_evaluations(f"{run}/evals.jsonl", last)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
