"""Guided search against SubGroup (bench_guided): gap to the exhaustive optimum against n, and
simulations against n (one point per form and task; "none" drawn at the top of the gap panel),
then the surrogate against the simulated effort for the suite's scatter forms (read from the
study's second CSV, CSV with "_surrogate" before ".csv")."""
import math

import plotting

METHODS = ("subgroup", "guided")
MARKERS = {"lissajous": "o", "lissajous-paper": "s", "lateral-and-yaw": "^"}


def draw(table):
    surrogate = plotting.Table(table.path[:-4] + "_surrogate.csv")
    points = surrogate.where(kind="point")
    scatter = surrogate.distinct("instance", points)[:2]
    fig, axes = plotting.plt.subplots(1, 2 + len(scatter), figsize=(4.2 * (2 + len(scatter)), 3.8))
    gaps = [g for g in plotting.numbers(table.where(method="subgroup") + table.where(method="guided"), "gap_percent")
            if not math.isnan(g)]
    ceiling = 1.15 * max(gaps + [0.01])
    for method in METHODS:
        for task in table.distinct("task"):
            rows = table.where(method=method, task=task)
            n = plotting.numbers(rows, "n")
            offset = -0.12 if method == "subgroup" else 0.12
            gap = [ceiling if r["found"] == "none" else plotting.number(r["gap_percent"]) for r in rows]
            kw = dict(color=plotting.color(method), marker=MARKERS.get(task, "o"), alpha=0.7, s=18, linewidths=0)
            axes[0].scatter([v + offset for v in n], gap, label=f"{method}, {task}", **kw)
            axes[1].scatter([v + offset for v in n], plotting.numbers(rows, "configurations_simulated"), **kw)
    axes[0].axhline(ceiling, color="0.5", lw=0.6, ls="--")
    axes[0].text(axes[0].get_xlim()[0], ceiling, " none found", va="bottom", fontsize=7, color="0.4")
    plotting.label(axes[0], "modules n", "gap to exhaustive optimum [%]", "e_min gap", legend=6)
    n_all = sorted({int(v) for v in plotting.numbers(table.rows, "n")})
    axes[1].plot(n_all, [6 * v for v in n_all], color="0.5", lw=0.8, ls="--", label="6n")
    plotting.label(axes[1], "modules n", "configurations simulated", "Simulations", legend=6)
    for ax, instance in zip(axes[2:], scatter):
        rows = [r for r in points if r["instance"] == instance and r["completed"] == "1"
                and not math.isinf(plotting.number(r["surrogate"]))]
        ax.scatter(plotting.numbers(rows, "surrogate"), plotting.numbers(rows, "effort_n_s"), s=5, alpha=0.5,
                   color=plotting.color("guided"), label=f"{len(rows)} completing")
        plotting.label(ax, "surrogate (static effort) [N s]", "simulated effort [N s]",
                       f"{plotting.short(instance)}, {rows[0]['task'] if rows else ''}", legend=7)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "n", "task", "method", "found", "gap_percent", "configurations_simulated"], draw)
