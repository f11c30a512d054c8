#!/usr/bin/env python3
"""check_docks_study.py MODOPT CSV WORKDIR: every row of a study_docks CSV against modopt search
itself. Exhaustive optima are searched again with --dock-loads, and their results file is the
oracle of the box rows (the least effort among the rows whose peak utilisation u is within the
limit; at pull sP within 1, u <= s, since the box allocation does not see the magnets); each box
row is also searched with --dock-limit (and --magnet-pull-n), each dock-aware row with an
experiment file that sets allocation.dock_utilisation_max; the box threshold completes at its
printed pull (the cell given back to modopt) and not just below."""
import csv
import json
import math
import os
import subprocess
import sys


def study_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    modopt, study_csv, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    suite_dir = None
    with open(study_csv) as f:
        for line in f:
            if line.startswith("# suite:"):
                suite_dir = os.path.dirname(line.split(":", 1)[1].strip())
    rows = study_rows(study_csv)
    failures, checked = [], 0
    counter = [0]

    def search(row, method, *extra, experiment=None):
        form = row["instance"] if ":" in row["instance"] else os.path.join(suite_dir, row["instance"])
        args = [modopt, "search", "--form", form, "--trajectory", row["trajectory"], "--method", method,
                "--dock-loads", "--threads", "2", "--quiet", "--json", *extra]
        if experiment is not None:
            counter[0] += 1
            path = os.path.join(work, f"experiment-{counter[0]}.json")
            with open(path, "w") as f:
                json.dump(experiment, f)
            args += ["--experiment", path]
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode not in (0, 1):
            sys.exit(f"FAIL: {' '.join(args)} exited {done.returncode}: {done.stderr}")
        return json.loads(done.stdout)

    def expect(what, row, config, effort):
        nonlocal checked
        checked += 1
        same = row["best_config"] == config and (
            (not row["effort_n_s"] and effort is None) or
            (row["effort_n_s"] and effort is not None and math.isclose(float(row["effort_n_s"]), effort, rel_tol=1e-8)))
        if not same:
            failures.append(f"{what} {row['kind']} {row['allocation']} {row['instance']} U={row['dock_limit']} "
                            f"P={row['magnet_pull_n']}: study {row['best_config']!r} {row['effort_n_s']}, "
                            f"oracle {config!r} {effort}")

    def best(result):
        return (result.get("best_config") or "", result["best_effort"] if result.get("best_config") else None)

    oracle_rows = {}  # (trajectory, instance) -> [(bits, effort, u)] of the exhaustive optimum search
    for row in rows:
        if row["kind"] != "optimum" or row["method"] != "exhaustive":
            continue
        out = os.path.join(work, f"rows-{len(oracle_rows)}.csv")
        result = search(row, "exhaustive", "--out", out, "--overwrite")
        expect("search", row, *best(result))
        table = study_rows(out)
        found = [(r["bits"], float(r["effort_n_s"]), float(r["peak_dock_utilisation"]))
                 for r in table if r["outcome"] == "completed"]
        oracle_rows[(row["trajectory"], row["instance"])] = (found, len(table))
        holding = sum(u <= 1 for _, _, u in found) / len(table)
        if not math.isclose(holding, float(row["holding_share"]), rel_tol=1e-8):
            failures.append(f"holding share {row['instance']}: study {row['holding_share']}, rows {holding}")
        peak = [u for bits, _, u in found if bits == row["best_config"]][0]
        if not math.isclose(peak, float(row["peak_dock_utilisation"]), rel_tol=1e-8):
            failures.append(f"u* {row['instance']}: study {row['peak_dock_utilisation']}, rows {peak}")

    def from_rows(row, scale_limit):
        found, total = oracle_rows[(row["trajectory"], row["instance"])]
        held = [(e, bits) for bits, e, u in found if u <= scale_limit]
        if not math.isclose(len(held) / total, float(row["holding_share"]), rel_tol=1e-8):
            failures.append(f"share {row['kind']} {row['instance']} U={row['dock_limit']}: study "
                            f"{row['holding_share']}, rows {len(held) / total}")
        e, bits = min(held) if held else (None, "")
        return bits, e

    default_pull = None
    for row in rows:
        if row["kind"] == "optimum" and row["method"] != "exhaustive":
            expect("search", row, *best(search(row, row["method"])))
        if row["kind"] == "optimum":
            default_pull = float(row["magnet_pull_n"])
    for row in rows:
        kind, alloc = row["kind"], row["allocation"]
        exhaustive = (row["trajectory"], row["instance"]) in oracle_rows
        method = "exhaustive" if exhaustive else (row["method"] if row["method"] != "none" else None)
        if kind == "limit" and method:
            u = float(row["dock_limit"])
            if alloc == "box":
                if exhaustive:
                    expect("rows", row, *from_rows(row, u))
                expect("search", row, *best(search(row, method, "--dock-limit", row["dock_limit"])))
            else:
                expect("search", row, *best(search(row, method, experiment={
                    "simulation": {"allocation": {"dock_utilisation_max": u}}})))
        elif kind in ("curve", "threshold", "infeasible"):
            pull = float(row["magnet_pull_n"])
            if alloc == "box":
                if kind == "curve":
                    expect("rows", row, *from_rows(row, pull / default_pull))
                    expect("search", row, *best(search(row, "exhaustive", "--dock-limit", "1", "--magnet-pull-n",
                                                       row["magnet_pull_n"])))
                else:  # exact: something completes at the printed pull, nothing just below
                    above = search(row, "exhaustive", "--dock-limit", "1", "--magnet-pull-n", row["magnet_pull_n"])
                    below = search(row, "exhaustive", "--dock-limit", "1", "--magnet-pull-n", repr(pull * (1 - 1e-6)))
                    expect("above", row, *best(above))
                    if below.get("best_config"):
                        failures.append(f"box threshold {row['instance']}: {below['best_config']} completes below it")
            else:
                expect("search", row, *best(search(row, "exhaustive", "--magnet-pull-n", row["magnet_pull_n"],
                                                   experiment={"simulation": {"allocation": {"dock_utilisation_max": 1}}})))
    if failures:
        sys.exit("FAIL:\n  " + "\n  ".join(failures))
    if checked == 0:
        sys.exit("FAIL: no rows checked")
    print(f"docks study: {checked} results agree with modopt search")


if __name__ == "__main__":
    main()
