#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds modopt and runs the default job: SubGroup and exact
# searches for the paper's 2x5 rectangle along `lissajous`, a comparison table, CSV in results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j "$(nproc)" --target modopt
mkdir -p results
modopt=./build/cli/modopt
form=data/forms/rect-2x5.txt
$modopt subgroups --form "$form"
echo
printf '%-18s%-14s%-12s%12s%10s%10s%9s%9s%11s%10s\n' method form best effort_Ns count simulated singular bound steps wall_s
for method in subgroup subgroup-rank exhaustive-rank exhaustive-bound exhaustive; do
  $modopt search --form "$form" --trajectory lissajous --method "$method" --quiet \
    --out "results/rect-2x5-lissajous-$method.csv" --overwrite
done
echo
echo "one row per configuration considered: results/rect-2x5-lissajous-*.csv"
