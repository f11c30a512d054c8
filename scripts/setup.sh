#!/usr/bin/env bash
# Installs every Debian 12 package modopt needs. Idempotent and non-interactive; run as root
# (or with sudo available). Packages already present are left alone.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  coinor-libipopt-dev libsundials-dev libeigen3-dev libsuitesparse-dev
  libcli11-dev nlohmann-json3-dev libboost-test-dev
  python3-numpy python3-matplotlib python3-pil zlib1g-dev python3-pybind11 python3-pytest
  clang libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer, ASan and UBSan
  libopenmpi-dev openmpi-bin  # distributed search (mpiexec modopt search)
)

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
