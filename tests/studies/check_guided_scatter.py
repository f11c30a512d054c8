"""guided.py's surrogate scatter: each panel holds one form along one task, its title names them,
its legend counts that pair's completing points, and its axes carry that task's unit (N for a
wrench set, N s for a trajectory).
    check_guided_scatter.py GUIDED_CSV   (PYTHONPATH holds paper_figures/)"""
import math
import sys

import guided
import plotting

table = plotting.Table(sys.argv[1])
surrogate = plotting.Table(sys.argv[1][:-4] + "_surrogate.csv")
wrench_runs = {r["name"] for r in surrogate.params()["runs"] if "wrenches" in r}
pairs = list(dict.fromkeys((r["run"], r["instance"], r["task"]) for r in surrogate.where(kind="point")))[:2]
panels = guided.draw(table).axes[-len(pairs):]
for ax, (run, instance, task) in zip(panels, pairs):
    count = sum(1 for r in surrogate.where(kind="point", run=run, instance=instance, task=task)
                if r["completed"] == "1" and not math.isinf(plotting.number(r["surrogate"])))
    unit = "[N]" if run in wrench_runs else "[N s]"
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    if ax.get_title() != f"{plotting.short(instance)}, {task}" or legend != [f"{count} completing"] or \
            not ax.get_ylabel().endswith(unit) or not ax.get_xlabel().endswith(unit):
        sys.exit(f"FAIL: panel {ax.get_title()!r}, legend {legend}, axes {ax.get_xlabel()!r} {ax.get_ylabel()!r}; "
                 f"expected {instance}, {task}: {count} completing, in {unit}")
print(f"guided scatter: {len(pairs)} panels, one form and task each, in their units")
