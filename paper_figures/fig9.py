"""Fig. 9: accumulated effort e(t) along the trajectory of the configuration each method chose,
one panel per form, with e_min and the gap to the exhaustive optimum in the legend and, inset,
SubGroup's e(t) minus the optimum's."""
import math

import plotting


def draw(table):
    instances = table.distinct("instance")
    fig, axes = plotting.subplots(len(instances), row_height_in=2.8)
    for ax in axes.flat[len(instances):]:
        ax.set_axis_off()
    for ax, instance in zip(axes.flat, instances):
        rows = table.where(instance=instance)
        finals = {m: plotting.number(table.where(instance=instance, method=m)[0]["final_effort_n_s"])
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
            ax.plot(plotting.numbers(mrows, "t_s"), plotting.numbers(mrows, "effort_n_s"), "--" if dashed else "-",
                    lw=1 if dashed else 1.8, color=plotting.color(method), label=label)
        # Inset: SubGroup's e(t) minus the optimum's (exhaustive, or exhaustive-bound in quick mode),
        # where both flew the whole way.
        exact = "exhaustive" if "exhaustive" in finals else "exhaustive-bound"
        ref = [r for r in rows if r["method"] == exact and r["t_s"] != ""]
        others = [m for m in table.distinct("method", rows) if m.startswith("subgroup")]
        curves = {}
        for method in others:
            mrows = [r for r in rows if r["method"] == method and r["t_s"] != ""]
            if ref and len(mrows) == len(ref):
                curves[method] = (plotting.numbers(mrows, "t_s"),
                                  [1000 * (plotting.number(a["effort_n_s"]) - plotting.number(b["effort_n_s"]))
                                   for a, b in zip(mrows, ref)])
        if curves:
            inset = ax.inset_axes([0.58, 0.1, 0.39, 0.33])
            for method, (t, diff) in curves.items():
                inset.plot(t, diff, color=plotting.color(method), lw=1)
            inset.set_title("SubGroup − optimum [mN s]", fontsize=plotting.MIN_PT)
            inset.tick_params(labelsize=plotting.MIN_PT)
            inset.grid(True, alpha=0.3)
        failed = [m for m in finals if finals[m] != finals[m]]
        if failed:
            ax.text(0.98, 0.04, "no configuration completed: " + ", ".join(failed), transform=ax.transAxes,
                    ha="right", fontsize=plotting.MIN_PT, color="#b2182b")
        plotting.label(ax, "t [s]", "effort ∫‖u‖dt [N s]",
                       f"{plotting.short(instance)} (n = {rows[0]['n']}) along {rows[0]['trajectory']}")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "n", "trajectory", "method", "best_config", "final_effort_n_s", "t_s",
                            "effort_n_s"], draw)
