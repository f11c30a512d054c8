#!/bin/bash
# Under a memory limit (ulimit -v) modopt exits, and a thread it cannot start is an error that
# names the limit. Before the fix OpenBLAS, the BLAS under Ipopt's MUMPS, started a thread pool
# when it loaded, and every command, --help included, hung at exit in the pool's shutdown.
# OpenBLAS is made the BLAS when it is installed, even if it is not the system's choice.
# usage: memory_limit.sh MODOPT WORKDIR [PYTHON PYTHONPATH]
set -u
modopt=$1 work=$2 python=${3:-} pythonpath=${4:-}
mkdir -p "$work" && cd "$work" || exit 1
unset OPENBLAS_NUM_THREADS
openblas=/usr/lib/x86_64-linux-gnu/openblas-pthread
[ -d "$openblas" ] && export LD_LIBRARY_PATH="$openblas${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
failures=0

# expect CODE PATTERN KIB COMMAND...: COMMAND under ulimit -v KIB exits with CODE within 20 s and
# its output matches PATTERN.
expect() {
  local code=$1 pattern=$2 kib=$3
  shift 3
  local out got
  out=$(bash -c 'ulimit -v "$0"; exec timeout 20 "$@"' "$kib" "$@" 2>&1)
  got=$?
  if [ "$got" != "$code" ] || ! grep -q -e "$pattern" <<<"$out"; then
    echo "FAIL (exit $got, expected $code and /$pattern/): ulimit -v $kib; $*"
    echo "$out" | tail -5
    failures=$((failures + 1))
  fi
}

expect 0 "Subcommands" 200000 "$modopt" --help
rm -f rows.csv
expect 0 '"best_config"' 120000 "$modopt" search --form rect:2x5 --method exhaustive --trajectory hover:0.3 \
  --threads 2 --out rows.csv --json
rows=$(grep -vc '^#' rows.csv 2>/dev/null)
[ "$rows" = 1025 ] || { echo "FAIL: rows.csv has $rows lines besides its stamp, expected 1025"; failures=$((failures + 1)); }
# 64 stacks of 8 MiB do not fit in 200 MB.
expect 3 "cannot start a thread (Resource temporarily unavailable): the process's memory limit (ulimit -v 200000 KiB)" \
  200000 "$modopt" search --form rect:2x5 --method exhaustive --trajectory hover:0.3 --threads 64 --quiet
# design's screening threads too (it aborted: a thread that failed to start left the started ones joinable).
expect 3 "cannot start a thread (Resource temporarily unavailable): the process's memory limit (ulimit -v 200000 KiB)" \
  200000 "$modopt" design --modules 4 --trajectory hover:0.3 --threads 64
if [ -n "$python" ]; then
  expect 0 "^6$" 200000 env PYTHONPATH="$pythonpath" "$python" -c \
    'import modopt; print(modopt.rank(modopt.Structure(modopt.load_form("rect:2x5")), "0100000110")["rank"])'
fi
[ "$failures" = 0 ] && echo "memory limit: all cases pass"
exit $((failures > 0))
