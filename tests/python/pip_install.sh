#!/usr/bin/env bash
# `pip install .` as a user does it, without a package index: a copy of the sources (no build trees,
# no data), a fresh venv that sees Debian's numpy, install, import modopt from elsewhere, a small
# search, uninstall. The CMake tree lives in the copy's build/ so that ccache hits what the main
# build compiled (same relative paths); CMAKE_BUILD_PARALLEL_LEVEL comes from ctest.
# usage: pip_install.sh PYTHON SOURCE_DIR WORK_DIR
set -euo pipefail
python=$1 source=$2 work=$3
rm -rf "$work/src" "$work/venv" && mkdir -p "$work/src"
tar -C "$source" --exclude=./.git --exclude='./build*' --exclude=./data --exclude=./results \
    --exclude=./figures-out -cf - . | tar -C "$work/src" -xf -
"$python" -m venv --system-site-packages "$work/venv"
command -v ccache > /dev/null && export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
MODOPT_CMAKE_BUILD_DIR="$work/src/build" "$work/venv/bin/pip" install --no-build-isolation --no-index -q "$work/src" \
  > "$work/pip.log" 2>&1 || { tail -40 "$work/pip.log"; exit 1; }

module=$(cd "$work" && env -u LD_LIBRARY_PATH -u PYTHONPATH "$work/venv/bin/python" -c \
  'import modopt._modopt as m; print(m.__file__)')
case "$module" in "$work/venv/"*) ;; *) echo "FAIL: modopt imported from $module, not the venv"; exit 1;; esac
if ldd "$module" | grep -q "not found"; then ldd "$module"; echo "FAIL: unresolved libraries"; exit 1; fi

(cd "$work" && env -u LD_LIBRARY_PATH -u PYTHONPATH "$work/venv/bin/python" - <<'PY'
import itertools
import modopt

# A 2x2 square: the search's best is the least effort of all 16 configurations flown one by one.
s = modopt.Structure(modopt.load_form("rect:2x2"))
best = modopt.search(s, method="exhaustive", rows=False)
flown = {"".join(b): modopt.simulate(s, "".join(b))["effort_n_s"] for b in itertools.product("01", repeat=4)}
completed = {k: e for k, e in flown.items() if e is not None}
assert best["best_config"] == min(completed, key=completed.get), (best, completed)
assert best["best_effort"] == completed[best["best_config"]]
assert "<svg" in modopt.draw(s, best["best_config"])
print("pip venv search:", best["best_config"], best["best_effort"])
PY
)
"$work/venv/bin/pip" uninstall -y -q modopt
if (cd "$work" && env -u PYTHONPATH "$work/venv/bin/python" -c 'import modopt' 2> /dev/null); then
  echo "FAIL: modopt still importable after pip uninstall"; exit 1
fi
echo "pip install: ok"
