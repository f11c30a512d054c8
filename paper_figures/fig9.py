"""Fig. 9: accumulated effort e(t) along the trajectory of the configuration each method chose,
one panel per form, with e_min and the gap to the exhaustive optimum in the legend."""
import math

import plotting


def draw(table):
    instances = table.distinct("instance")
    cols = min(2, len(instances))
    lines = math.ceil(len(instances) / cols)
    fig, axes = plotting.plt.subplots(lines, cols, figsize=(5.2 * cols, 3.6 * lines), squeeze=False)
    for ax in axes.flat[len(instances):]:
        ax.set_axis_off()
    for ax, instance in zip(axes.flat, instances):
        rows = table.where(instance=instance)
        finals = {m: plotting.number(table.where(instance=instance, method=m)[0]["final_effort_ns"])
                  for m in table.distinct("method", rows)}
        best = finals.get("exhaustive", finals.get("exhaustive-bound", math.nan))
        for method in table.distinct("method", rows):
            mrows = [r for r in rows if r["method"] == method and r["t_s"] != ""]
            if not mrows:
                continue
            gap = 100 * (finals[method] - best) / best if best == best else math.nan
            label = f"{method} {mrows[0]['best_config']}: {finals[method]:.5g} N s"
            if method.startswith("subgroup") and gap == gap:
                label += f" (+{gap:.3f} %)"
            dashed = method not in ("exhaustive", "subgroup")
            ax.plot(plotting.numbers(mrows, "t_s"), plotting.numbers(mrows, "effort_ns"), "--" if dashed else "-",
                    lw=1 if dashed else 1.8, color=plotting.color(method), label=label)
        failed = [m for m in finals if finals[m] != finals[m]]
        if failed:
            ax.text(0.98, 0.04, "no configuration completed: " + ", ".join(failed), transform=ax.transAxes,
                    ha="right", fontsize=7, color="#b2182b")
        ax.set_title(f"{plotting.short(instance)} (n = {rows[0]['n']}) along {rows[0]['trajectory']}")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("accumulated effort ∫‖u‖dt [N s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "n", "trajectory", "method", "best_config", "final_effort_ns", "t_s",
                            "effort_ns"], draw)
