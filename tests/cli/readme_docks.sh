#!/usr/bin/env bash
# The README's picture of docks coloured by load (docs/figures/docks-rect-2x5.png): its command
# rings the dock that `modopt loads` names the worst, and with magnets of 0.2 N every dock's
# utilisation is 5 times that at the default 1 N (the box allocation does not see the magnets).
# usage: readme_docks.sh MODOPT README DATA WORKDIR
set -euo pipefail
modopt=$1 readme=$2 data=$3 work=$4
mkdir -p "$work" && cd "$work"
grep -q 'docs/figures/docks-rect-2x5.png' "$readme" || { echo "FAIL: the README shows no docs/figures/docks-rect-2x5.png"; exit 1; }
[ -s "$data/../docs/figures/docks-rect-2x5.png" ] || { echo "FAIL: docs/figures/docks-rect-2x5.png is missing"; exit 1; }
args=(--form "$data/forms/rect-2x5.txt" --config 0100000110)
"$modopt" draw "${args[@]}" --loads lissajous --params <(echo '{"dock": {"magnet_pull_n": 0.2}}') --out docks.svg --overwrite
"$modopt" loads "${args[@]}" --trajectory lissajous --json > loads.json
python3 - <<'PY'
import json, re
loads = json.load(open("loads.json"))
svg = open("docks.svg").read()
drawn = {int(d): float(u) for d, u in re.findall(r'class="dock[^"]*" data-dock="(\d+)" data-utilisation="([^"]+)"', svg)}
worst = [int(d) for d in re.findall(r'class="dock worst" data-dock="(\d+)"', svg)]
assert worst == [loads["worst_dock"]], (worst, loads["worst_dock"])
for e, dock in enumerate(loads["docks"]):
    assert abs(drawn[e] - dock["peak_utilisation"] / 0.2) <= 1e-5 * drawn[e], (e, drawn[e], dock["peak_utilisation"])
print(f"README docks: worst dock {worst[0]} at {drawn[worst[0]]}, {len(drawn)} docks at 5x their 1 N utilisation")
PY
