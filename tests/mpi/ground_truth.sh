#!/usr/bin/env bash
# Exhaustive search reproduces a results file of data/ground_truth/, written by one process of
# the engine before it streamed: the same stamp and rows (wall_time_s aside). RANKS = 1: one
# process on 2 threads (MPIEXEC unused); more: mpiexec with one thread per rank.
# usage: ground_truth.sh MODOPT MPIEXEC RANKS STORED.csv.gz WORKDIR SEARCH_ARGS...
source "$(dirname "$0")/common.sh"
modopt=$1 mpiexec=$2 ranks=$3 stored=$4 work=$5
shift 5
mkdir -p "$work" && cd "$work"
out=$(basename "$stored" .gz)
if [ "$ranks" -eq 1 ]; then run=("$modopt" search --threads 2); else run=("$mpiexec" --oversubscribe -n "$ranks" "$modopt" search --threads 1); fi
"${run[@]}" "$@" --method exhaustive --quiet --overwrite --out "$out" > /dev/null
if ! diff <(zcat "$stored" | rows_of /dev/stdin) <(rows_of "$out") > /dev/null; then
  echo "FAIL: $out differs from $stored"; diff <(zcat "$stored" | rows_of /dev/stdin) <(rows_of "$out") | head -5; exit 1
fi
echo "ok: $ranks rank(s) reproduce $(($(wc -l < "$out") - 8)) stored rows of $stored"
