"""Search cost: wall time of every method on every form (one panel per form), one bar per thread
count, with the configurations each method simulated in its label. A panel whose times span less
than a decade has a linear axis from zero, so that bar lengths compare honestly."""
import plotting


def draw(table):
    instances = table.distinct("instance")
    methods = table.distinct("method")
    present = {i: [m for m in methods if table.where(instance=i, method=m)] for i in instances}
    heights = [1.0 + 0.42 * len(present[i]) for i in instances]
    fig, axes = plotting.subplots(len(instances), row_height_in=sum(heights) / len(heights),
                                  gridspec_kw={"height_ratios": heights})
    for (ax,), instance in zip(axes, instances):
        threads = sorted({r["threads"] for r in table.where(instance=instance)}, key=int)
        height = 0.8 / len(threads)
        times = []
        for j, method in enumerate(present[instance]):
            for t, count in enumerate(threads):
                rows = table.where(instance=instance, method=method, threads=count)
                if rows:
                    times.append(min(plotting.numbers(rows, "wall_s")))
                    ax.barh(j + t * height - 0.4 + height / 2, times[-1], height, color=plotting.color(method),
                            alpha=1.0 if t == len(threads) - 1 else 0.45)
        ax.set_yticks(range(len(present[instance])))
        ax.set_yticklabels([f"{m}\n{table.where(instance=instance, method=m)[0]['configurations_simulated']} sim."
                            for m in present[instance]], fontsize=plotting.MIN_PT)
        ax.invert_yaxis()
        wide = max(times) > 10 * min(times)
        plotting.label(ax, "wall time [s]", "", f"{plotting.short(instance)}: " + ", ".join(threads)
                       + (" threads, light to dark" if len(threads) > 1 else " threads"), log="x" if wide else "",
                       legend=0)
        if not wide:
            ax.set_xlim(0, 1.08 * max(times))
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "method", "threads", "wall_s", "configurations_simulated"], draw)
