#!/usr/bin/env bash
# Ranks evaluate exhaustive search's lockstep batches as the engine's own threads do, with the
# same rows: for each METHOD, one process one configuration at a time (MODOPT_BATCH=off), one
# process batched (the default), and each LAYOUT (a rank count, batched; `off`: 3 ranks one at a
# time), every row and the result identical (wall_time_s aside). The rows of one evaluate_batch
# share its wall time (evaluate_row.hpp), so rows alone in their wall time were evaluated alone:
# on batched ranks at most a quarter of them (only the last small chunks), one at a time nearly
# all (wall times have 5 digits: neighbours may agree by chance).
# usage: batched_rows.sh MODOPT MPIEXEC WORKDIR "METHOD..." "LAYOUT..." SEARCH_ARGS...
source "$(dirname "$0")/../support/common.sh"
modopt=$1 mpiexec=$2 work=$3 methods=$4 layouts=$5
shift 5
mkdir -p "$work" && cd "$work"

# Rows of a results file whose wall time differs from both neighbours'.
rows_alone() { sed 1,${header_lines}d "$1" | awk -F, '{print $NF}' | uniq -c | awk '$1 == 1' | wc -l; }

for method in $methods; do
  args=(search "$@" --method "$method" --quiet --json --overwrite)
  MODOPT_BATCH=off "$modopt" "${args[@]}" --threads 2 --out "off-$method.csv" > "off-$method.json"
  env -u MODOPT_BATCH "$modopt" "${args[@]}" --threads 2 --out "local-$method.csv" > "local-$method.json"
  same_search "$method batched in one process" "off-$method.csv" "off-$method.json" "local-$method.csv" "local-$method.json"
  rows=$(($(wc -l < "off-$method.csv") - header_lines))
  for ranks in $layouts; do
    if [ "$ranks" = off ]; then
      MODOPT_BATCH=off "$mpiexec" --oversubscribe -n 3 "$modopt" "${args[@]}" --threads 1 --out ranks.csv > ranks.json
    else
      env -u MODOPT_BATCH "$mpiexec" --oversubscribe -n "$ranks" "$modopt" "${args[@]}" --threads 1 --out ranks.csv > ranks.json
    fi
    same_search "$method on ranks ($ranks)" "off-$method.csv" "off-$method.json" ranks.csv ranks.json
    alone=$(rows_alone ranks.csv)
    if [ "$ranks" = off ] && [ $((4 * alone)) -lt $((3 * rows)) ]; then
      echo "FAIL: $alone of $rows rows alone in their wall time one at a time (expected nearly all)"; exit 1
    elif [ "$ranks" != off ] && [ $((4 * alone)) -gt "$rows" ]; then
      echo "FAIL: $method on $ranks ranks: $alone of $rows rows evaluated alone (the ranks do not batch)"; exit 1
    fi
    echo "ok: $alone of $rows rows evaluated alone"
  done
done
