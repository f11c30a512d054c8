"""Matplotlib helpers: a structure's top view on an Axes, and the plots of one flight.

    import modopt, modopt.plot
    s = modopt.Structure(modopt.load_form("rect:2x5"))
    fig, ax = matplotlib.pyplot.subplots()
    modopt.plot.structure(ax, s, "1000110001")
    modopt.plot.flight(modopt.simulate(s, "1000110001")).savefig("flight.pdf")

The glyphs are those of modopt.draw and `modopt draw`: one cage per module (+x right, +y up) and a
double-headed arrow along the direction in which the module's force tilts, along y of S for a
parallel module (k_i = 0) and along x for a perpendicular one (k_i = 1). Colours follow k_i.
Figures are matplotlib.figure.Figure objects (no pyplot state, no display needed): savefig writes
PNG, PDF or SVG. Needs matplotlib (Debian: python3-matplotlib).
"""
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, Patch, Rectangle

# One colour per k_i, shared by the cages and the flight's per-module curves.
COLOURS = {0: "#1f77b4", 1: "#d95f02"}
NAMES = {0: "k=0 parallel (tilts along y)", 1: "k=1 perpendicular (tilts along x)"}


def _bits(config, n):
    """The configuration as n ints 0/1 (a bit string, a sequence or an array), checked."""
    bits = [int(c) for c in config] if isinstance(config, str) else [int(b) for b in np.asarray(config).ravel()]
    if len(bits) != n or any(b not in (0, 1) for b in bits):
        raise ValueError(f"the configuration must have {n} bits 0 or 1, got {config!r}")
    return bits


def structure(ax, structure, config=None, *, indices=True, axes=False, legend=True, fontsize=None):
    """Draws the top view of a modopt.Structure on the Axes ax, in cage sides about the centre of mass.

    config: None (cages only) or n bits; each cage then carries its tilt arrow and the colour of
    its k_i. indices: module numbers in the cages. axes: the x and y axes of S at the centre of
    mass. legend: a legend of the two kinds when config is given. Returns ax."""
    n = structure.n
    bits = None if config is None else _bits(config, n)
    uv = np.asarray(structure.positions)[:, :2] / structure.spacing_m
    size = fontsize or 9
    for i, (u, v) in enumerate(uv):
        face = "#f2f2f2" if bits is None else COLOURS[bits[i]]
        ax.add_patch(Rectangle((u - 0.47, v - 0.47), 0.94, 0.94, facecolor=face, edgecolor="#333333",
                               alpha=1 if bits is None else 0.35, lw=1, label=f"module {i}"))
        if bits is not None:
            du, dv = (0.36, 0) if bits[i] else (0, 0.36)
            ax.add_patch(FancyArrowPatch((u - du, v - dv), (u + du, v + dv), arrowstyle="<|-|>",
                                         mutation_scale=10, color="#1a1a1a", lw=1.2, gid=f"tilt {i}"))
        if indices:
            ax.text(u - 0.42, v + 0.42, str(i), fontsize=size, va="top", ha="left")
    if axes:
        for (du, dv), name, colour in [((0.9, 0), "x", "#c62828"), ((0, 0.9), "y", "#2e7d32")]:
            ax.add_patch(FancyArrowPatch((0, 0), (du, dv), arrowstyle="-|>", mutation_scale=12, color=colour, lw=1.5))
            ax.text(1.08 * du, 1.08 * dv, name, color=colour, fontsize=size, ha="center", va="center")
    ax.set_xlim(uv[:, 0].min() - 0.6, uv[:, 0].max() + 0.6)
    ax.set_ylim(uv[:, 1].min() - 0.6, uv[:, 1].max() + 0.6)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if bits is not None and legend:
        kinds = sorted(set(bits))
        ax.legend(handles=[Patch(facecolor=COLOURS[b], alpha=0.35, edgecolor="#333333", label=NAMES[b]) for b in kinds],
                  loc="upper center", bbox_to_anchor=(0.5, 0), fontsize=size, frameon=False, ncol=len(kinds))
    return ax


def flight(run, *, figsize=(7.0, 2.6), fontsize=8):
    """The figure of one simulate() result: the flown path over the reference (x, y), the position
    error over time, and each module's roll over time coloured by its k_i. The default size is a
    two-column paper width (178 mm); the title names the configuration and the outcome."""
    for key in ("t", "position", "position_desired", "roll", "config"):
        if key not in run:
            raise ValueError(f"flight() needs a simulate() result; {key!r} is missing")
    t = np.asarray(run["t"])
    position, desired, roll = (np.asarray(run[k]) for k in ("position", "position_desired", "roll"))
    bits = _bits(run["config"], roll.shape[1])
    fig = Figure(figsize=figsize, layout="constrained")
    ax_xy, ax_err, ax_roll = fig.subplots(1, 3)
    ax_xy.plot(desired[:, 0], desired[:, 1], "k--", lw=1, label="reference")
    ax_xy.plot(position[:, 0], position[:, 1], lw=1.2, label="flown")
    ax_xy.set(xlabel="x [m]", ylabel="y [m]", aspect="equal")
    ax_xy.legend(fontsize=fontsize, frameon=False)
    ax_err.plot(t, 100 * np.linalg.norm(position - desired, axis=1), lw=1.2)
    ax_err.set(xlabel="t [s]", ylabel="position error [cm]")
    for i, b in enumerate(bits):
        ax_roll.plot(t, np.degrees(roll[:, i]), color=COLOURS[b], lw=0.9, label=f"module {i}")
    ax_roll.set(xlabel="t [s]", ylabel="module roll [deg]")
    ax_roll.legend(handles=[Line2D([], [], color=COLOURS[b], label=f"k={b}") for b in sorted(set(bits))],
                   fontsize=fontsize, frameon=False)
    for ax in (ax_xy, ax_err, ax_roll):
        ax.tick_params(labelsize=fontsize)
        ax.xaxis.label.set_size(fontsize)
        ax.yaxis.label.set_size(fontsize)
    effort = run.get("effort_n_s")
    summary = f"configuration {run['config']} along {run.get('trajectory', '?')}: {run.get('outcome', '?')}"
    if effort is not None:
        summary += f", effort {effort:.4f} N s"
    fig.suptitle(summary, fontsize=fontsize + 1)
    return fig
