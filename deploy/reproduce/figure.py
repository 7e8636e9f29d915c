"""Figure 4: success on r6 during training, every method, against
environment steps and against training minutes (matplotlib)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from plan import BASELINES, METHOD_NAMES  # noqa: E402

MARKERS = ("o", "s", "^", "D", "v", "P")
GRID_POINTS = 40  # where a mean over seeds is drawn


def groups(results):
    """label -> curves of Table 1's six-object runs."""
    out = {}
    wanted = [("ours", "paper", "Ours (paper profile)"), ("ours", "ours", "Ours (our defaults)")]
    wanted += [(m, "paper", METHOD_NAMES[m]) for m in BASELINES]
    for method, profile, label in wanted:
        runs = [r for r in results.values() if r["method"] == method and r["profile"] == profile
                and r["objects"] == 6 and r["alg1"] == (method == "ours") and r["extra"]]
        curves = [r["curve"] for r in runs if r["curve"]]
        if curves:
            out[label] = curves
    return out


def mean_band(curves, x_key, y_key, points=GRID_POINTS):
    """Mean and min/max of the curves on a common grid up to the shortest."""
    end = min(c[-1][x_key] for c in curves)
    grid = [end * i / (points - 1) for i in range(points)]
    ys = [[interp(c, x_key, y_key, x) for x in grid] for c in curves]
    mean = [sum(col) / len(col) for col in zip(*ys)]
    return grid, mean, [min(col) for col in zip(*ys)], [max(col) for col in zip(*ys)]


def interp(curve, x_key, y_key, x):
    prev = curve[0]
    for p in curve:
        if p[x_key] >= x:
            if p is prev or p[x_key] == prev[x_key]:
                return p.get(y_key, 0.0)
            t = (x - prev[x_key]) / (p[x_key] - prev[x_key])
            return prev.get(y_key, 0.0) + t * (p.get(y_key, 0.0) - prev.get(y_key, 0.0))
        prev = p
    return curve[-1].get(y_key, 0.0)


def fig4(results, path, suite="r6"):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    y_key = "success_" + suite
    for i, (label, curves) in enumerate(groups(results).items()):
        points = len(curves[0]) if len(curves) == 1 else GRID_POINTS
        style = dict(color=plt.cm.tab10(i), marker=MARKERS[i % len(MARKERS)],
                     markevery=max(1, points // 6), markersize=5, label=label)
        for ax, x_key in zip(axes, ("env_steps", "minutes")):
            if len(curves) == 1:
                c = curves[0]
                ax.plot([p[x_key] for p in c], [p.get(y_key, 0.0) for p in c], **style)
            else:
                x, mean, low, high = mean_band(curves, x_key, y_key)
                ax.plot(x, mean, **style)
                ax.fill_between(x, low, high, color=style["color"], alpha=0.15, linewidth=0)
            style["label"] = None  # one legend entry per method
    axes[0].set_xlabel("environment steps")
    axes[1].set_xlabel("training minutes")
    axes[0].set_ylabel(f"success on {suite} (%), evaluator, 20 scenes")
    axes[0].xaxis.set_major_formatter(
        ticker.FuncFormatter(lambda v, _: "0" if v == 0 else f"{v / 1000:g}k"))
    for ax in axes:
        ax.set_ylim(-3, 100)  # a curve at 0% drawn above the axis, not hidden by it
        ax.xaxis.set_major_locator(ticker.MaxNLocator(6, steps=[1, 2, 5, 10]))
        ax.yaxis.set_major_locator(ticker.MultipleLocator(20))
        ax.grid(alpha=0.3)
    fig.suptitle("Training on 2 targets + 4 obstacles (the paper's Figure 4 has no figures "
                 "in its text to draw beside these)", fontsize=10)
    if groups(results):
        fig.legend(loc="lower center", ncol=3, bbox_to_anchor=(0.5, -0.02), frameon=False)
    else:
        for ax in axes:
            ax.text(0.5, 0.5, "no six-object run finished yet", ha="center",
                    transform=ax.transAxes, color="0.4")
    fig.tight_layout(rect=(0, 0.12, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
