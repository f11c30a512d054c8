#!/usr/bin/env bash
# Fails when a C++ file of the repository differs from clang-format 14 (.clang-format: Google's
# style at 120 columns), listing the files; scripts/check_format.sh --fix rewrites them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z "$format" ]]; then
  echo "check_format: clang-format is not installed (scripts/setup.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [[ "${1:-}" == "--fix" ]]; then
  "$format" -i "${files[@]}"
  exit 0
fi
unformatted=()
for f in "${files[@]}"; do
  "$format" --dry-run --Werror "$f" > /dev/null 2>&1 || unformatted+=("$f")
done
if (( ${#unformatted[@]} )); then
  echo "check_format: ${#unformatted[@]} file(s) differ from clang-format (scripts/check_format.sh --fix):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} C++ files formatted"
