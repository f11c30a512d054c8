"""Simulation cost: wall time per simulated second against n for each integrator (the "scaling"
run of bench_simulation, completed runs only)."""
import plotting


def draw(table):
    rows = [r for r in table.rows if r["run"] == "scaling" and r["outcome"] == "completed"] or table.rows
    fig, ax = plotting.plt.subplots(figsize=(6.4, 4.4))
    for integrator in table.distinct("integrator", rows):
        irows = [r for r in rows if r["integrator"] == integrator]
        ns = sorted({int(r["n"]) for r in irows})
        cost = [min(plotting.number(r["wall_per_sim_s"]) for r in irows if int(r["n"]) == n) for n in ns]
        ax.plot(ns, cost, "o-", color=plotting.color(integrator), label=integrator)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("modules n")
    ax.set_ylabel("wall time per simulated second [s]")
    ax.set_title("Closed-loop simulation cost (200 Hz control)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["run", "n", "integrator", "outcome", "wall_per_sim_s"], draw)
