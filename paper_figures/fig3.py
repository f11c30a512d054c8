"""Fig. 3: every configuration of a small form, drawn module by module with the glyph of
`modopt draw`: a double-headed arrow along the direction in which the module's thrust tilts
(along y for k = 0, along x for k = 1), marked full rank or singular with the wrench it loses."""
import math
import textwrap

import plotting
from matplotlib.patches import FancyArrowPatch, Rectangle


def draw(table):
    instance = table.rows[0]["instance"]
    rows = table.where(instance=instance)
    cols = 2
    fig, axes = plotting.subplots(math.ceil(len(rows) / cols), cols, row_height_in=1.55)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, r in zip(axes.flat, rows):
        cells = [tuple(int(v) for v in c.split(":")) for c in r["cells"].split()]
        singular = r["singular"] == "1"
        for (col, row), k in zip(cells, r["config"]):
            ax.add_patch(Rectangle((col - 0.45, row - 0.45), 0.9, 0.9, fill=False, lw=1))
            dx, dy = (0, 0.36) if k == "0" else (0.36, 0)
            ax.add_patch(FancyArrowPatch((col - dx, row - dy), (col + dx, row + dy), arrowstyle="<|-|>",
                                         mutation_scale=7, color="k", lw=1))
        xs, ys = [c[0] for c in cells], [c[1] for c in cells]
        ax.set_xlim(min(xs) - 0.6, max(xs) + 0.6)
        ax.set_ylim(min(ys) - 0.6, max(ys) + 0.6)
        ax.set_aspect("equal")
        status = "singular" if singular else "full rank"
        ax.set_title(f"k = {r['config']}: rank {r['rank']}, {status}", fontsize=plotting.MIN_PT,
                     color="#b2182b" if singular else "#1a7837")
        lost = "\n".join(textwrap.fill(part, 30) for part in r["lost_wrenches"].split("; ") if part)
        ax.text(0.5, -0.02, lost or f"cond {float(r['condition_number']):.3g}", transform=ax.transAxes,
                ha="center", va="top", fontsize=plotting.MIN_PT)
    n_singular = sum(r["singular"] == "1" for r in rows)
    fig.suptitle(f"{plotting.short(instance)}: {n_singular} of {len(rows)} configurations singular\n"
                 "arrow: where the thrust tilts (k=0 along y, k=1 along x)")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "cells", "config", "rank", "singular", "condition_number", "lost_wrenches"], draw)
