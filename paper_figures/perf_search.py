"""Search cost: wall time of every method on every form (one panel per form), one bar per thread
count, with the configurations each method simulated in its tick label."""
import plotting


def draw(table):
    instances = table.distinct("instance")
    methods = table.distinct("method")
    threads = table.distinct("threads")
    fig, axes = plotting.subplots(len(instances), row_height_in=1.9)
    width = 0.8 / len(threads)
    for (ax,), instance in zip(axes, instances):
        present = [m for m in methods if table.where(instance=instance, method=m)]
        for j, method in enumerate(present):
            for t, count in enumerate(threads):
                rows = table.where(instance=instance, method=method, threads=count)
                if rows:
                    ax.bar(j + t * width - 0.4 + width / 2, min(plotting.numbers(rows, "wall_s")), width,
                           color=plotting.color(method), alpha=1.0 if t == len(threads) - 1 else 0.45)
        ax.set_xticks(range(len(present)))
        ax.set_xticklabels([f"{m}\n{table.where(instance=instance, method=m)[0]['configurations_simulated']} sim."
                            for m in present], fontsize=plotting.MIN_PT, rotation=30, ha="right")
        plotting.label(ax, "", "wall time [s]", f"{plotting.short(instance)}: threads " + ", ".join(threads)
                       + " (light to dark)", log="y", legend=0)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "method", "threads", "wall_s", "configurations_simulated"], draw)
