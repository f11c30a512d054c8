#!/bin/bash
# The README's five-minute tour runs verbatim: its sh block, from a fresh directory whose build/
# is the build tree (as at the repository root after the build).
# usage: readme_tour.sh README BUILD_DIR WORKDIR
set -eu
readme=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
ln -s "$build" build
awk '/^## A five-minute tour/ {tour = 1} tour && /^```sh$/ {inside = 1; next} inside && /^```$/ {exit} inside' \
  "$readme" > tour.sh
[ -s tour.sh ] || { echo "FAIL: no sh block under '## A five-minute tour' in $readme"; exit 1; }
bash -eu tour.sh
for f in my-structure.svg run.csv flight.png; do [ -s "$f" ] || { echo "FAIL: the tour wrote no $f"; exit 1; }; done
echo "README tour: ok"
