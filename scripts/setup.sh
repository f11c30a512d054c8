#!/usr/bin/env bash
# Installs the Debian 12 packages modopt needs. Idempotent and non-interactive; run as root (or
# with sudo available). Packages already present are left alone; apt-get update runs first.
#   scripts/setup.sh            everything the test command needs (scripts/test.sh: tests,
#                               studies, fuzzers, MPI, notebooks, figures)
#   scripts/setup.sh --minimal  only building and running the library, the command line and the
#                               Python package: cmake -DMODOPT_BUILD_TESTS=OFF -DMODOPT_BUILD_BENCHMARKS=OFF,
#                               or pip install . into a venv
#   --list                      print the chosen packages, one a line, and install nothing
set -euo pipefail

minimal=(
  build-essential cmake pkg-config
  coinor-libipopt-dev libsundials-dev libeigen3-dev libsuitesparse-dev
  libcli11-dev nlohmann-json3-dev
  python3-dev python3-numpy python3-pybind11 python3-matplotlib  # import modopt (Python.h: pybind11-dev does not pull it); modopt.plot
  python3-venv python3-pip python3-setuptools  # pip install . (pyproject.toml, setup.py)
)
full=(
  "${minimal[@]}"
  libboost-test-dev  # the unit tests
  universal-ctags clang-format  # the header placement and format checks (tests/source/)
  zlib1g-dev  # the gzipped ground truth that the studies and the tests read (ground_truth/)
  python3-pil python3-pytest  # the flight GIF; the Python tests
  clang libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer, ASan and UBSan
  libopenmpi-dev openmpi-bin  # distributed search (mpiexec modopt search)
  jupyter-nbconvert python3-ipykernel python3-nbclient  # examples/notebooks, executed by the tests
  ccache  # scripts/test.sh: python_pip_install rebuilds the libraries, and hits the Release build's objects
)

packages=("${full[@]}") list_only=0
for arg in "$@"; do
  case "$arg" in
    --minimal) packages=("${minimal[@]}") ;;
    --list) list_only=1 ;;
    *) echo "setup: unknown option '$arg' (options: --minimal, --list)" >&2; exit 2 ;;
  esac
done
if [ $list_only -eq 1 ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
