#!/bin/bash
# The README's Python example runs verbatim, from a fresh directory holding only data/.
# usage: readme_example.sh PYTHON README DATA_DIR WORKDIR  (PYTHONPATH: the module)
set -eu
python=$1 readme=$2 data=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
ln -s "$data" data
awk '/^```python$/ {inside = 1; next} /^```$/ && inside {exit} inside' "$readme" > example.py
[ -s example.py ] || { echo "FAIL: no python block in $readme"; exit 1; }
"$python" example.py
echo "README python example: ok"
