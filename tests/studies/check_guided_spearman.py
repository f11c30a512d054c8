"""bench_guided's surrogate CSV: every summary's Spearman correlation recomputed from its own point
rows (ties averaged, as the study ranks), which hold surrogate and effort at 17 digits.
    check_guided_spearman.py GUIDED_SURROGATE_CSV"""
import csv
import math
import sys


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = 0.5 * (i + j)
        i = j + 1
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    mean = 0.5 * (len(a) - 1)
    sab = sum((x - mean) * (y - mean) for x, y in zip(ra, rb))
    return sab / math.sqrt(sum((x - mean) ** 2 for x in ra) * sum((y - mean) ** 2 for y in rb))


with open(sys.argv[1], newline="") as f:
    rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
checked = 0
for s in (r for r in rows if r["kind"] == "summary" and r["spearman"]):
    key = (s["run"], s["instance"], s["task"])
    points = [r for r in rows if r["kind"] == "point" and (r["run"], r["instance"], r["task"]) == key
              and r["completed"] == "1"]
    if not points:
        continue  # not a scatter form
    value = spearman([float(r["surrogate"]) for r in points], [float(r["effort_n_s"]) for r in points])
    if len(points) != int(s["completing"]) or not math.isclose(value, float(s["spearman"]), rel_tol=1e-8):
        sys.exit(f"FAIL: {key}: {len(points)} points give {value!r}, the summary says {s['completing']} "
                 f"and {s['spearman']}")
    checked += 1
print(f"guided spearman: {checked} summaries recomputed from their points")
