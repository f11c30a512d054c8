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
for method in subgroup subgroup-rank exhaustive-rank exhaustive-bound exhaustive; do
  $modopt search --form "$form" --trajectory lissajous --method "$method" --quiet \
    --out "results/rect-2x5-lissajous-$method.csv" --overwrite
  echo
done
echo "one row per configuration considered: results/rect-2x5-lissajous-*.csv"
