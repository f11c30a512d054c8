"""bench_allocation: a form's rows do not depend on the other forms of the suite (each form's
wrench sequence has its own generator), and max_diff_vs_ipopt is empty when no step was solved
by both (the cone refuses every step on the 3-module corner).
    check_allocation_streams.py BENCH_ALLOCATION DATA_DIR WORK_DIR"""
import csv
import json
import os
import subprocess
import sys

bench, data, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
corner = os.path.join(data, "forms/corner-3.json")
# Every column but the timings, which differ from run to run.
MEASURED = ["config", "solves", "active_share", "dock_bound_share", "infeasible", "failed", "mean_iterations",
            "max_diff_vs_ipopt", "max_dock_utilisation"]


def rows(name, instances):
    suite = {"study": "bench_allocation", "description": "streams (check_allocation_streams.py)",
             "full": {"instances": instances, "backends": ["active-set", "ipopt", "ipopt-cone"], "steps": 60,
                      "rate_hz": 200, "repeats": 1, "seed": 1, "dock_instances": ["rect:2x5"],
                      "dock_backends": ["active-set"], "dock_limit_fraction": 0.8, "dock_ipopt_steps": 3}}
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(suite, f)
    out = os.path.join(work, name + ".csv")
    subprocess.run([bench, "--suite", path, "--out", out, "--overwrite", "--quiet"], check=True)
    with open(out, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


alone = rows("alone", ["rect:2x5"])
after = rows("after", [corner, "rect:2x5"])
key = lambda r: (r["instance"], r["backend"], r["dock_limit"], r["repeat"])  # noqa: E731
picked = {key(r): [r[c] for c in MEASURED] for r in after if r["instance"] == "rect:2x5"}
for r in alone:
    if picked.get(key(r)) != [r[c] for c in MEASURED]:
        sys.exit(f"FAIL: rect:2x5 {r['backend']} {r['dock_limit']} alone {[r[c] for c in MEASURED]}, "
                 f"after the corner {picked.get(key(r))}")
for r in after:
    if r["instance"] == corner and r["backend"] == "ipopt-cone":
        if int(r["infeasible"]) + int(r["failed"]) != int(r["solves"]):
            sys.exit(f"FAIL: the cone solved some of the corner's steps, so this check has no case: {r}")
        if r["max_diff_vs_ipopt"] != "":
            sys.exit(f"FAIL: max_diff_vs_ipopt {r['max_diff_vs_ipopt']!r} with no step compared")
print(f"allocation streams: {len(alone)} rows of rect:2x5 equal alone and after the corner")
