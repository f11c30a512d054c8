#!/usr/bin/env bash
# Exhaustive search on RANKS MPI ranks reproduces a results file of data/ground_truth/, written
# by one process of an earlier modopt: the same stamp and rows (wall_time_s aside).
# usage: ground_truth.sh MODOPT MPIEXEC RANKS STORED.csv.gz WORKDIR SEARCH_ARGS...
source "$(dirname "$0")/common.sh"
modopt=$1 mpiexec=$2 ranks=$3 stored=$4 work=$5
shift 5
mkdir -p "$work" && cd "$work"
out=$(basename "$stored" .gz)
"$mpiexec" --oversubscribe -n "$ranks" "$modopt" search "$@" --method exhaustive --threads 1 --quiet --overwrite \
  --out "$out" > /dev/null
if ! diff <(zcat "$stored" | rows_of /dev/stdin) <(rows_of "$out") > /dev/null; then
  echo "FAIL: $out differs from $stored"; diff <(zcat "$stored" | rows_of /dev/stdin) <(rows_of "$out") | head -5; exit 1
fi
echo "ok: $ranks ranks reproduce $(($(wc -l < "$out") - 8)) stored rows of $stored"
