"""A run's learning curve and final counts, from its metrics and evaluations.

The learner's metrics.jsonl has "update" lines (updates, env_steps, unix
time) and the evaluator's evals.jsonl one line per suite and weights
version (updates, success_rate over its 20 scenes). A curve point: the
evaluation's updates, the env steps and training minutes at those updates
(interpolated between update lines), the success per suite.
"""
import bisect
import json
import os


def read_jsonl(path):
    rows = []
    if not os.path.exists(path):
        return rows
    with open(path) as f:
        for line in f:
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError:
                pass  # a line cut by a kill: the rest stands
    return rows


def final_counts(metrics_path):
    rows = read_jsonl(metrics_path)
    last = {}
    for r in rows:
        for key in ("env_steps", "updates", "episode"):
            if key in r:
                last[key] = max(last.get(key, 0), r[key])
    return {"env_steps": last.get("env_steps", 0), "updates": last.get("updates", 0),
            "episodes": last.get("episode", 0)}


def interpolate(xs, ys, x):
    if not xs:
        return 0.0
    i = bisect.bisect_left(xs, x)
    if i == 0:
        return ys[0]
    if i >= len(xs):
        return ys[-1]
    t = (x - xs[i - 1]) / max(1e-9, xs[i] - xs[i - 1])
    return ys[i - 1] + t * (ys[i] - ys[i - 1])


# s: a longer pause between two update lines is a stop (an interrupted run
# resumed later), not training time (lines come every few seconds).
MAX_GAP_S = 120


def training_minutes(times):
    """Minutes of training at each update line, stops left out."""
    out, total = [], 0.0
    for i, t in enumerate(times):
        if i > 0 and 0 <= t - times[i - 1] <= MAX_GAP_S:
            total += t - times[i - 1]
        out.append(total / 60)
    return out


def curve(run_dir, suites):
    updates = [r for r in read_jsonl(os.path.join(run_dir, "metrics.jsonl"))
               if r.get("type") == "update" and "time" in r]
    updates.sort(key=lambda r: r["updates"])
    u = [r["updates"] for r in updates]
    steps = [r["env_steps"] for r in updates]
    minutes = training_minutes([r["time"] for r in updates])
    points = {}
    for e in read_jsonl(os.path.join(run_dir, "evals.jsonl")):
        if e.get("type") != "eval" or e.get("suite") not in suites:
            continue
        p = points.setdefault(e["weights_version"], {"updates": e["updates"]})
        p["success_" + e["suite"]] = round(100 * e["success_rate"], 1)
    out = []
    for version in sorted(points):
        p = points[version]
        p["env_steps"] = round(interpolate(u, steps, p["updates"]))
        p["minutes"] = round(interpolate(u, minutes, p["updates"]), 2)
        out.append(p)
    return out
