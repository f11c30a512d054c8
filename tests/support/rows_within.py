#!/usr/bin/env python3
"""rows_within.py STORED OUT [REL]: the results rows of OUT are those of STORED (either may be
gzipped): the same stamp, and per row the same bits, rank, outcome, reason, time reached and
control steps exactly, the effort within REL relative (default 1e-12; the allocation's fast path
and its exact solver agree to rounding, not bit for bit). wall_time_s is not compared. A STORED
file written before the margins columns lacks them: its columns are compared, by name."""
import csv, gzip, sys


def read(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
        lines = f.read().splitlines()
    stamp = [l for l in lines if l.startswith("#")]
    rows = list(csv.reader(l for l in lines if not l.startswith("#")))
    return stamp, rows[0], rows[1:]


def main():
    stored, out = sys.argv[1], sys.argv[2]
    rel = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-12
    s_stamp, s_head, s_rows = read(stored)
    o_stamp, o_head, o_rows = read(out)
    if s_stamp != o_stamp or not set(s_head) <= set(o_head):
        sys.exit(f"FAIL: the stamp or header of {out} differs from {stored}")
    # The stored file's columns, by name, in both (a file written before the margins lacks them).
    o_rows = [[r[o_head.index(name)] for name in s_head] for r in o_rows]
    if len(s_rows) != len(o_rows):
        sys.exit(f"FAIL: {len(o_rows)} rows in {out}, {len(s_rows)} in {stored}")
    effort = s_head.index("effort_n_s")
    exact = [i for i, name in enumerate(s_head) if name not in ("effort_n_s", "wall_time_s")]
    worst = 0.0
    for n, (a, b) in enumerate(zip(s_rows, o_rows), start=1):
        if [a[i] for i in exact] != [b[i] for i in exact] or (a[effort] == "") != (b[effort] == ""):
            sys.exit(f"FAIL: row {n} differs:\n  {a}\n  {b}")
        if a[effort]:
            x, y = float(a[effort]), float(b[effort])
            worst = max(worst, abs(x - y) / max(abs(x), 1e-300))
            if abs(x - y) > rel * abs(x):
                sys.exit(f"FAIL: row {n} ({a[0]}): effort {y!r} against {x!r}, beyond {rel} relative")
    print(f"ok: {len(o_rows)} rows as stored; largest relative effort difference {worst:.3g}")


if __name__ == "__main__":
    main()
