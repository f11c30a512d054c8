#!/usr/bin/env bash
# Exhaustive search gives the same rows on every SIMD level of the split scheme's node sweeps
# that this CPU runs (MODOPT_SIMD) as with the scalar sweeps: outcome, reason, steps and effort
# exactly (rows_within.py with a relative tolerance of 0). Levels the CPU lacks are skipped.
# usage: simd_levels.sh MODOPT WORKDIR SEARCH_ARGS...
set -euo pipefail
modopt=$1 work=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" && cd "$work"
MODOPT_SIMD=scalar "$modopt" search "$@" --method exhaustive --threads 2 --quiet --overwrite --out scalar.csv > /dev/null
compared=0
for level in portable avx2 avx512; do
  if ! MODOPT_SIMD=$level "$modopt" search "$@" --method exhaustive --threads 2 --quiet --overwrite \
      --out "$level.csv" > /dev/null 2> "$level.err"; then
    if grep -q "this CPU does not run it" "$level.err"; then echo "skipped $level: not on this CPU"; continue; fi
    cat "$level.err"; exit 1
  fi
  echo -n "$level: " && python3 "$here/mpi/rows_within.py" scalar.csv "$level.csv" 0
  compared=$((compared + 1))
done
[ "$compared" -gt 0 ] || { echo "FAIL: no SIMD level compared"; exit 1; }
