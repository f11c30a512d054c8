#!/usr/bin/env bash
# What every study does with its input and its --out (benchmarks/study/app.hpp): an existing CSV
# is kept unless --overwrite, --out may not be the suite, an unknown suite key is refused naming
# it and the known ones, bad options and bad suites exit 2, and a failed run with --overwrite
# leaves no older companion CSV beside the new one.
#   study_outputs.sh STUDY_FIG3 BENCH_GUIDED OUT_DIR
set -euo pipefail
fig3=$1 guided=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
status() { local s=0; "$@" > "$out/stdout" 2> "$out/stderr" || s=$?; echo "$s"; }

fig3_suite() {  # FULL_PARAMETERS
  echo "{\"study\": \"study_fig3\", \"description\": \"study_outputs.sh\", \"full\": {$1}, \"tiny\": {}}"
}
fig3_suite '"forms": ["corner:3"], "rank_tol": 1e-9, "max_modules": 12' > "$out/fig3.json"
"$fig3" --suite "$out/fig3.json" --mode tiny --out "$out/fig3.csv" --quiet
before=$(md5sum < "$out/fig3.csv")
[ "$(status "$fig3" --suite "$out/fig3.json" --mode tiny --out "$out/fig3.csv" --quiet)" = 2 ] ||
  fail "a second run over an existing --out did not exit 2"
grep -q "fig3.csv: exists (pass --overwrite" "$out/stderr" || fail "no message for an existing --out: $(cat "$out/stderr")"
[ "$(md5sum < "$out/fig3.csv")" = "$before" ] || fail "the refused run changed the existing CSV"
[ "$(status "$fig3" --suite "$out/fig3.json" --mode tiny --out "$out/fig3.csv" --overwrite --quiet)" = 0 ] ||
  fail "--overwrite did not replace the CSV: $(cat "$out/stderr")"

suite_before=$(md5sum < "$out/fig3.json")
[ "$(status "$fig3" --suite "$out/fig3.json" --mode tiny --out "$out/fig3.json" --overwrite --quiet)" = 2 ] ||
  fail "--out equal to --suite did not exit 2"
[ "$(md5sum < "$out/fig3.json")" = "$suite_before" ] || fail "--out equal to --suite wrote over the suite"

fig3_suite '"forms": ["corner:3"], "rank_tol": 1e-9, "max_modules": 12, "integrator": "rk4"' > "$out/unknown.json"
[ "$(status "$fig3" --suite "$out/unknown.json" --mode tiny --out "$out/unknown.csv" --quiet)" = 2 ] ||
  fail "an unknown suite key did not exit 2"
grep -q 'unknown key "integrator" (known: forms, max_modules, rank_tol, parameters)' "$out/stderr" ||
  fail "the message does not name the key and the known ones: $(cat "$out/stderr")"
[ ! -e "$out/unknown.csv" ] || fail "a refused suite left a CSV"

[ "$(status "$fig3" --mode nonsense)" = 2 ] || fail "a bad --mode did not exit 2"
[ "$(status "$fig3" --no-such-option)" = 2 ] || fail "an unknown option did not exit 2"
[ "$(status "$fig3" --help)" = 0 ] || fail "--help did not exit 0"

# bench_guided reading a ground truth that is not there fails after claiming its three CSVs.
cat > "$out/guided.json" <<JSON
{"study": "bench_guided", "description": "fails on a missing ground truth (study_outputs.sh)",
 "full": {"methods": ["subgroup"], "scatter_forms": ["rect:2x2"], "cost_forms": ["rect:2x2"], "threads": 1,
          "ground_truth": "$out/no-ground-truth", "ground_truth_mode": "read",
          "runs": [{"name": "r", "trajectory": "lissajous:1", "forms": ["rect:2x2"]}]}}
JSON
echo stale > "$out/g_cost.csv"
echo stale > "$out/g_surrogate.csv"
[ "$(status "$guided" --suite "$out/guided.json" --out "$out/g.csv" --quiet)" = 2 ] ||
  fail "bench_guided over stale companion CSVs without --overwrite did not exit 2"
grep -q "g_surrogate.csv: exists" "$out/stderr" || fail "no message for a stale companion: $(cat "$out/stderr")"
s=$(status "$guided" --suite "$out/guided.json" --out "$out/g.csv" --overwrite --quiet)
[ "$s" != 0 ] || fail "bench_guided without its ground truth exited 0"
grep -q "no ground truth" "$out/stderr" || fail "bench_guided failed otherwise: $(cat "$out/stderr")"
for f in "$out"/g*.csv; do
  ! grep -qx stale "$f" || fail "$f: the older companion CSV is still there after the failed run"
done
echo "study outputs: existing CSV kept, suite kept, unknown key refused, exit codes 2, no stale companions"
