"""Docks that hold (study_docks): e_min (over the 1 N optimum) against the magnets' pull with the
box allocator under the search constraint (solid) and with dock-aware allocation (dashed), the smallest pull at which
anything completes marked; the share of configurations that complete with their docks held; and
per trajectory the effort that each dock limit U = f u* costs over the optimum (× where no
configuration completes under it)."""
import plotting

STYLE = {"box": "-", "dock-aware": "--"}
MARKER = {"box": "o", "dock-aware": "s"}


def curve_panels(table, ax_effort, ax_share):
    curves = [r for r in table.rows if r["kind"] == "curve"]
    keys = []
    for r in curves:
        if (r["trajectory"], r["instance"]) not in keys:
            keys.append((r["trajectory"], r["instance"]))
    for i, (trajectory, instance) in enumerate(keys):
        colour = plotting.PALETTE[i % len(plotting.PALETTE)]
        for allocation in STYLE:
            rows = sorted(table.where(kind="curve", trajectory=trajectory, instance=instance, allocation=allocation),
                          key=lambda r: plotting.number(r["magnet_pull_n"]))
            name = f"{plotting.short(instance)}, {trajectory}, {allocation}"
            ax_effort.plot(plotting.numbers(rows, "magnet_pull_n"), plotting.numbers(rows, "excess_percent"),
                           STYLE[allocation], color=colour, lw=1.2, label=name)
            ax_share.plot(plotting.numbers(rows, "magnet_pull_n"),
                          [100 * v for v in plotting.numbers(rows, "holding_share")], STYLE[allocation], color=colour,
                          lw=1.2)
            for t in table.where(kind="threshold", trajectory=trajectory, instance=instance, allocation=allocation):
                ax_effort.plot([plotting.number(t["magnet_pull_n"])], [plotting.number(t["excess_percent"])],
                               MARKER[allocation], color=colour, ms=4, mfc="none")
    plotting.label(ax_effort, "magnet pull P [N]", "e_min over the optimum [%]", "e_min vs pull (○ □: weakest that flies)",
                   log="x", legend=0)
    plotting.label(ax_share, "magnet pull P [N]", "completing, docks held [%]", "Share of configurations", log="x",
                   legend=0)


def limit_panel(table, ax, trajectory):
    rows = [r for r in table.rows if r["kind"] == "limit" and r["trajectory"] == trajectory]
    instances = table.distinct("instance", rows)
    fractions = table.distinct("limit_fraction", rows)
    top = max([plotting.number(r["excess_percent"]) for r in rows if r["effort_n_s"]] + [0.0])
    for allocation in STYLE:
        for j, fraction in enumerate(fractions):
            xs, ys, missed = [], [], []
            for i, instance in enumerate(instances):
                for r in table.where(kind="limit", trajectory=trajectory, instance=instance, allocation=allocation,
                                     limit_fraction=fraction):
                    x = i + (-0.2 if allocation == "box" else 0.2) + 0.08 * (j - (len(fractions) - 1) / 2)
                    (xs if r["effort_n_s"] else missed).append(x)
                    if r["effort_n_s"]:
                        ys.append(plotting.number(r["excess_percent"]))
            colour = plotting.PALETTE[j % len(plotting.PALETTE)]
            ax.scatter(xs, ys, marker=MARKER[allocation], s=14, color=colour if allocation == "box" else "none",
                       edgecolors=colour, linewidths=1, label=f"{allocation}, U = {float(fraction):g} u*")
            ax.scatter(missed, [1.05 * top + 1e-3] * len(missed), marker="x", s=16, color=colour, linewidths=1)
    ax.set_xticks(range(len(instances)))
    ax.set_xticklabels([plotting.short(i) for i in instances], rotation=30, ha="right")
    plotting.label(ax, "", "effort over e_min [%]", f"Cost of a dock limit along {trajectory}", legend=0)


def draw(table):
    trajectories = table.distinct("trajectory", [r for r in table.rows if r["kind"] == "limit"])
    has_curve = any(r["kind"] == "curve" for r in table.rows)
    # Legend rows are short: a curve legend has a line per curve, the limits' one a single line.
    curves = len({(r["trajectory"], r["instance"]) for r in table.rows if r["kind"] == "curve"})
    heights = ([2.1, 2.1, 0.25 + 0.16 * 2 * curves] if has_curve else []) + [2.1] * len(trajectories) + [0.45]
    fig, axes = plotting.subplots(len(heights), row_height_in=sum(heights) / len(heights),
                                  gridspec_kw={"height_ratios": heights})
    axes = [row[0] for row in axes]
    at = 0
    if has_curve:
        curve_panels(table, axes[0], axes[1])
        plotting.legend_panel(axes[2], axes[0])
        at = 3
    for ax, trajectory in zip(axes[at:], trajectories):
        limit_panel(table, ax, trajectory)
    if trajectories:
        plotting.legend_panel(axes[-1], axes[at])
    else:
        axes[-1].set_axis_off()
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["kind", "trajectory", "instance", "n", "allocation", "magnet_pull_n", "limit_fraction",
                            "best_config", "effort_n_s", "excess_percent", "holding_share"], draw)
