#!/usr/bin/env bash
# A rank that cannot set up the search, sets up a different one (an MPMD launch with other
# arguments) or never joins ends the job before anything is evaluated, with a message naming why.
# usage: setup_errors.sh MODOPT MPIEXEC DATA_DIR WORKDIR
set -euo pipefail
modopt=$1 mpiexec=$2 data=$3 work=$4
mkdir -p "$work" && cd "$work" && rm -f never.csv
search=(search --form rect:2x3 --method exhaustive --threads 1 --quiet --out never.csv --wrenches)
wrenches=$data/wrenches/lateral-and-yaw.csv

expect() {  # expect WHAT EXIT_CODE MESSAGE -- mpiexec arguments
  local what=$1 code=$2 message=$3 got=0
  shift 4
  "$mpiexec" --oversubscribe "$@" > out.txt 2>&1 || got=$?
  if [ "$got" -ne "$code" ] || ! grep -qF "$message" out.txt; then
    echo "FAIL $what: exit $got (expected $code), output:"; cat out.txt; exit 1
  fi
  [ ! -e never.csv ] || { echo "FAIL $what: the results file was written"; exit 1; }
  echo "ok $what: $(grep -F "$message" out.txt | head -1)"
}
expect "a rank with a missing wrench file" 2 "rank 1 could not set up the search: cannot read wrench file" -- \
  -n 1 "$modopt" "${search[@]}" "$wrenches" : -n 1 "$modopt" "${search[@]}" "$work/missing.csv"
expect "a rank with another rank tolerance" 2 "rank 2 set up a different search: its method differs" -- \
  -n 2 "$modopt" "${search[@]}" "$wrenches" : -n 1 "$modopt" "${search[@]}" "$wrenches" --rank-tol 1e-8
expect "an --out given to rank 1 only" 2 \
  "rank 1 set up a different search: its results file (--out, written by rank 0 alone) differs (rank 0: results file (--out, written by rank 0 alone): none; there: results file (--out, written by rank 0 alone): never.csv)" -- \
  -n 1 "$modopt" search --form rect:2x3 --method exhaustive --threads 1 --quiet --wrenches "$wrenches" : \
  -n 1 "$modopt" "${search[@]}" "$wrenches"
expect "rank 0 with a bad form" 2 "sizes must be at least 1" -- \
  -n 1 "$modopt" search --form rect:0x3 --wrenches "$wrenches" --out never.csv : -n 1 "$modopt" "${search[@]}" "$wrenches"
# A rank that never joins (it runs another command) ends the job after MODOPT_MPI_JOIN_SECONDS,
# unless mpiexec sees first that the other command exited without MPI_Init and ends the job
# itself (exit 1): a race between the two (about one run in three on a loaded machine). Either
# way the job ends instead of hanging, which is what is tested; a hang fails at ctest's timeout.
export MODOPT_MPI_JOIN_SECONDS=3
expect_job_ended() {  # expect_job_ended WHAT -- mpiexec arguments
  local what=$1 got=0
  shift 2
  "$mpiexec" --oversubscribe "$@" > out.txt 2>&1 || got=$?
  if { [ "$got" -eq 2 ] && grep -qF "not every rank of the MPI job joined the search within 3 s" out.txt; } ||
     { [ "$got" -eq 1 ] && grep -qF "exiting improperly" out.txt; }; then
    [ ! -e never.csv ] || { echo "FAIL $what: the results file was written"; exit 1; }
    echo "ok $what: the job ended (exit $got)"
  else
    echo "FAIL $what: exit $got, output:"; cat out.txt; exit 1
  fi
}
expect_job_ended "a rank that runs another command" -- \
  -n 1 "$modopt" "${search[@]}" "$wrenches" : -n 1 "$modopt" form --form rect:2x3
expect_job_ended "rank 0 that runs another command" -- \
  -n 1 "$modopt" form --form rect:2x3 : -n 1 "$modopt" "${search[@]}" "$wrenches"
