#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds modopt and runs the default job (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMODOPT_BUILD_TESTS=OFF > /dev/null
cmake --build build -j "$(nproc)" --target modopt
mkdir -p results
for form in data/forms/corner-3.json data/forms/rect-2x5.txt; do
  ./build/cli/modopt subgroups --form "$form"
done
./build/cli/modopt rank --form data/forms/corner-3.json --all
