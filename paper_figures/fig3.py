"""Fig. 3: every configuration of a small form, drawn module by module with its roll axis (along x
for k = 0, along y for k = 1; a module tilts its thrust across that axis), marked full rank or
singular with the wrench it loses."""
import math

import plotting
from matplotlib.patches import Rectangle


def draw(table):
    instance = table.rows[0]["instance"]
    rows = table.where(instance=instance)
    cols = 4
    lines = math.ceil(len(rows) / cols)
    fig, axes = plotting.plt.subplots(lines, cols, figsize=(2.6 * cols, 3.2 * lines), squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, r in zip(axes.flat, rows):
        cells = [tuple(int(v) for v in c.split(":")) for c in r["cells"].split()]
        singular = r["singular"] == "1"
        for (col, row), k in zip(cells, r["config"]):
            ax.add_patch(Rectangle((col - 0.45, row - 0.45), 0.9, 0.9, fill=False, lw=1.5))
            dx, dy = (0.35, 0) if k == "0" else (0, 0.35)
            ax.plot([col - dx, col + dx], [row - dy, row + dy], color="k", lw=2.5)
            ax.plot([col - dx, col + dx], [row - dy, row + dy], "o", color="k", ms=5)
        xs, ys = [c[0] for c in cells], [c[1] for c in cells]
        ax.set_xlim(min(xs) - 0.7, max(xs) + 0.7)
        ax.set_ylim(min(ys) - 0.7, max(ys) + 0.7)
        ax.set_aspect("equal")
        status = "singular" if singular else "full rank"
        ax.set_title(f"k = {r['config']}: rank {r['rank']}, {status}", fontsize=9,
                     color="#b2182b" if singular else "#1a7837")
        lost = r["lost_wrenches"].replace("; ", "\n")
        if lost:
            lost = lost.replace(" is tied to ", " tied to\n", 1) if len(lost) > 30 else lost
        ax.text(0.5, -0.02, lost or f"cond {float(r['condition_number']):.3g}", transform=ax.transAxes,
                ha="center", va="top", fontsize=7)
    n_singular = sum(r["singular"] == "1" for r in rows)
    fig.suptitle(f"{plotting.short(instance)}: {n_singular} of {len(rows)} configurations singular")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "cells", "config", "rank", "singular", "condition_number", "lost_wrenches"], draw)
