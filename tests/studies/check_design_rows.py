"""bench_design with chosen rows: a suite without local_modules runs no local row, and with
designs_dir each row's designs file (design_file.hpp) holds the row's best design (the least
completed effort, ties to the lower form index, as the ranking is defined)."""
import csv
import json
import os
import subprocess
import sys

bench, data, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
designs = os.path.join(work, "designs")
suite = {"study": "bench_design", "description": "chosen rows (check_design_rows.py)",
         "full": {"tasks": [{"name": "lissajous", "trajectory": "lissajous:2"},
                            {"name": "lateral-and-yaw", "wrenches": os.path.join(data, "wrenches/lateral-and-yaw.csv")}],
                  "modules": [3], "exact_max_modules": 3, "threads": 1, "designs_dir": designs}}
path = os.path.join(work, "design_rows.json")
json.dump(suite, open(path, "w"))
out = os.path.join(work, "design_rows.csv")
subprocess.run([bench, "--suite", path, "--mode", "full", "--out", out, "--overwrite", "--quiet"], check=True)
rows = list(csv.DictReader(line for line in open(out) if not line.startswith("#")))
assert sorted((r["task"], r["mode"]) for r in rows) == [("lateral-and-yaw", "exact"), ("lateral-and-yaw", "fast"),
                                                        ("lissajous", "exact"), ("lissajous", "fast")], rows
flown = 0
for r in rows:
    f = os.path.join(designs, f"{r['task']}-{r['n']}-{r['mode']}.csv")
    forms = [d for d in csv.DictReader(line for line in open(f) if not line.startswith("#")) if d["outcome"] == "completed"]
    if not forms:  # nothing lifts the task (the wrench set, written for ten modules): no best
        assert r["best_form_index"] == "", (f, r)
        continue
    best = min(forms, key=lambda d: (float(d["effort_n_s"]), int(d["form_index"])))
    assert (best["form_index"], best["bits"]) == (r["best_form_index"], r["best_bits"]), (f, best, r)
    flown += 1
    assert abs(float(best["effort_n_s"]) - float(r["best_effort_n_s"])) <= 1e-8 * float(best["effort_n_s"]), (f, best, r)
print(f"design rows: {len(rows)} rows, each one's best design in its designs file ({flown} flew)")
