"""Guided search against SubGroup (bench_guided): gap to the exhaustive optimum against n, and
simulations against n (one point per form and task; a search that found nothing is a cross in
its own strip above the gap panel),
then the surrogate against the simulated effort for the first two (form, task) pairs of the
suite's scatter forms (read from the study's second CSV, CSV with "_surrogate" before ".csv"),
one pair a panel: a wrench set's effort is in N, a trajectory's in N s."""
import math

import plotting

METHODS = ("subgroup", "guided")
MARKERS = {"lissajous": "o", "lissajous-paper": "s", "lateral-and-yaw": "^"}


def draw(table):
    surrogate = plotting.Table(table.path[:-4] + "_surrogate.csv").require(["kind", "run", "instance", "task",
                                                                             "surrogate", "effort_n_s", "completed"])
    points = surrogate.where(kind="point")
    scatter = list(dict.fromkeys((r["run"], r["instance"], r["task"]) for r in points))[:2]
    wrench_runs = {r.get("name") for r in surrogate.params().get("runs", []) if "wrenches" in r}
    # A thin strip above the gap panel holds the runs that found no configuration, as their own mark.
    fig, panels = plotting.subplots(3 + len(scatter), row_height_in=1.9,
                                    gridspec_kw={"height_ratios": [0.22, 1, 1] + [1] * len(scatter)})
    none_strip, *axes = [row[0] for row in panels]
    none_strip.sharex(axes[0])
    labelled = set()  # one legend entry per method and marker: the tasks without one share "other tasks"
    for method in METHODS:
        for task in table.distinct("task"):
            rows = table.where(method=method, task=task)
            offset = -0.12 if method == "subgroup" else 0.12
            found = [r for r in rows if r["found"] != "none"]
            missed = [r for r in rows if r["found"] == "none"]
            kw = dict(color=plotting.color(method), marker=MARKERS.get(task, "o"), alpha=0.7, s=18, linewidths=0)
            label = f"{method}, {task if task in MARKERS else 'other tasks'}"
            axes[0].scatter([v + offset for v in plotting.numbers(found, "n")], plotting.numbers(found, "gap_percent"),
                            label=label if label not in labelled else "_nolegend_", **kw)
            labelled.add(label)
            none_strip.scatter([v + offset for v in plotting.numbers(missed, "n")], [0] * len(missed),
                               color=plotting.color(method), marker="x", s=22, linewidths=1)
            axes[1].scatter([v + offset for v in plotting.numbers(rows, "n")],
                            plotting.numbers(rows, "configurations_simulated"), **kw)
    none_strip.set_yticks([0])
    none_strip.set_yticklabels(["none found"])
    none_strip.tick_params(axis="x", labelbottom=False)
    none_strip.set_ylim(-1, 1)
    none_strip.grid(True, axis="x", alpha=0.3)
    none_strip.set_title("e_min gap (×: no configuration found)")
    plotting.label(axes[0], "modules n", "gap to optimum [%]")
    n_all = sorted({int(v) for v in plotting.numbers(table.rows, "n")})
    axes[1].plot(n_all, [6 * v for v in n_all], color="0.5", lw=0.8, ls="--", label="6n")
    plotting.label(axes[1], "modules n", "simulated", "Simulations")
    for ax, (run, instance, task) in zip(axes[2:], scatter):
        rows = [r for r in points if (r["run"], r["instance"], r["task"]) == (run, instance, task)
                and r["completed"] == "1" and not math.isinf(plotting.number(r["surrogate"]))]
        ax.scatter(plotting.numbers(rows, "surrogate"), plotting.numbers(rows, "effort_n_s"), s=5, alpha=0.5,
                   color=plotting.color("guided"), label=f"{len(rows)} completing")
        unit = "N" if run in wrench_runs else "N s"
        plotting.label(ax, f"surrogate (static effort) [{unit}]", f"simulated effort [{unit}]",
                       f"{plotting.short(instance)}, {task}")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "n", "task", "method", "found", "gap_percent", "configurations_simulated"], draw)
