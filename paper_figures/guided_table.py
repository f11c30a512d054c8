"""Markdown summary of bench_guided: per task and method, forms found against forms exhaustive
finds, median and worst gap (and the form of the worst), simulations within guided's budget of
6n, wall time; guided's worst case per task; then one line per form and task.
    guided_table.py GUIDED_CSV"""
import argparse
import statistics

import plotting


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv", help="bench_guided's CSV")
    table = plotting.Table(parser.parse_args().csv)
    table.require(["run", "instance", "n", "method", "found", "gap_percent", "configurations_simulated", "wall_s"])
    print("| task | method | found / exhaustive finds | median gap | worst gap | worst form | sims ≤ 6n | total wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for task in table.distinct("run"):
        exact = {r["instance"]: r for r in table.where(run=task, method="exhaustive")}
        for method in ("subgroup", "subgroup-rank", "guided", "guided-rank"):
            rows = table.where(run=task, method=method)
            if not rows:
                continue
            feasible = [r for r in rows if exact[r["instance"]]["found"] == "found"]
            found = [r for r in feasible if r["found"] == "found"]
            gaps = [plotting.number(r["gap_percent"]) for r in found]
            within = sum(plotting.number(r["configurations_simulated"]) <= 6 * int(r["n"]) for r in rows)
            wall = sum(plotting.numbers(rows, "wall_s"))
            med = f"{statistics.median(gaps):.4f} %" if gaps else "-"
            worst = f"{max(gaps):.4f} %" if gaps else "-"
            worst_form = plotting.short(max(found, key=lambda r: plotting.number(r["gap_percent"]))["instance"]) if found else "-"
            print(f"| {task} | {method} | {len(gaps)} / {len(feasible)} | {med} | {worst} | {worst_form} | "
                  f"{within} / {len(rows)} | {wall:.2f} |")
    print()
    worst_cases(table)
    print()
    print("| task | form | n | optimum | SubGroup gap | SubGroup sims | SubGroup wall [s] | guided gap | guided sims | guided wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in table.where(method="exhaustive"):
        sg, gd = (one_row(table, r, m) for m in ("subgroup", "guided"))
        gap = lambda x: "none" if x["found"] == "none" else f"{plotting.number(x['gap_percent']):+.4f} %"  # noqa: E731
        opt = f"{plotting.number(r['optimum_effort_n_s']):.6f}" if r["found"] == "found" else "none"
        print(f"| {r['run']} | {plotting.short(r['instance'])} | {r['n']} | {opt} | {gap(sg)} | "
              f"{sg['configurations_simulated']} | {plotting.number(sg['wall_s']):.3f} | {gap(gd)} | "
              f"{gd['configurations_simulated']} | {plotting.number(gd['wall_s']):.3f} |")


def one_row(table, exhaustive, method):
    rows = table.where(run=exhaustive["run"], instance=exhaustive["instance"], method=method)
    if not rows:
        raise plotting.FigureError(f"{table.path}: no {method} row for {exhaustive['instance']} in {exhaustive['run']}")
    return rows[0]


def worst_cases(table):
    """Per task, guided's worst case: what it returned against the optimum, and how many module
    flips apart they are."""
    print("| task | worst form | n | guided | optimum | flips apart | gap | sims / budget |")
    print("|---|---|---|---|---|---|---|---|")
    for task in table.distinct("run"):
        found = [r for r in table.where(run=task, method="guided") if r["found"] == "found" and r["gap_percent"]]
        if not found:
            continue
        w = max(found, key=lambda r: plotting.number(r["gap_percent"]))
        flips = sum(a != b for a, b in zip(w["best_config"], w["optimum_config"]))
        print(f"| {task} | {plotting.short(w['instance'])} | {w['n']} | {w['best_config']} | {w['optimum_config']} | "
              f"{flips} | {plotting.number(w['gap_percent']):.4f} % | {w['configurations_simulated']} / {6 * int(w['n'])} |")


if __name__ == "__main__":
    plotting.run(main)
