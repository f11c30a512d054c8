"""Markdown summary of bench_guided: per task and method, forms found against forms exhaustive
finds, median and worst gap, simulations against the target max(3 x SubGroup's, 6n), wall time;
then one line per form and task.
    guided_table.py GUIDED_CSV"""
import statistics
import sys

import plotting


def main():
    table = plotting.Table(sys.argv[1])
    table.require(["run", "instance", "n", "method", "found", "gap_percent", "configurations_simulated", "wall_s"])
    print("| task | method | found / exhaustive finds | median gap | worst gap | sims ≤ max(3×SubGroup, 6n) | total wall [s] |")
    print("|---|---|---|---|---|---|---|")
    for task in table.distinct("task"):
        exact = {r["instance"]: r for r in table.where(task=task, method="exhaustive")}
        subgroup = {r["instance"]: r for r in table.where(task=task, method="subgroup")}
        for method in ("subgroup", "subgroup-rank", "guided", "guided-rank"):
            rows = table.where(task=task, method=method)
            if not rows:
                continue
            feasible = [r for r in rows if exact[r["instance"]]["found"] == "found"]
            gaps = [plotting.number(r["gap_percent"]) for r in feasible if r["found"] == "found"]
            within = sum(plotting.number(r["configurations_simulated"]) <=
                         max(3 * plotting.number(subgroup[r["instance"]]["configurations_simulated"]), 6 * int(r["n"]))
                         for r in rows)
            wall = sum(plotting.numbers(rows, "wall_s"))
            med = f"{statistics.median(gaps):.4f} %" if gaps else "-"
            worst = f"{max(gaps):.4f} %" if gaps else "-"
            print(f"| {task} | {method} | {len(gaps)} / {len(feasible)} | {med} | {worst} | {within} / {len(rows)} | {wall:.2f} |")
    print()
    print("| task | form | n | optimum | SubGroup gap | SubGroup sims | SubGroup wall [s] | guided gap | guided sims | guided wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in table.where(method="exhaustive"):
        sg, gd = (table.where(task=r["task"], instance=r["instance"], method=m)[0] for m in ("subgroup", "guided"))
        gap = lambda x: "none" if x["found"] == "none" else f"{plotting.number(x['gap_percent']):+.4f} %"  # noqa: E731
        opt = f"{plotting.number(r['optimum_effort_n_s']):.6f}" if r["found"] == "found" else "none"
        print(f"| {r['task']} | {plotting.short(r['instance'])} | {r['n']} | {opt} | {gap(sg)} | "
              f"{sg['configurations_simulated']} | {plotting.number(sg['wall_s']):.3f} | {gap(gd)} | "
              f"{gd['configurations_simulated']} | {plotting.number(gd['wall_s']):.3f} |")


if __name__ == "__main__":
    main()
