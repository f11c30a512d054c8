#!/usr/bin/env python3
"""Quickstart of the modopt Python module: search the 2x5 rectangle for the configuration with the
least control effort along `lissajous`, compare SubGroup (Alg. 3) with exhaustive search (Alg. 1),
and plot the best flight.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/quickstart.py [--out flight.png]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import modopt

HERE = os.path.dirname(os.path.abspath(__file__))
FORM = os.path.join(HERE, "..", "..", "data", "forms", "rect-2x5.txt")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--form", default=FORM, help="form file or spec (default: the 2x5 rectangle)")
    parser.add_argument("--trajectory", default="lissajous")
    parser.add_argument("--out", default="quickstart-flight.png", help="PNG of the best flight")
    args = parser.parse_args()

    structure = modopt.Structure(modopt.load_form(args.form))
    print(f"{structure.form.name}: {structure.n} modules, {structure.mass_kg:.3f} kg")
    print(f"subgroups (Alg. 2, search order): {modopt.subgroups(structure)}")

    print(f"\n{'method':<12}{'best':>14}{'effort [N s]':>15}{'simulated':>11}{'of':>7}{'wall [s]':>10}")
    results = {}
    for method in ["subgroup", "exhaustive"]:
        r = modopt.search(structure, trajectory=args.trajectory, method=method)
        results[method] = r
        effort = "-" if r["best_effort"] is None else f"{r['best_effort']:.6f}"
        print(f"{method:<12}{r['best_config'] or 'none':>14}{effort:>15}{r['configurations_simulated']:>11}"
              f"{r['configurations_total']:>7}{r['wall_time_s']:>10.3f}")
    sub, exh = results["subgroup"], results["exhaustive"]
    if exh["best_config"] is None:
        print("no configuration completes the task")
        return
    if sub["best_effort"] is not None:
        gap = 100 * (sub["best_effort"] - exh["best_effort"]) / exh["best_effort"]
        print(f"SubGroup is {gap:+.3f} % from the optimum with "
              f"{sub['configurations_simulated']} of {exh['configurations_simulated']} simulations")

    best = exh["best_config"]
    run = modopt.simulate(structure, best, trajectory=args.trajectory)
    print(f"\nbest flight {best}: {run['outcome']}, effort {run['effort_n_s']:.6f} N s, "
          f"RMS position error {100 * run['rms_position_error_m']:.2f} cm")
    plot(run, structure, best, args.out)
    print(f"wrote {args.out}")


def plot(run, structure, config, path):
    fig, (ax_xy, ax_err, ax_roll) = plt.subplots(1, 3, figsize=(13, 4))
    ax_xy.plot(run["position_desired"][:, 0], run["position_desired"][:, 1], "k--", label="reference")
    ax_xy.plot(run["position"][:, 0], run["position"][:, 1], label="flown")
    ax_xy.set(xlabel="x [m]", ylabel="y [m]", title=f"{config} along {run['trajectory']}", aspect="equal")
    ax_xy.legend()
    error_cm = 100 * np.linalg.norm(run["position"] - run["position_desired"], axis=1)
    ax_err.plot(run["t"], error_cm)
    ax_err.set(xlabel="t [s]", ylabel="position error [cm]", title=f"effort {run['effort_n_s']:.4f} N s")
    for i in range(structure.n):
        ax_roll.plot(run["t"], np.degrees(run["roll"][:, i]), lw=0.8)
    ax_roll.set(xlabel="t [s]", ylabel="module roll [deg]", title="roll of each module")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
