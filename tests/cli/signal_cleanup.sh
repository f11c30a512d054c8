#!/bin/bash
# A signal that ends `modopt simulate --out` (Ctrl-C, kill, a closed terminal) removes the hidden
# temporary file the output was being written to, and the process still ends by that signal.
# Before, the default action skipped every destructor and left `.out.csv.XXXXXX` behind.
# A search with --out ended so says that its rows are kept and how to continue.
# usage: signal_cleanup.sh MODOPT WORKDIR
set -u
set -m  # job control: a background job does not ignore SIGINT as it would in a plain script
modopt=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
for signal in INT TERM HUP; do
  "$modopt" simulate --form rect:4x5 --config 00111001000000011100 --trajectory lissajous:600 \
    --out "out-$signal.csv" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 600); do  # up to 60 s for the temporary file to appear (a loaded machine)
    compgen -G ".out-$signal.csv.*" >/dev/null && break
    sleep 0.1
  done
  if ! compgen -G ".out-$signal.csv.*" >/dev/null; then
    echo "FAIL: no temporary file for out-$signal.csv appeared"; failures=$((failures + 1))
  fi
  kill "-$signal" "$pid"
  wait "$pid"
  code=$?
  expected=$((128 + $(kill -l "$signal")))
  [ "$code" = "$expected" ] || { echo "FAIL: SIG$signal: exit $code, expected $expected"; failures=$((failures + 1)); }
  left=$(ls -A)
  [ -z "$left" ] || { echo "FAIL: SIG$signal left: $left"; failures=$((failures + 1)); rm -f -- .out-* out-*; }
done
# Ctrl-C in a search with --out says that the rows written are kept and --resume continues them.
"$modopt" search --form rect:4x4 --trajectory lissajous --method exhaustive --quiet --out search.csv \
  >/dev/null 2>search.err &
pid=$!
for _ in $(seq 600); do  # up to 60 s for the first row
  [ "$(grep -vc '^#' search.csv 2>/dev/null)" -ge 2 ] && break
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" = 130 ] || { echo "FAIL: search: exit $code, expected 130"; failures=$((failures + 1)); }
grep -q "interrupted; what 'search.csv' holds is kept: the same command with --resume continues it" search.err ||
  { echo "FAIL: search said: $(cat search.err)"; failures=$((failures + 1)); }
rm -f search.csv search.err
[ "$failures" = 0 ] && echo "signal cleanup ok"
exit "$failures"
