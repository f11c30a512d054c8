#!/usr/bin/env bash
# Exhaustive search gives the same rows on every SIMD level of the split scheme's node sweeps
# that this CPU runs (MODOPT_SIMD), one configuration at a time and batched (MODOPT_BATCH=on,
# configurations in lockstep), as one at a time with the scalar sweeps: outcome, reason, steps
# and effort exactly (rows_within.py with a relative tolerance of 0). Levels the CPU lacks are
# skipped.
# usage: simd_levels.sh MODOPT WORKDIR SEARCH_ARGS...
set -euo pipefail
modopt=$1 work=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" && cd "$work"
MODOPT_SIMD=scalar MODOPT_BATCH=off "$modopt" search "$@" --method exhaustive --threads 2 --quiet --overwrite \
  --out scalar.csv > /dev/null
compared=0
for level in scalar portable avx2 avx512; do
  for batch in off on; do
    [ "$level/$batch" = scalar/off ] && continue
    out="$level-batch-$batch"
    if ! MODOPT_SIMD=$level MODOPT_BATCH=$batch "$modopt" search "$@" --method exhaustive --threads 2 --quiet \
        --overwrite --out "$out.csv" > /dev/null 2> "$out.err"; then
      if grep -q "this CPU does not run it" "$out.err"; then echo "skipped $level: not on this CPU"; break; fi
      cat "$out.err"; exit 1
    fi
    echo -n "$level, batch $batch: " && python3 "$here/../support/rows_within.py" scalar.csv "$out.csv" 0
    compared=$((compared + 1))
  done
done
[ "$compared" -gt 2 ] || { echo "FAIL: no SIMD level compared"; exit 1; }
