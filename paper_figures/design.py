"""Structure design (bench_design): effort per module against n for each task (exact, fast and,
past enumeration, local mode), how much the most square rectangle of the same n costs over the
best form, and the best form of each n drawn for the first task (cells coloured by k_i: 0 tilts
along y, 1 along x). Along a wrench set the effort is in N (the sum over its wrenches of ‖u‖),
along a trajectory in N s; the legend marks the wrench sets."""
import math

import plotting

MARKERS = {"exact": "o", "fast": "x", "local": "s"}
SEARCHED = ("fast", "local")  # the modes that run for every n: fast, then local past enumeration


def draw_form(ax, cells, bits, title):
    for (col, row), k in zip(cells, bits):
        ax.add_patch(plotting.plt.Rectangle((col, row), 0.92, 0.92, color=plotting.PALETTE[0] if k == "0" else plotting.PALETTE[3]))
        ax.plot([col + 0.46] * 2 if k == "0" else [col + 0.16, col + 0.76],
                [row + 0.16, row + 0.76] if k == "0" else [row + 0.46] * 2, color="white", lw=1.5)
    ax.set_xlim(-0.2, max(c for c, _ in cells) + 1.1)
    ax.set_ylim(-0.2, max(r for _, r in cells) + 1.1)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(title, fontsize=plotting.MIN_PT)


def parse_cells(text):
    return [tuple(int(v) for v in cell.split(":")) for cell in text.split()]


def flew(row):
    return not math.isnan(plotting.number(row["best_effort_n_s"]))


def draw(table):
    tasks = table.distinct("task")
    wrench_sets = {t.get("name") for t in table.params().get("tasks", []) if "wrenches" in t}
    best = [r for mode in SEARCHED for r in table.where(task=tasks[0], mode=mode) if r["best_cells"]]
    columns = max(1, len(best))  # one column wide: the two panels, then the best forms side by side
    fig = plotting.plt.figure(figsize=(plotting.COLUMN_IN, 5.2))
    grid = fig.add_gridspec(3, columns, height_ratios=[2, 2, 1.1])
    effort_ax, excess_ax = fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, :])
    for t, task in enumerate(tasks):
        color = plotting.PALETTE[t % len(plotting.PALETTE)]
        exact = [r for r in table.where(task=task, mode="exact") if flew(r)]
        searched = sorted((r for mode in SEARCHED for r in table.where(task=task, mode=mode) if flew(r)),
                          key=lambda r: plotting.number(r["n"]))
        if exact:
            effort_ax.plot(plotting.numbers(exact, "n"), plotting.numbers(exact, "effort_per_module_n_s"), lw=0.8,
                           color=color, marker=MARKERS["exact"])
        if searched:
            for ax, column in ((effort_ax, "effort_per_module_n_s"), (excess_ax, "rectangle_excess_percent")):
                ax.plot(plotting.numbers(searched, "n"), plotting.numbers(searched, column), lw=0.8, color=color,
                        marker=MARKERS["fast"], label=f"{task} [N]" if task in wrench_sets else task)
                local = [r for r in searched if r["mode"] == "local"]
                if local:  # past enumeration: the local search's point, marked apart
                    ax.plot(plotting.numbers(local, "n"), plotting.numbers(local, column), ls="none", color=color,
                            marker=MARKERS["local"])
    plotting.label(effort_ax, "modules n", "best effort / n [N s; N]" if wrench_sets else "best effort / n [N s]",
                   "Effort per module (o exact, x fast, \u25a0 local mode)")
    plotting.label(excess_ax, "modules n", "rectangle over best [%]", "Best rectangle's excess over the best form")
    for i, r in enumerate(best):
        draw_form(fig.add_subplot(grid[2, i]), parse_cells(r["best_cells"]), r["best_bits"], f"n = {r['n']}")
    fig.suptitle(f"best forms along {tasks[0]} (fast, then local mode)", y=0.005, va="bottom", fontsize=plotting.MIN_PT)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["task", "n", "mode", "best_cells", "best_bits", "best_effort_n_s", "effort_per_module_n_s",
                            "rectangle_excess_percent"], draw)
