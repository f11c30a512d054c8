#!/usr/bin/env bash
# bench_search: every row has the optimum and its gap, whatever the order of the suite's methods
# (exhaustive last here), and missing values are empty.
#   search_gap_order.sh BENCH_SEARCH OUT_DIR
set -euo pipefail
exe=$1 out=$2
mkdir -p "$out"
cat > "$out/order.json" <<'JSON'
{"study": "bench_search", "description": "methods in any order (search_gap_order.sh)",
 "full": {"repeats": 1, "runs": [{"name": "order", "trajectory": "lissajous:2", "forms": ["rect:2x2"],
                                  "methods": ["subgroup", "guided", "exhaustive"], "threads": [1]}]}}
JSON
"$exe" --suite "$out/order.json" --out "$out/order.csv" --overwrite --quiet
rows=$(grep -v '^#' "$out/order.csv" | tail -n +2)
[ "$(echo "$rows" | wc -l)" = 3 ] || { echo "expected 3 rows:"; echo "$rows"; exit 1; }
if echo "$rows" | grep -q nan; then echo "a missing value spelt nan:"; echo "$rows"; exit 1; fi
# optimum_effort_n_s and gap_percent (columns 10 and 11) are set on every row.
echo "$rows" | awk -F, '$10 == "" || $11 == "" { print "no optimum or gap: " $0; bad = 1 } END { exit bad }'
echo "search gap order: $(echo "$rows" | cut -d, -f5 | tr '\n' ' ')with optimum and gap"
