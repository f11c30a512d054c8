"""Fig. 8: configurations to check against n, exhaustive (2^n) and SubGroup (Σ 2^|G|), for each
family of forms (left, log scale), SubGroup alone on linear axes (right: it grows linearly), and
markers for the configurations each method actually simulated where it ran."""
import plotting


def draw(table):
    fig, ((left,), (keys,), (right,)) = plotting.subplots(3, row_height_in=2.3)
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
    plotting.label(left, "modules n", "configurations", "to check (lines) and simulated (markers)", log="xy", legend=0)
    plotting.legend_panel(keys, left)
    plotting.label(right, "modules n", "configurations", "SubGroup: Σ 2^|G| grows linearly in n")
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, ["family", "n", "method", "log2_to_check", "configurations_simulated"], draw)
