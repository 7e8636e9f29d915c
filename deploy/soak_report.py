"""The figures of deploy/soak.sh from its run directory; last line JSON.

RUN_DIR/soak/rss.tsv: "unix_s name pid rss_kB" every 5 s per process;
RUN_DIR/soak/status.jsonl: every heartbeat (monitor --status-log);
RUN_DIR/logs/*.log: the actors' and the replay's closing counts.
Memory growth over the second half is read from the Theil-Sen line through
its samples (robust_growth_pct; the least-squares line's figure beside it). Targets (issue 24): memory growth
under 5% over the second half, nothing
lost on the reliable path, no stall over 5 s.
"""
import argparse
import collections
import json
import os
import re
import statistics
import sys


def _second_half(points, start):
    return [(t, kb) for t, kb in points if t >= start]


def trend_growth_pct(points, start):
    """Growth (%) from `start` to the last sample along the least-squares
    line through the samples from `start` on."""
    half = _second_half(points, start)
    if len(half) < 2:
        return 0.0
    n = len(half)
    mt = sum(t for t, _ in half) / n
    mk = sum(kb for _, kb in half) / n
    var = sum((t - mt) ** 2 for t, _ in half)
    if var == 0:
        return 0.0
    slope = sum((t - mt) * (kb - mk) for t, kb in half) / var  # kB/s
    at_start = mk + slope * (start - mt)
    return 100.0 * slope * (half[-1][0] - start) / at_start if at_start > 0 else 0.0


def robust_growth_pct(points, start):
    """The same along the Theil-Sen line (median of the pairwise slopes):
    a process's resident memory jumps between a few levels as blocks above
    the mmap threshold come and go (8 MB steps, both ways, within seconds),
    which tilts a least-squares line by whichever level the last minutes
    happen to sit at; a leak is a climb most pairs of samples agree on."""
    half = _second_half(points, start)
    slopes = [(b[1] - a[1]) / (b[0] - a[0])
              for i, a in enumerate(half) for b in half[i + 1:] if b[0] != a[0]]
    if not slopes:
        return 0.0
    slope = statistics.median(slopes)  # kB/s
    level = statistics.median(kb - slope * (t - start) for t, kb in half)
    return 100.0 * slope * (half[-1][0] - start) / level if level > 0 else 0.0


def rss_figures(path):
    series = collections.defaultdict(list)  # name -> [(t, kB)]
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 4:
                series[parts[1]].append((int(parts[0]), int(parts[3])))
    out = {}
    for name, points in sorted(series.items()):
        points.sort()
        t0, t1 = points[0][0], points[-1][0]
        mid = (t0 + t1) / 2
        out[name] = {"peak_rss_mb": round(max(kb for _, kb in points) / 1024, 1),
                     "second_half_growth_pct": round(robust_growth_pct(points, mid), 2),
                     "second_half_growth_lsq_pct": round(trend_growth_pct(points, mid), 2)}
    return out


def progress_stalls(path):
    """Longest time (s) between two changes of each process's progress
    counter (learner 'updates'; actors 'env_steps' plus 'expert_steps', the
    expert's actions on the way to a demonstration-state start), from its
    first change on (the learner waits for the replay's first batch before
    that), at the heartbeat period's resolution; restarts as new
    incarnations."""
    key = {"learner": ("updates",), "actor": ("env_steps", "expert_steps")}
    last = {}  # name -> (t of the last change, value)
    stall = collections.defaultdict(float)
    incarnations = collections.defaultdict(set)
    with open(path) as f:
        for line in f:
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue
            name = f"{r['process']}{r['id']}"
            incarnations[name].add(r["incarnation"])
            counters = key.get(r["process"], ())
            if not counters or counters[0] not in r["values"]:
                continue
            value = sum(r["values"].get(c, 0) for c in counters)
            if name not in last:
                last[name] = (None, value)
            elif value != last[name][1]:
                changed_at = last[name][0]
                if changed_at is not None:
                    stall[name] = max(stall[name], r["t"] - changed_at)
                last[name] = (r["t"], value)
    restarts = {n: len(s) - 1 for n, s in incarnations.items()}
    return dict(stall), restarts


def log_counts(logs):
    """Transitions the actors say they published and the replay received."""
    published = received = lost = duplicates = 0
    for name in sorted(os.listdir(logs)):
        text = open(os.path.join(logs, name), errors="replace").read()
        if name.startswith("actor"):
            published += sum(int(n) for n in re.findall(r"published (\d+) transitions", text)[-1:])
        if name == "replay.log":
            per_actor = re.findall(r"received from actor \d+: (\d+) transitions", text)
            received = sum(int(n) for n in per_actor)
            m = re.findall(r"lost batches (\d+), duplicates (\d+)", text)
            if m:
                lost, duplicates = int(m[-1][0]), int(m[-1][1])
    return {"published": published, "received": received, "lost_batches": lost,
            "duplicate_batches": duplicates}


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir")
    p.add_argument("--actors", type=int, default=0)
    a = p.parse_args(argv)
    memory = rss_figures(os.path.join(a.run_dir, "soak", "rss.tsv"))
    stalls, restarts = progress_stalls(os.path.join(a.run_dir, "soak", "status.jsonl"))
    counts = log_counts(os.path.join(a.run_dir, "logs"))
    actor_stalls = [s for n, s in stalls.items() if n.startswith("actor")]
    result = {"actors": a.actors, "memory": memory,
              "learner_longest_stall_s": round(stalls.get("learner0", 0.0), 1),
              "actor_longest_stall_s": round(max(actor_stalls, default=0.0), 1),
              "transitions": counts, "restarts": restarts,
              "max_second_half_growth_pct": max((m["second_half_growth_pct"] for m in memory.values()),
                                                default=0.0)}
    for name, m in memory.items():
        print(f"soak: {name}: peak {m['peak_rss_mb']} MB, second half {m['second_half_growth_pct']:+.2f}% "
              f"(least squares {m['second_half_growth_lsq_pct']:+.2f}%)")
    print(f"soak: longest stall: learner {result['learner_longest_stall_s']} s, "
          f"actors {result['actor_longest_stall_s']} s; transitions published {counts['published']}, "
          f"received {counts['received']}, lost batches {counts['lost_batches']}, duplicates "
          f"{counts['duplicate_batches']}")
    print(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1:])
