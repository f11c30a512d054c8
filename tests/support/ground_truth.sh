#!/usr/bin/env bash
# Exhaustive search reproduces a results file of data/ground_truth/, written by one process of
# the engine before it streamed: the same stamp and rows (wall_time_s aside), efforts to 1e-12
# relative (rows_within.py: the allocation's fast path agrees with the exact solver to rounding,
# not bit for bit), the other columns exactly. RANKS = 1: one
# process on 2 threads (MPIEXEC unused); more: mpiexec with one thread per rank.
# usage: ground_truth.sh MODOPT MPIEXEC RANKS STORED.csv.gz WORKDIR SEARCH_ARGS...
source "$(dirname "$0")/common.sh"
modopt=$1 mpiexec=$2 ranks=$3 stored=$4 work=$5
shift 5
mkdir -p "$work" && cd "$work"
out=$(basename "$stored" .gz)
if [ "$ranks" -eq 1 ]; then run=("$modopt" search --threads 2); else run=("$mpiexec" --oversubscribe -n "$ranks" "$modopt" search --threads 1); fi
"${run[@]}" "$@" --method exhaustive --quiet --overwrite --out "$out" > /dev/null
python3 "$(dirname "$0")/rows_within.py" "$stored" "$out"
echo "ok: $ranks rank(s) reproduce $(($(wc -l < "$out") - 8)) stored rows of $stored"
