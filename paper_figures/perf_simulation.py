"""Simulation cost: wall time per simulated second against n for each integrator (the "scaling"
run of bench_simulation, completed runs only)."""
import plotting


def draw(table):
    rows = [r for r in table.rows if r["run"] == "scaling" and r["outcome"] == "completed"] or table.rows
    fig, ((ax,),) = plotting.subplots(1, row_height_in=2.6)
    for integrator in table.distinct("integrator", rows):
        irows = [r for r in rows if r["integrator"] == integrator]
        ns = sorted({int(r["n"]) for r in irows})
        cost = [min(plotting.number(r["wall_per_sim_s"]) for r in irows if int(r["n"]) == n) for n in ns]
        ax.plot(ns, cost, "o-", color=plotting.color(integrator), label=integrator)
    plotting.label(ax, "modules n", "wall s per simulated s", "Closed-loop simulation (200 Hz control)",
                   log="xy")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["run", "n", "integrator", "outcome", "wall_per_sim_s"], draw)
