"""The split scheme's relative effort error against CVODE at rtol 1e-12, at the defaults, over forms,
trajectories and configurations (random bits from a fixed seed per form and trajectory; the first that
both integrators complete, two per form of up to 12 modules, one above). One JSON line per flight,
then the largest error (docs/architecture.md, "Integrator"):

    OPENBLAS_NUM_THREADS=1 /usr/bin/python3 scripts/split_accuracy.py build/python > split.jsonl

(The seeds are CRC-32 of the names, so the sample is the same in every run.)
"""
import glob
import json
import os
import random
import sys
import zlib

sys.path.insert(0, sys.argv[1] if len(sys.argv) > 1 else "build/python")
import modopt  # noqa: E402

DATA = os.path.join(os.path.dirname(__file__), "..", "data")
FORMS = ["rect:2x3", "line:3", "square:3", "corner:5", "ring:8"] + sorted(
    f for f in glob.glob(DATA + "/forms/*") if not f.endswith("random") and "square-64" not in f) + sorted(
    glob.glob(DATA + "/forms/random/poly-1[02]-*.txt"))[:2]
TRAJECTORIES = ["lissajous", "lissajous-paper", "helix", "yaw", "hover"] + sorted(
    glob.glob(DATA + "/trajectories/*.json"))

errors = []
for form in FORMS:
    s = modopt.Structure(form)
    for trajectory in TRAJECTORIES:
        rng = random.Random(zlib.crc32(f"{os.path.basename(form)}|{os.path.basename(trajectory)}".encode()))
        found = 0
        for _ in range(12):
            bits = "".join(rng.choice("01") for _ in range(s.n))
            split = modopt.simulate(s, bits, trajectory=trajectory)
            if split["outcome"] != "completed":
                continue
            exact = modopt.simulate(s, bits, trajectory=trajectory, integrator="cvode", rel_tol=1e-12, abs_tol=1e-14)
            if exact["outcome"] != "completed":
                continue
            error = (split["effort_n_s"] - exact["effort_n_s"]) / exact["effort_n_s"]
            errors.append(abs(error))
            print(json.dumps({"form": os.path.basename(form), "trajectory": os.path.basename(trajectory),
                              "config": bits, "split": split["effort_n_s"], "cvode": exact["effort_n_s"],
                              "relative_error": error}), flush=True)
            found += 1
            if found == (2 if s.n <= 12 else 1):
                break
if not errors:
    sys.exit("no flight completed with both integrators")
print("largest |relative error| %.3g over %d flights" % (max(errors), len(errors)))
