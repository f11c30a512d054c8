#!/usr/bin/env bash
# A search gives the same rows batched (MODOPT_BATCH=on: configurations in lockstep, the
# engine handing out batches) as one configuration at a time, exactly (rows_within.py with a
# relative tolerance of 0).
# usage: batched_rows.sh MODOPT WORKDIR SEARCH_ARGS...
set -euo pipefail
modopt=$1 work=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" && cd "$work"
for batch in off on; do
  MODOPT_BATCH=$batch "$modopt" search "$@" --threads 2 --quiet --overwrite --out "batch-$batch.csv" > /dev/null
done
python3 "$here/../support/rows_within.py" batch-off.csv batch-on.csv 0
if MODOPT_BATCH=yes "$modopt" search "$@" --threads 1 --quiet --overwrite --out bad.csv > /dev/null 2> bad.err; then
  echo "FAIL: MODOPT_BATCH=yes was accepted"; exit 1
fi
grep -q "MODOPT_BATCH=yes: expected on or off" bad.err || { cat bad.err; exit 1; }
