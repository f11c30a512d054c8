#!/usr/bin/env bash
# One study in tiny mode, then its figure script on that CSV:
#   tiny_study.sh PYTHON STUDY_EXE SUITE OUT_DIR NAME FIGURE_SCRIPT EXPECTED_HEADER
# Fails unless the study exits 0, its CSV has exactly the documented columns and at least one
# row, and the figure script writes a non-empty PNG and PDF. SUITE given as default=FILE is the
# study's default suite: the study runs without --suite, and its CSV must name FILE.
set -euo pipefail
python=$1 exe=$2 suite=$3 out=$4 name=$5 script=$6 expected=$7
mkdir -p "$out"
csv="$out/$name.csv"
rm -f "$csv" "$out/$name.png" "$out/$name.pdf"
if [[ "$suite" == default=* ]]; then
  "$exe" --mode tiny --quiet --out "$csv" --overwrite
  grep -qx "# suite: ${suite#default=}" "$csv" || { echo "$csv does not name the default suite ${suite#default=}"; exit 1; }
else
  "$exe" --suite "$suite" --mode tiny --quiet --out "$csv" --overwrite
fi
header=$(sed -n '/^#/!{p;q}' "$csv")
if [ "$header" != "$expected" ]; then
  echo "columns differ from the documented ones:"; echo "  got      $header"; echo "  expected $expected"; exit 1
fi
rows=$(grep -v '^#' "$csv" | tail -n +2 | wc -l)
[ "$rows" -ge 1 ] || { echo "$csv has no data rows"; exit 1; }
grep -q '^# params: {' "$csv" || { echo "$csv lacks the effective-parameters stamp"; exit 1; }
grep -q "^# module: mass_kg=" "$csv" && grep -q "^# simulation: rate_hz=" "$csv" || { echo "$csv lacks the module and simulation stamp"; exit 1; }
"$python" "$script" "$csv" "$out/$name"
for ext in png pdf; do
  [ -s "$out/$name.$ext" ] || { echo "$out/$name.$ext is missing or empty"; exit 1; }
done
echo "$name: $rows rows, figure written"
