"""A run's suites scored in parts on every core the campaign has.

tools/evaluate scores scenes K.. of a suite with the seeds a whole pass
gives them (--from), so the parts' counts add up to the whole suite's
figures. Why parts: the suites of a run differ in length (c9's episodes
take about half as many actions again as r9's with the default act), so
one process per suite leaves a core idle for the last part of the
scoring; four parts per suite keep both busy to near the end.
"""
import json
import subprocess
import time

PARTS_PER_SUITE = 4
TICK_S = 1  # s between looks at the running parts
REPORT_S = 5  # s between calls of on_tick


def parts(suites, episodes, scenes_in):
    """(suite, first scene, episodes) of each part: `episodes` scenes of
    each suite (all of them where it has fewer, scenes_in(suite) of them)
    cut into at most PARTS_PER_SUITE runs of consecutive scenes, the parts
    of different suites interleaved so the longest suite is not left last."""
    per_suite = []
    for suite in suites:
        n = min(episodes, scenes_in(suite))
        k = max(1, min(PARTS_PER_SUITE, n))
        cuts = [n * i // k for i in range(k + 1)]
        per_suite.append([(suite, cuts[i], cuts[i + 1] - cuts[i]) for i in range(k)])
    out = []
    for i in range(max(len(p) for p in per_suite)):
        out.extend(p[i] for p in per_suite if i < len(p))
    return out


def merged(suite, figures):
    """One suite's figures, as a whole pass of tools/evaluate prints them,
    from its parts' JSON lines (their counts)."""
    n = sum(f[f"episodes_{suite}"] for f in figures)
    wins = sum(f[f"successes_{suite}"] for f in figures)
    actions = sum(f[f"action_sum_{suite}"] for f in figures)
    win_actions = sum(f[f"success_action_sum_{suite}"] for f in figures)
    # evaluate's doubles (EpisodeTally) and its printf rounding, %.1f and %.2f
    return {f"success_{suite}": float("%.1f" % (100.0 * (wins / n) if n else 0.0)),
            f"actions_{suite}": float("%.2f" % (actions / n if n else 0.0)),
            f"actions_success_{suite}": float("%.2f" % (win_actions / wins if wins else 0.0)),
            f"episodes_{suite}": n, f"successes_{suite}": wins,
            f"action_sum_{suite}": actions, f"success_action_sum_{suite}": win_actions}


def run_parts(commands, processes, cwd, on_tick=None):
    """Runs (name, argv, log path) commands in `cwd`, at most `processes` at
    once, in order, calling on_tick every REPORT_S seconds; returns {name:
    the last JSON line of its log}. After a failure nothing more starts,
    the running ones are waited for, and RuntimeError names the failed logs."""
    pending, running, failed, figures = list(commands), [], [], {}
    reported = 0.0
    while pending or running:
        while pending and len(running) < processes:
            name, argv, log = pending.pop(0)
            with open(log, "w") as out:
                proc = subprocess.Popen(argv, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
            running.append((name, log, proc))
        if on_tick and time.time() - reported >= REPORT_S:
            on_tick()
            reported = time.time()
        time.sleep(TICK_S)
        for entry in [e for e in running if e[2].poll() is not None]:
            running.remove(entry)
            name, log, proc = entry
            if proc.returncode != 0:
                failed.append(log)
                pending.clear()  # nothing more starts
            else:
                figures[name] = last_json(log)
    if failed:
        raise RuntimeError("tools/evaluate failed (see " + ", ".join(failed) + ")")
    return figures


def last_json(path):
    with open(path) as f:
        lines = [l for l in f if l.startswith("{")]
    if not lines:
        raise RuntimeError(f"{path}: no JSON line")
    return json.loads(lines[-1])
