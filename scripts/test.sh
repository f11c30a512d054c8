#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds modopt and runs the whole test suite.
#   scripts/test.sh             Release build in build/
#   scripts/test.sh --sanitize  AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
usage="usage: scripts/test.sh [--sanitize]"
sanitize=0
case "$#:${1:-}" in
  0:) ;;
  1:--sanitize) sanitize=1 ;;
  1:-h | 1:--help) echo "$usage"; exit 0 ;;
  *) echo "$usage" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)  # before OMP_NUM_THREADS=1 below, which GNU nproc obeys

build_dir=build
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ "$sanitize" = 1 ]; then
  build_dir=build-sanitize
  # Line tables (-g1) are all the sanitizers' stack traces need; full -g made the build a fifth slower.
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DMODOPT_SANITIZE=ON
         -DMODOPT_BUILD_BENCHMARKS=OFF)
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
fi
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
# ccache with paths relative to the checkout: ctest's python_pip_install builds the libraries again
# in a copy under build/, and then finds the objects this build compiled. The cache lives in build/
# unless CCACHE_DIR says otherwise, so that a machine without a writable home still builds.
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1 CCACHE_DIR=${CCACHE_DIR:-$PWD/build/ccache}
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build_dir" "${flags[@]}"
cmake --build "$build_dir" -j "$jobs"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
