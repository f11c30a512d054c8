"""Fig. 8: configurations to check against n, exhaustive (2^n) and SubGroup (Σ 2^|G|), for each
family of forms (left, log scale), SubGroup alone on linear axes (right: it grows linearly), and
markers for the configurations each method actually simulated where it ran."""
import plotting


def draw(table):
    fig, (left, right) = plotting.plt.subplots(1, 2, figsize=(10, 4.2))
    styles = {"square": "-", "line": "--"}
    markers = {"square": "o", "line": "s"}
    for family in table.distinct("family"):
        rows = table.where(family=family)
        for method in ("exhaustive", "subgroup"):
            counted = [r for r in rows if r["method"] == method and r["configurations_simulated"] == ""]
            n = plotting.numbers(counted, "n")
            counts = [2.0 ** v for v in plotting.numbers(counted, "log2_to_check")]
            left.plot(n, counts, styles.get(family, ":"), color=plotting.color(method), label=f"{method}, {family}s")
            if method == "subgroup":
                right.plot(n, counts, styles.get(family, ":") + markers.get(family, "."), ms=3,
                           color=plotting.color(method), label=f"subgroup, {family}s")
        simulated = [r for r in rows if r["configurations_simulated"] != ""]
        for method in table.distinct("method", simulated):
            mrows = [r for r in simulated if r["method"] == method]
            counts = [max(c, 0.8) for c in plotting.numbers(mrows, "configurations_simulated")]
            left.plot(plotting.numbers(mrows, "n"), counts, markers.get(family, "x"), mfc="none",
                      color=plotting.color(method), label=f"{method} simulated, {family}s")
    left.set_yscale("log")
    left.set_xscale("log", base=2)
    left.set_title("to check (lines) and simulated (markers)")
    right.set_title("SubGroup: Σ 2^|G| grows linearly in n")
    for ax in (left, right):
        ax.set_xlabel("modules n")
        ax.set_ylabel("configurations")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["family", "n", "method", "log2_to_check", "configurations_simulated"], draw)
