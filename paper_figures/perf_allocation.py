"""Allocation cost: median time per solve of eq. (6) against n for every backend (log-log),
with the minimum-norm solve as the floor; p99 as the upper end of each bar. Rows with a
dock_limit (dock-aware allocation) are their own dashed series."""
import plotting


def draw(table):
    fig, ((ax,),) = plotting.subplots(1, row_height_in=2.6)
    for backend in table.distinct("backend"):
        for docks in (False, True):
            rows = [r for r in table.where(backend=backend) if bool(r["dock_limit"]) == docks]
            if not rows:
                continue
            ns = sorted({int(r["n"]) for r in rows})
            med = [min(plotting.number(r["median_us"]) for r in rows if int(r["n"]) == n) for n in ns]
            p99 = [min(plotting.number(r["p99_us"]) for r in rows if int(r["n"]) == n) for n in ns]
            ax.errorbar(ns, med, yerr=[[0] * len(ns), [p - m for p, m in zip(p99, med)]], marker="o", capsize=3,
                        color=plotting.color(backend), linestyle="--" if docks else "-",
                        label=backend + (" + docks" if docks else ""))
    plotting.label(ax, "modules n", "per solve [µs] (median, bar: p99)", "Force allocation (eq. 6) per solve",
                   log="xy")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["n", "backend", "dock_limit", "median_us", "p99_us"], draw)
