#!/bin/bash
# `modopt simulate --out` with a payload writes a stamped time series, and paper_figures/flight.py
# plots it to PNG. Arguments: PYTHON MODOPT FLIGHT_PY WORKDIR.
set -euo pipefail
python=$1 modopt=$2 flight=$3 work=$4
mkdir -p "$work"
csv=$work/run.csv
"$modopt" simulate --form rect:2x3 --config 011010 --trajectory hover:0.5 \
  --payload '[{"mass_kg": 0.02, "cell": [0, 0]}]' --params crazyflie-modquad --out "$csv" --overwrite > "$work/summary.txt"
# The stamp: the magic line, then form, modules, spacing_m, module, payload, config, trajectory, simulation.
expected="modopt simulate time series v1|form|modules|spacing_m|module|payload|config|trajectory|simulation"
got=$(grep '^#' "$csv" | sed -e 's/^# //' -e 's/:.*//' | paste -sd'|')
[ "$got" = "$expected" ] || { echo "stamp keys: $got (expected $expected)"; exit 1; }
grep -qxF '# payload: mass_kg=0.02 cell=0,0 inertia_kg_m2=(0,0,0)' "$csv" || { echo "no payload stamp line"; exit 1; }
grep -qx '# config: 011010' "$csv" || { echo "no config stamp line"; exit 1; }
# Without a payload there is no payload line.
"$modopt" simulate --form rect:2x3 --config 011010 --trajectory hover:0.2 --out "$work/bare.csv" --overwrite > /dev/null
! grep -q '^# payload' "$work/bare.csv" || { echo "an unloaded run has a payload line"; exit 1; }
# An unknown preset and a bad payload are refused with exit code 2, naming the problem.
set +e
out=$("$modopt" simulate --form rect:2x3 --config 011010 --params nope 2>&1); code=$?
[ $code -eq 2 ] && grep -q "presets: crazyflie-modquad, paper" <<< "$out" || { echo "unknown preset: $code $out"; exit 1; }
out=$("$modopt" simulate --form rect:2x3 --config 011010 --payload '[{"mass_kg": 1, "cell": [7, 7]}]' 2>&1); code=$?
[ $code -eq 2 ] && grep -q "payload mass 0: cell \[7, 7\] is not a cell of the form" <<< "$out" || { echo "bad payload: $code $out"; exit 1; }
set -e
rm -f "$work/run.png" "$work/run.pdf"
"$python" "$flight" "$csv" "$work/run"
head -c 8 "$work/run.png" | od -An -c | grep -q 'P   N   G' || { echo "no PNG written"; exit 1; }
echo "flight plot ok"
