#!/usr/bin/env bash
# A distributed search killed mid-run keeps every row it wrote, and --resume on another number
# of ranks completes it to the rows and result of one uninterrupted process:
#   1. mpiexec -n 3, rank 1 killed (SIGKILL) once 300 rows are written; resumed on 2 ranks;
#   2. one process killed (SIGKILL) once 300 rows are written; resumed on 3 ranks.
# usage: kill_and_resume.sh MODOPT MPIEXEC DATA_DIR WORKDIR
source "$(dirname "$0")/../support/common.sh"
modopt=$1 mpiexec=$2 data=$3 work=$4
mkdir -p "$work" && cd "$work" && rm -f ./*.csv ./*.json
search=(search --form "$data/forms/random/poly-11-s9.txt" --method exhaustive --trajectory lissajous:10 --threads 1 --quiet --json)

"$modopt" "${search[@]}" --out one.csv > one.json

data_rows() { [ -f "$1" ] && echo $(($(wc -l < "$1") - header_lines)) || echo 0; }
wait_for_rows() {
  for _ in $(seq 600); do [ "$(data_rows "$1")" -ge "$2" ] && return; sleep 0.05; done
  echo "FAIL: $1 did not reach $2 rows in 30 s"; exit 1
}

# 1. Kill rank 1 of 3 once the file holds 300 rows.
"$mpiexec" --oversubscribe -n 3 "$modopt" "${search[@]}" --out ranks.csv > /dev/null 2> ranks.err &
job=$!
wait_for_rows ranks.csv 300
killed=
for p in $(ps -o pid= --ppid "$job"); do  # the ranks are mpiexec's children
  if tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx OMPI_COMM_WORLD_RANK=1; then kill -KILL "$p"; killed=$p; fi
done
[ -n "$killed" ] || { echo "FAIL: rank 1 not found (the search ended before 300 rows?)"; exit 1; }
if wait "$job"; then echo "FAIL: the job survived the death of rank 1"; exit 1; fi
grep -q "exited on signal 9" ranks.err || { echo "FAIL: mpiexec did not say a rank died"; cat ranks.err; exit 1; }
grep -q -- "--resume" ranks.err || { echo "FAIL: rank 0 did not say how to continue"; cat ranks.err; exit 1; }
kept=$(data_rows ranks.csv)
[ "$kept" -lt 2048 ] || { echo "FAIL: the search completed before the kill"; exit 1; }
# Complete lines only (wc -l counts them): a row cut short by the kill would be dropped on resume.
diff <(head -n $((kept + header_lines)) ranks.csv | rows_of /dev/stdin) \
     <(head -n $((kept + header_lines)) one.csv | rows_of /dev/stdin) > /dev/null \
  || { echo "FAIL: the rows written before the kill are not the uninterrupted search's"; exit 1; }
echo "ok: rank 1 killed after $kept rows; mpiexec ended the job"
"$mpiexec" --oversubscribe -n 2 "$modopt" "${search[@]}" --out ranks.csv --resume > ranks.json
same_search "killed on 3 ranks, resumed on 2" one.csv one.json ranks.csv ranks.json

# 2. One process killed; resumed on 3 ranks.
"$modopt" "${search[@]}" --out alone.csv > /dev/null &
job=$!
wait_for_rows alone.csv 300
{ kill -KILL "$job" && wait "$job"; } 2> /dev/null || true
kept=$(data_rows alone.csv)
[ "$kept" -lt 2048 ] || { echo "FAIL: the single process completed before the kill"; exit 1; }
"$mpiexec" --oversubscribe -n 3 "$modopt" "${search[@]}" --out alone.csv --resume > alone.json
same_search "one process killed after $kept rows, resumed on 3 ranks" one.csv one.json alone.csv alone.json
