"""results/*.md tables and results/fig4.png from results/runs/*.json."""
import glob
import json
import os
import statistics

import paper_figures
from plan import BASELINES, METHOD_NAMES

NOT_RUN = "-"


def load_results(results):
    out = {}
    for path in sorted(glob.glob(os.path.join(results, "runs", "*.json"))):
        with open(path) as f:
            r = json.load(f)
        out[r["id"]] = r
    return out


def spread(values):
    """'mean ±half-range' over seeds, the seed count when more than one."""
    if not values:
        return NOT_RUN
    mean = statistics.fmean(values)
    if len(values) == 1:
        return f"{mean:.1f}"
    return f"{mean:.1f} ±{(max(values) - min(values)) / 2:.1f} (n={len(values)})"


def matching(results, **want):
    return [r for r in results.values() if all(r[k] == v for k, v in want.items())]


NO_SUCCESS = "no success"


def cell(runs, key):
    """The key's spread over the runs that have it; a mean over successful
    episodes leaves out runs with none (evaluate writes 0 for them)."""
    have = [r for r in runs if key in r["eval"]]
    if key.startswith("actions_success_"):
        suite = key[len("actions_success_"):]
        succeeded = [r for r in have if r["eval"].get(f"success_{suite}", 0) > 0]
        if have and not succeeded:
            return NO_SUCCESS
        if len(succeeded) < len(have):
            return (f"{spread([r['eval'][key] for r in succeeded])} "
                    f"({len(succeeded)} of {len(have)} seeds had a success)")
    return spread([r["eval"][key] for r in have])


def header(results, planned, title):
    done = [r for r in planned if r.id in results]
    commits = sorted({results[r.id]["commit"][:10] for r in done})
    budgets = sorted({results[r.id]["budget_min"] for r in done})
    wall_h = sum(results[r.id].get("wall_min", 0) for r in done) / 60
    return [f"# {title}", "",
            f"Runs done: {len(done)} of {len(planned)} planned "
            f"(`deploy/reproduce.sh` continues the rest). Budget per training run: "
            f"{', '.join(f'{b:g}' for b in budgets) or NOT_RUN} minutes of "
            "`deploy/run_local.sh --actors 2` on one 2-core machine; every figure over 100 "
            "episodes per suite unless a run says otherwise; mean ±half the range across "
            f"seeds. Machine time of these runs (B_d recordings, training, scoring): "
            f"{wall_h:.1f} h. Commits: {', '.join(commits) or NOT_RUN}.", ""]


def table1_rows(results, metric):
    rows = []
    labels = [("ours", "paper", "Ours (paper profile)"), ("ours", "ours", "Ours (our defaults)")]
    labels += [(m, "paper", METHOD_NAMES[m]) for m in BASELINES]
    for method, profile, label in labels:
        cells = []
        for suite in paper_figures.SUITES:
            runs = matching(results, method=method, profile=profile, objects=int(suite[1:]),
                            alg1=method == "ours", extra=True)
            ours = cell(runs, f"{metric}_{suite}")
            paper = (paper_figures.table1(method, suite, "success" if metric == "success"
                                          else "actions")
                     if metric != "actions_success" else None)
            cells.append(ours + (f" [{paper:g}]" if paper is not None else ""))
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    return rows


def table1(results, planned):
    lines = header(results, planned, "Table 1: every method, six suites")
    lines += ["Each method trained at N objects (N/3 targets) and tested on rN and cN "
              "(ours with Algorithm 1 up to N; the baselines at N throughout, in the paper "
              "profile). Cells: ours [the paper's].", ""]
    head = "| method | " + " | ".join(paper_figures.SUITES) + " |"
    rule = "|---" * (len(paper_figures.SUITES) + 1) + "|"
    for metric, title in (("success", "Success %"), ("actions", "Mean actions, all episodes"),
                          ("actions_success", "Mean actions, successful episodes (the paper "
                           "does not say which it counts)")):
        lines += [f"## {title}", "", head, rule] + table1_rows(results, metric) + [""]
    return "\n".join(lines)


def table2(results, planned):
    lines = header(results, planned, "Table 2: Algorithm 1 and the extra reward, nine objects")
    lines += ["Ours at nine objects (three targets). Cells: ours [the paper's].", "",
              "| profile | Algorithm 1 | extra reward | success r9 | success c9 | actions r9 "
              "| actions c9 |", "|---|---|---|---|---|---|---|"]
    for profile in ("paper", "ours"):
        for alg1 in (False, True):
            for extra in (False, True):
                runs = matching(results, method="ours", profile=profile, objects=9, alg1=alg1,
                                extra=extra)
                paper = paper_figures.TABLE2[(alg1, extra)]
                keys = ("success_r9", "success_c9", "actions_r9", "actions_c9")
                cells = [f"{cell(runs, k)} [{p:g}]" for k, p in zip(keys, paper)]
                lines.append(f"| {profile} | {'w/' if alg1 else 'w/o'} | {'w/' if extra else 'w/o'}"
                             f" | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def both_suites(figures, metric):
    """The r9 and c9 figure together (equal episodes of each)."""
    keys = (f"{metric}_r9", f"{metric}_c9")
    return statistics.fmean(figures[k] for k in keys) if all(k in figures for k in keys) else None


def table3_values(runs, side, metric, suite=None):
    """Per seed: `side`'s (bridge or evaluator) figure of Table 3."""
    values = []
    for r in runs:
        t = r.get("table3", {}).get(side, {})
        v = t.get(f"{metric}_{suite}") if suite else both_suites(t, metric)
        if v is not None:
            values.append(v)
    return values


def refused_percent(runs):
    """Per seed: the bridge's r9 and c9 episodes that ended in a refused
    motion, percent (results written before the bridge counted its ends
    have none)."""
    values = []
    for r in runs:
        ends = [r["table3"]["bridge"].get(f"ends_{s}") for s in ("r9", "c9")]
        episodes = sum(sum(e.values()) for e in ends) if all(ends) else 0
        if episodes:
            values.append(100.0 * sum(e.get("refused", 0) for e in ends) / episodes)
    return values


def table3(results, planned):
    lines = header(results, planned, "Table 3: through the robot bridge, nine objects")
    episodes = sorted({r["table3"]["episodes"] for r in results.values() if "table3" in r})
    lines += ["The paper's Table 3 is its real UR3; here each nine-object run of Table 1 drives "
              "the robot bridge in the simulated lab (the rendered camera, perception, URScript "
              "to the fake UR3, MuJoCo), and tools/evaluate acts on the same scenes from the "
              f"simulator's state: {', '.join(map(str, episodes)) or NOT_RUN} first scenes of "
              "r9 and c9 together, and of the novel-object suite n9. The gap (evaluator minus "
              "bridge) is what perception and the arm's safety limits cost: the bridge refuses "
              "a slide whose tool path leaves its limits (a box: the table plus 2 cm) and ends the "
              "episode there, unexecuted and uncounted, where the evaluator executes it (such "
              "a slide drops what it pushes). Cells: ours [the paper's, on its robot].", "",
              "| method | bridge success % | evaluator success % | gap, points | bridge refused % "
              "| bridge actions | evaluator actions | bridge n9 success % "
              "| evaluator n9 success % |",
              "|---|---|---|---|---|---|---|---|---|"]
    labels = [("ours", "paper", "Ours (paper profile)"), ("ours", "ours", "Ours (our defaults)")]
    labels += [(m, "paper", METHOD_NAMES[m]) for m in BASELINES]
    for method, profile, label in labels:
        runs = [r for r in matching(results, method=method, profile=profile, objects=9,
                                    alg1=method == "ours", extra=True) if "table3" in r]
        paper = paper_figures.TABLE3.get(method)
        novel = paper_figures.TABLE3["ours_novel"] if method == "ours" else None
        tag = lambda v, i: f" [{v[i]:g}]" if v else ""  # noqa: E731
        bridge, evaluator = (table3_values(runs, s, "success") for s in ("bridge", "evaluator"))
        gap = [e - b for e, b in zip(evaluator, bridge)]
        cells = [spread(bridge) + tag(paper, 0), spread(evaluator), spread(gap),
                 spread(refused_percent(runs)),
                 spread(table3_values(runs, "bridge", "actions")) + tag(paper, 1),
                 spread(table3_values(runs, "evaluator", "actions")),
                 spread(table3_values(runs, "bridge", "success", "n9")) + tag(novel, 0),
                 spread(table3_values(runs, "evaluator", "success", "n9"))]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write(results_dir, planned, tables):
    results = load_results(results_dir)
    written = []
    if "table1" in tables:
        written.append(write_text(results_dir, "table1.md", table1(results, planned) + "\n"))
    if "table2" in tables:
        written.append(write_text(results_dir, "table2.md", table2(results, planned)))
    if "table3" in tables:
        planned9 = [r for r in planned if r.objects == 9 and r.extra and r.alg1 == (r.method == "ours")]
        written.append(write_text(results_dir, "table3.md", table3(results, planned9)))
    if "fig4" in tables:
        import figure  # matplotlib only where a figure is drawn
        written.append(figure.fig4(results, os.path.join(results_dir, "fig4.png")))
    return written


def write_text(results_dir, name, text):
    path = os.path.join(results_dir, name)
    with open(path, "w") as f:
        f.write(text)
    return path
