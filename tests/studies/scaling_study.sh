#!/usr/bin/env bash
# bench_scaling in tiny mode (modopt alone and under mpiexec): the documented columns of its
# three CSVs, and rows equal on every layout.
#   scaling_study.sh STUDY_EXE OUT_DIR
set -euo pipefail
exe=$1 out=$2
mkdir -p "$out"
"$exe" --mode tiny --quiet --out "$out/scaling.csv" --overwrite
header() { sed -n '/^#/!{p;q}' "$1"; }
expect() {
  [ "$(header "$1")" = "$2" ] || { echo "$1: columns differ:"; echo "  got      $(header "$1")"; echo "  expected $2"; exit 1; }
}
expect "$out/scaling.csv" "run,instance,n,task,method,ranks,threads,workers,repeat,configurations,wall_s,configurations_per_s,efficiency,search_wall_s,search_efficiency,peak_rss_mb,best_config,best_effort_n_s,rows_match_first"
expect "$out/scaling_partition.csv" "run,instance,workers,partition,max_over_mean"
expect "$out/scaling_projection.csv" "n,cores,configurations,seconds_each,efficiency,wall_s,bound_by,rank0_rows_per_s,rank0_seconds_per_row,rank0_busy,results_file_gb"
if grep -q ',no$' "$out/scaling.csv"; then echo "rows differ between layouts:"; cat "$out/scaling.csv"; exit 1; fi
echo "scaling: $(grep -c ',yes$' "$out/scaling.csv") layouts with equal rows, projection written"
