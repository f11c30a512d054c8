"""Search cost: wall time of every method on every form, one bar per thread count, with the
configurations simulated written above each bar."""
import plotting


def draw(table):
    instances = table.distinct("instance")
    methods = table.distinct("method")
    threads = table.distinct("threads")
    fig, ax = plotting.plt.subplots(figsize=(max(8, 1.6 * len(instances) + 4), 4.6))
    width = 0.8 / (len(methods) * len(threads))
    for i, instance in enumerate(instances):
        for j, method in enumerate(methods):
            for t, count in enumerate(threads):
                rows = table.where(instance=instance, method=method, threads=count)
                if not rows:
                    continue
                x = i + (j * len(threads) + t) * width - 0.4 + width / 2
                wall = min(plotting.numbers(rows, "wall_s"))
                ax.bar(x, wall, width, color=plotting.color(method), alpha=1.0 if t == len(threads) - 1 else 0.45,
                       label=f"{method}, {count} thread(s)" if i == 0 else None)
                ax.text(x, wall, rows[0]["configurations_simulated"], ha="center", va="bottom", fontsize=5, rotation=90)
    ax.set_xticks(range(len(instances)))
    ax.set_xticklabels([plotting.short(s) for s in instances])
    plotting.label(ax, "", "wall time [s]", "Search wall time by method (numbers: configurations simulated)", log="y",
                   legend=7, legend_outside=True)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "method", "threads", "wall_s", "configurations_simulated"], draw)
