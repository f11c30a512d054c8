#!/usr/bin/env bash
# Fast mode finds the optimum of a stored exact design (data/ground_truth/design/, every form x
# every configuration): the same form, configuration and effort (to 1e-12 relative), and no design
# better than any stored row. The stored file is first resumed in exact mode, which checks its stamp
# against this engine (module, task, settings) without simulating: every form's row is there.
# usage: design_ground_truth.sh MODOPT STORED.csv.gz WORKDIR MODULES TASK_ARGS...
set -euo pipefail
modopt=$1 stored=$2 work=$3 modules=$4
shift 4
mkdir -p "$work" && cd "$work"
gunzip -c "$stored" > exact.csv
"$modopt" design --modules "$modules" "$@" --method exact --resume --out exact.csv --threads 2 --json > exact.json
"$modopt" design --modules "$modules" "$@" --method fast --threads 2 --json > fast.json
python3 - exact.json fast.json <<'PY'
import json, sys
exact, fast = (json.load(open(p)) for p in sys.argv[1:3])
assert exact["forms_resumed"] == exact["forms_searched"] == exact["forms_candidate"], "the stored design is not complete"
e, f = exact["best"], fast["best"]
for key in ("form_index", "cells", "bits"):
    assert e[key] == f[key], f"{key}: exact {e[key]}, fast {f[key]}"
assert abs(e["effort_n_s"] - f["effort_n_s"]) <= 1e-12 * e["effort_n_s"], (e["effort_n_s"], f["effort_n_s"])
assert all(d["effort_n_s"] >= e["effort_n_s"] * (1 - 1e-12) for d in fast["designs"] if d["outcome"] == "completed")
print(f"ok: fast mode finds the stored exact optimum of {exact['forms_candidate']} forms: form {f['form_index']}, "
      f"bits {f['bits']}, {f['effort_n_s']:.7g} N s, {fast['configurations_simulated']} configurations simulated "
      f"against {exact['configurations_simulated']}")
PY
