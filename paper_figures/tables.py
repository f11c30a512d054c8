"""Markdown tables of the paper's claims next to modopt's numbers, and of the performance
studies, from the CSV folder that scripts/figures.sh writes (used for the README)."""
import argparse
import os
import statistics

import plotting


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def fig3(t):
    rows = []
    for instance in t.distinct("instance"):
        r = t.where(instance=instance)
        singular = [x for x in r if x["singular"] == "1"]
        paper = "4 singular of 8" if plotting.short(instance) == "corner-3" else "-"
        rows.append([plotting.short(instance), paper, f"{len(singular)} singular of {len(r)}",
                     "; ".join(sorted({x["lost_wrenches"] for x in singular}))])
    return table(["form", "paper (Fig. 3)", "modopt", "what the singular ones lose"], rows)


def fig8(t):
    rows = []
    for r in t.rows:
        if r["method"] == "subgroup" and r["configurations_simulated"] == "" and int(r["n"]) in (4, 9, 10, 16, 36, 64, 100, 144, 256):
            ex = next(x for x in t.where(instance=r["instance"], method="exhaustive") if x["configurations_simulated"] == "")
            rows.append([r["family"], r["n"], ex["configurations_to_check"], r["configurations_to_check"]])
    return table(["family", "n", "exhaustive 2^n", "SubGroup Σ 2^|G| (paper: O(n))"], rows)


def fig9(t):
    rows = []
    for instance in t.distinct("instance"):
        final = {m: t.where(instance=instance, method=m)[0] for m in t.distinct("method", t.where(instance=instance))}
        best = final.get("exhaustive") or final.get("exhaustive-bound")
        sg = final.get("subgroup")
        if not best or not sg:
            continue
        e_best = plotting.number(best["final_effort_n_s"])
        if sg["best_config"]:
            e_sg = plotting.number(sg["final_effort_n_s"])
            gap = f"{100 * (e_sg - e_best) / e_best:.3f} %"
            sg_text = f"{sg['best_config']}, {e_sg:.5f}"
        else:
            gap, sg_text = "none found", "no setting completes"
        rows.append([plotting.short(instance), f"{best['best_config']}, {e_best:.5f}", best["configurations_simulated"],
                     sg_text, sg["configurations_simulated"], gap])
    return table(["form", "exhaustive k_min, e_min [N s]", "simulated", "SubGroup k, e [N s]", "simulated",
                  "gap (paper: near-optimal)"], rows)


def flights(tables):
    rows = []
    for name, t in tables:
        r = t.rows[0]
        rows.append([name, plotting.short(r["instance"]), r["trajectory"], r["outcome"],
                     f"{100 * float(r['rms_position_error_m']):.2f} cm", f"{float(r['max_attitude_error_deg']):.3g}°"])
    return table(["figure", "form", "trajectory", "outcome", "RMS position error", "max attitude error (paper: very small)"], rows)


def allocation(t):
    box = [r for r in t.rows if not r["dock_limit"]]
    ns = sorted({int(r["n"]) for r in box})
    backends = t.distinct("backend", box)
    where = lambda **m: [r for r in box if all(r[k] == v for k, v in m.items())]  # noqa: E731
    for b in ("active-set", "min-norm", "ipopt"):
        for n in ns:
            if not where(backend=b, n=str(n)):
                raise plotting.FigureError(f"{t.path}: no {b} row for n = {n} (the table compares it)")
    median = {(b, n): statistics.median(plotting.numbers(where(backend=b, n=str(n)), "median_us")) for b in backends for n in ns}
    rows = []
    for n in ns:
        active = where(n=str(n))[0]["active_share"]
        cells = [f"{median[(b, n)]:.3g}" for b in backends]
        ratio_floor = median[("active-set", n)] / median[("min-norm", n)]
        ratio_ipopt = median[("ipopt", n)] / median[("active-set", n)]
        diff = max(plotting.numbers(where(backend="active-set", n=str(n)), "max_diff_vs_ipopt"))
        rows.append([n, f"{100 * float(active):.0f} %"] + cells + [f"{ratio_floor:.2f}", f"{ratio_ipopt:.0f}", f"{diff:.1e}"])
    out = table(["n", "bounds active"] + [f"{b} [µs]" for b in backends] +
                ["active-set / floor", "ipopt / active-set", "max ΔF vs ipopt"], rows)
    return out + "\n" + dock_limited(t)


def dock_limited(t):
    """The dock-limited solves (dock-aware allocation), one row per n and backend."""
    limited = [r for r in t.rows if r["dock_limit"]]
    rows = []
    for n in sorted({int(r["n"]) for r in limited}):
        for b in t.distinct("backend", limited):
            rr = [r for r in limited if r["backend"] == b and int(r["n"]) == n]
            if rr:
                rows.append([n, b, rr[0]["dock_limit"], rr[0]["solves"], f"{statistics.median(plotting.numbers(rr, 'median_us')):.3g}",
                             f"{max(plotting.numbers(rr, 'p99_us')):.3g}"])
    return table(["n", "backend", "dock limit", "solves", "median [µs]", "p99 [µs]"], rows)


def simulation(t):
    rows_in = [r for r in t.rows if r["run"] == "scaling"]
    integrators = t.distinct("integrator", rows_in)
    rows = []
    for n in sorted({int(r["n"]) for r in rows_in}):
        cells = []
        for i in integrators:
            rr = [r for r in rows_in if r["integrator"] == i and int(r["n"]) == n]
            cells.append(f"{1000 * min(plotting.numbers(rr, 'wall_per_sim_s')):.3g}" if rr else "")
        split = [r for r in rows_in if r["integrator"] == "split" and int(r["n"]) == n]
        share = f"{100 * statistics.median(plotting.numbers(split, 'allocation_share')):.0f} %" if split else ""
        rows.append([n, rows_in[[int(r["n"]) for r in rows_in].index(n)]["trajectory"]] + cells + [share])
    out = table(["n", "trajectory"] + [f"{i} [ms per s]" for i in integrators] + ["allocation share (split)"], rows)
    cone = [r for r in t.rows if r["run"] == "box-vs-cone"]
    crow = []
    for instance in t.distinct("instance", cone):
        for r in [x for x in cone if x["instance"] == instance and x["repeat"] == "0"]:
            crow.append([plotting.short(instance), r["trajectory"], r["allocator"], r["outcome"], r["effort_n_s"],
                         f"{100 * float(r['rms_position_error_m']):.3f} cm", f"{1000 * float(r['wall_s']):.3g}"])
    return out + "\n" + table(["form", "trajectory", "allocator", "outcome", "effort [N s]", "RMS error", "wall [ms]"], crow)


def search(t):
    rows = []
    for r in t.rows:
        rows.append([plotting.short(r["instance"]), r["method"], r["threads"], r["best_config"] or "none",
                     r["best_effort_n_s"], r["gap_percent"], r["configurations_simulated"], r["control_steps"],
                     f"{float(r['wall_s']):.3g}"])
    return table(["form", "method", "threads", "k", "e [N s]", "gap %", "simulated", "control steps", "wall [s]"], rows)


def docks(t):
    """Two tables: per task and form the effort optimum's peak dock utilisation and what each dock
    limit costs; per curve form e_min against the magnets' pull, with the weakest pull that flies."""
    def effort(r):
        return f"{r['best_config']}, {plotting.number(r['excess_percent']):+.3f} %" if r["best_config"] else "none"

    def peak(r):
        return f"{plotting.number(r['peak_dock_utilisation']):.4f}" if r["best_config"] else "-"

    def share(r):
        return f"{100 * plotting.number(r['holding_share']):.1f} %" if r["holding_share"] else "-"

    rows = []
    for o in t.where(kind="optimum"):
        for fraction in t.distinct("limit_fraction", [r for r in t.rows if r["kind"] == "limit"]):
            found = {r["allocation"]: r for r in t.where(kind="limit", trajectory=o["trajectory"], instance=o["instance"],
                                                         limit_fraction=fraction)}
            if not found:
                continue
            box, aware = found.get("box"), found.get("dock-aware")
            rows.append([o["trajectory"], plotting.short(o["instance"]), o["method"],
                         f"{o['best_config']}, {plotting.number(o['effort_n_s']):.5f}", peak(o), share(o),
                         f"{float(fraction):g} u* = {plotting.number(box['dock_limit']):.4f}", effort(box), share(box),
                         effort(aware), peak(aware)])
    limits = table(["task", "form", "method", "optimum k, e_min [N s]", "u*", "docks hold (u ≤ 1)", "limit U",
                    "box + constraint", "hold under U", "dock-aware", "flown u"], rows)
    rows = []
    for key in dict.fromkeys((r["trajectory"], r["instance"]) for r in t.rows if r["kind"] == "curve"):
        trajectory, instance = key
        for pull in t.distinct("magnet_pull_n", t.where(kind="curve", trajectory=trajectory, instance=instance)):
            found = {r["allocation"]: r for r in t.where(kind="curve", trajectory=trajectory, instance=instance,
                                                         magnet_pull_n=pull)}
            cells = []
            for allocation in ("box", "dock-aware"):
                r = found.get(allocation)  # missing while the study still runs
                cells += [effort_cell(r), share(r)] if r else ["", ""]
            rows.append([trajectory, plotting.short(instance), f"{plotting.number(pull):.4g}"] + cells)
        for r in t.rows:
            if r["kind"] in ("threshold", "infeasible") and (r["trajectory"], r["instance"]) == key:
                what = "weakest that flies" if r["kind"] == "threshold" else "strongest that does not"
                rows.append([trajectory, plotting.short(instance), f"{plotting.number(r['magnet_pull_n']):.4g}: {what}",
                             *(([effort_cell(r), share(r)] if r["allocation"] == "box" else ["", ""]) +
                               ([effort_cell(r), share(r)] if r["allocation"] == "dock-aware" else ["", ""]))])
    curve = table(["task", "form", "pull P [N]", "box e_min (k)", "box: fly, docks hold", "dock-aware e_min (k)",
                   "dock-aware: fly"], rows)
    return limits + "\n" + curve


def effort_cell(r):
    return f"{plotting.number(r['effort_n_s']):.5f} ({r['best_config']})" if r["best_config"] else "none"


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv_dir", help="folder with fig3.csv ... search.csv, docks.csv")
    args = parser.parse_args()
    load = lambda name: plotting.Table(os.path.join(args.csv_dir, name + ".csv")).require([])  # noqa: E731
    print("### Fig. 3\n\n" + fig3(load("fig3")))
    print("### Fig. 8\n\n" + fig8(load("fig8")))
    print("### Fig. 9\n\n" + fig9(load("fig9")))
    print("### Figs. 10-11\n\n" + flights([("Fig. 10", load("fig10")), ("Fig. 11", load("fig11"))]))
    print("### Allocation per solve (median)\n\n" + allocation(load("allocation")))
    print("### Simulation cost\n\n" + simulation(load("simulation")))
    print("### Search\n\n" + search(load("search")))
    print("### Docks\n\n" + docks(load("docks")))


if __name__ == "__main__":
    plotting.run(main)
