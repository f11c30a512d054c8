#!/usr/bin/env bash
# The figure scripts on data they cannot draw end with one line on stderr and exit 1 (a bad
# argument: argparse's usage and exit 2), never a traceback (paper_figures/plotting.py).
#   figure_errors.sh PYTHON FIGURES_DIR TINY_CSV_DIR OUT_DIR
set -euo pipefail
python=$1 figures=$2 tiny=$3 out=$4
rm -rf "$out" && mkdir -p "$out/empty" "$out/one"
checked=0
# expect CODE WHAT SCRIPT ARGS...: the exit code, and one line naming WHAT on stderr.
expect() {
  local code=$1 what=$2 script=$3 s=0
  shift 3
  "$python" "$figures/$script" "$@" > /dev/null 2> "$out/stderr" || s=$?
  if [ "$s" != "$code" ] || grep -q Traceback "$out/stderr" || ! grep -q -- "$what" "$out/stderr"; then
    echo "FAIL: $script $*: exit $s (expected $code, a line with '$what'):"; cat "$out/stderr"; exit 1
  fi
  [ "$code" = 2 ] || [ "$(wc -l < "$out/stderr")" = 1 ] || { echo "FAIL: $script $*: not one line:"; cat "$out/stderr"; exit 1; }
  checked=$((checked + 1))
}
expect 1 "no-such.csv: No such file" fig3.py "$out/no-such.csv" "$out/x"
head -n -1 "$tiny/fig3.csv" > "$out/short.csv"
tail -1 "$tiny/fig3.csv" | cut -d, -f1-3 >> "$out/short.csv"
expect 1 "cells for 15 columns" fig3.py "$out/short.csv" "$out/x"
expect 1 "no-such-folder: no such output folder" fig3.py "$tiny/fig3.csv" "$out/no-such-folder/x"
expect 2 "not a positive integer" fig3.py "$tiny/fig3.csv" "$out/x" --dpi -5
sed -n '/^#/p' "$tiny/fig3.csv" > "$out/header-only.csv"
sed -n '/^#/!{p;q}' "$tiny/fig3.csv" >> "$out/header-only.csv"
expect 1 "no data row" fig3.py "$out/header-only.csv" "$out/x"
cp "$tiny/guided.csv" "$out/guided.csv"
expect 1 "guided_surrogate.csv: No such file" guided.py "$out/guided.csv" "$out/x"
sed -n '/^#/p' "$tiny/guided.csv" > "$out/guided-one.csv"
grep -v '^#' "$tiny/guided.csv" | head -2 >> "$out/guided-one.csv"
expect 1 "no subgroup row" guided_table.py "$out/guided-one.csv"
expect 1 "fig3.csv: No such file" tables.py "$out/empty"
for f in "$tiny"/*.csv; do
  sed -n '/^#/p' "$f" > "$out/one/$(basename "$f")"
  grep -v '^#' "$f" | head -2 >> "$out/one/$(basename "$f")"
done
expect 1 "error:" tables.py "$out/one"
echo "figure errors: $checked cases, each one line and the right exit code"
