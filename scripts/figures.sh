#!/usr/bin/env bash
# Regenerates every study CSV and every figure (paper Figs. 3, 8-11, the performance figures and the dock study).
#   scripts/figures.sh [--quick|--tiny] [--out DIR] [--docs] [--replot] [--animate]
#   --quick   minutes on 2 cores (shorter sequences, fewer forms and repeats); default: full
#   --out     output folder (default figures-out/, ignored by git): DIR/csv/*.csv, DIR/*.png|pdf
#   --docs    also write small PNGs into docs/figures/ (what the README shows)
#   --replot  only redraw the figures and tables from the CSV already in DIR/csv
#   --animate also fly the 2x5 rectangle's SubGroup configuration along lissajous and write
#             DIR/flight-rect-2x5.gif (paper_figures/animate.py; fewer frames in quick and tiny)
# The figure scripts run on Debian's /usr/bin/python3; PYTHON=... names another interpreter.
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: scripts/figures.sh [--quick|--tiny] [--out DIR] [--docs] [--replot] [--animate]"
mode=full out=figures-out docs=0 replot=0 animate=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) mode=quick ;;
    --tiny) mode=tiny ;;
    --out) [ $# -ge 2 ] && [ -n "$2" ] || { echo "scripts/figures.sh: --out needs a folder" >&2; echo "$usage" >&2; exit 2; }
      out="$2"; shift ;;
    --docs) docs=1 ;;
    --replot) replot=1 ;;
    --animate) animate=1 ;;
    -h | --help) echo "$usage"; exit 0 ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
  shift
done
if [ "$replot" = 0 ]; then
  bash scripts/setup.sh
  export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build -j "$(nproc)"
fi
mkdir -p "$out/csv"
bench=build/benchmarks
python=${PYTHON:-/usr/bin/python3}  # Debian's, with numpy and matplotlib (docs/dependencies.md)

# study executable, suite, CSV name, figure script
while read -r study suite name script; do
  if [ "$replot" = 0 ]; then
    echo "== $name ($study, $mode)"
    # --overwrite: a rerun replaces the CSV of the folder, as it always has
    "$bench/$study" --suite "data/suites/$suite.json" --mode "$mode" --out "$out/csv/$name.csv" --overwrite
  fi
  "$python" "paper_figures/$script.py" "$out/csv/$name.csv" "$out/$name"
  if [ "$docs" = 1 ]; then
    mkdir -p docs/figures
    "$python" "paper_figures/$script.py" "$out/csv/$name.csv" "docs/figures/$name" --dpi 150 > /dev/null  # 85 mm at 150 dpi: 502 px
    rm -f "docs/figures/$name.pdf"
  fi
done <<'STUDIES'
study_fig3 study_fig3 fig3 fig3
study_fig8 study_fig8 fig8 fig8
study_fig9 study_fig9 fig9 fig9
study_flight fig10 fig10 flight
study_flight fig11 fig11 flight
bench_allocation bench_allocation allocation perf_allocation
bench_simulation bench_simulation simulation perf_simulation
bench_search bench_search search perf_search
bench_guided bench_guided guided guided
bench_design bench_design design design
study_docks study_docks docks docks
STUDIES
"$python" paper_figures/tables.py "$out/csv" > "$out/tables.md"
if [ "$animate" = 1 ]; then
  modopt=build/cli/modopt form=data/forms/rect-2x5.txt run="$out/csv/flight-rect-2x5.csv"
  if [ "$replot" = 0 ]; then
    echo "== animation (rect-2x5 along lissajous)"
    best=$("$modopt" search --form "$form" --method subgroup --json |
           "$python" -c 'import json, sys; print(json.load(sys.stdin)["best_config"])')
    "$modopt" simulate --form "$form" --config "$best" --trajectory lissajous --out "$run" --overwrite > /dev/null
  fi
  # The CSV's stamp names the configuration that flew (docs/simulate_output.md), so --replot reads it there.
  config=$(sed -n '/^# config: /{s///p;q}' "$run")
  [ -n "$config" ] || { echo "figures.sh: $run has no '# config:' line (written before its stamp): run without --replot" >&2; exit 1; }
  case "$mode" in full) frames=150 ;; quick) frames=60 ;; *) frames=10 ;; esac
  "$python" paper_figures/animate.py "$run" "$out/flight-rect-2x5.gif" --form "$form" --modopt "$modopt" --frames "$frames" \
    --config "$config"
fi
echo "figures in $out/, CSV in $out/csv/, README tables in $out/tables.md"
