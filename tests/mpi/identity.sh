#!/usr/bin/env bash
# Every search method on RANKS MPI ranks (oversubscribed) against one process: identical rows
# (wall_time_s aside) and result.
# usage: identity.sh MODOPT MPIEXEC RANKS WORKDIR SEARCH_ARGS...
source "$(dirname "$0")/../support/common.sh"
modopt=$1 mpiexec=$2 ranks=$3 work=$4
shift 4
mkdir -p "$work" && cd "$work"
for method in exhaustive exhaustive-rank exhaustive-bound subgroup subgroup-rank guided guided-rank; do
  args=(search "$@" --method "$method" --threads 1 --quiet --json --overwrite)
  "$modopt" "${args[@]}" --out "one-$method.csv" > "one-$method.json"
  "$mpiexec" --oversubscribe -n "$ranks" "$modopt" "${args[@]}" --out "ranks-$method.csv" > "ranks-$method.json"
  same_search "$method on $ranks ranks" "one-$method.csv" "one-$method.json" "ranks-$method.csv" "ranks-$method.json"
done
