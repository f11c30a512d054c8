#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang under AddressSanitizer + UBSan, and runs each
# for SECONDS (default 15, about 2 minutes for all of them) on a scratch copy of its seed corpus,
# so that runs do not grow the repository. Fails on any crash, sanitizer report, leak, broken
# promise or input slower than 10 s; the input is kept in build-fuzz/findings/.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
usage="usage: scripts/fuzz.sh [SECONDS]   (each target runs SECONDS, a whole number, default 15)"
case "$#:${1:-}" in
  0:) seconds=15 ;;
  1:-h | 1:--help) echo "$usage"; exit 0 ;;
  *) [[ $# == 1 && "$1" =~ ^[1-9][0-9]*$ ]] || { echo "$usage" >&2; exit 2; }; seconds=$1 ;;
esac
cd "$(dirname "$0")/.."
bash scripts/setup.sh

build=build-fuzz
targets=(form_json form_picture form_spec trajectory_json parameter_file wrench_csv bit_string wrench_string results_row)
json_targets=" form_json trajectory_json parameter_file "

cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ > /dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$build/findings"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

failed=()
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t"
  cp fuzz/corpus/"$t"/* "$scratch/$t/"
  dict=()
  [[ "$json_targets" == *" $t "* ]] && dict=(-dict=fuzz/json.dict)
  if "$build/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/findings/$t-" "${dict[@]}" "$scratch/$t" > "$scratch/$t.log" 2>&1; then
    runs=$(grep -o 'number_of_executed_units: [0-9]*' "$scratch/$t.log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz: $t ok ($runs inputs in ${seconds} s)"
  else
    echo "fuzz: $t FAILED:"
    tail -n 40 "$scratch/$t.log"
    failed+=("$t")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]} (inputs in $build/findings/)"
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran ${seconds} s each without a finding"
