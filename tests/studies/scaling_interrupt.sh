#!/bin/bash
# SIGINT or SIGTERM to bench_scaling reaches the modopt search it runs: when the study has died of
# the signal, its child is gone too, and the scratch directory of results files is removed.
#   scaling_interrupt.sh BENCH_SCALING OUT_DIR
set -u
set -m  # job control: a background job does not ignore SIGINT as it would in a plain script
exe=$1 out=$2
rm -rf "$out" && mkdir -p "$out" || exit 1
cat > "$out/long.json" <<'JSON'
{"study": "bench_scaling", "description": "a search long enough to interrupt (scaling_interrupt.sh)",
 "full": {"repeats": 1, "partition_workers": [2], "projection": {"n": [20], "cores": [2], "runs": ["long"]},
          "runs": [{"name": "long", "trajectory": "lissajous", "forms": ["rect:2x8"], "method": "exhaustive",
                    "layouts": ["1x1"]}]}}
JSON
failures=0
for signal in INT TERM; do
  csv="$out/sc-$signal.csv"
  "$exe" --suite "$out/long.json" --out "$csv" --quiet 2> "$out/err-$signal" &
  pid=$!
  for _ in $(seq 600); do  # up to 60 s for the search's results file (a loaded machine)
    [ -s "$csv.runs/long-1x1.csv" ] && break
    sleep 0.1
  done
  child=$(pgrep -P "$pid" | head -1)
  [ -n "$child" ] || { echo "FAIL: SIG$signal: no running search to interrupt"; failures=$((failures + 1)); }
  kill "-$signal" "$pid"
  wait "$pid"
  code=$?
  expected=$((128 + $(kill -l "$signal")))
  [ "$code" = "$expected" ] || { echo "FAIL: SIG$signal: exit $code, expected $expected"; failures=$((failures + 1)); }
  if [ -n "$child" ] && kill -0 "$child" 2> /dev/null; then
    echo "FAIL: SIG$signal: the search $child outlived the study"; failures=$((failures + 1)); kill "$child"
  fi
  [ ! -e "$csv.runs" ] || { echo "FAIL: SIG$signal left $csv.runs"; failures=$((failures + 1)); }
done
[ "$failures" = 0 ] || exit 1
echo "scaling interrupt: SIGINT and SIGTERM end the search and remove the scratch directory"
