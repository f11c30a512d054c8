# Shared by the ground-truth and MPI tests: rows of a results file without wall_time_s (the last
# column, the only one that may differ between runs) and the JSON summary without its timing and
# worker counts.
set -euo pipefail

header_lines=8  # a results file's magic line, six stamp lines and the column header

rows_of() { sed 's/,[^,]*$//' "$1"; }
summary_of() { grep -v -e '"wall_time_s"' -e '"threads"' -e '"workers"' "$1"; }

# same_search NAME A.csv A.json B.csv B.json: identical rows and result, or a diff and failure.
same_search() {
  if ! diff <(rows_of "$2") <(rows_of "$4") > /dev/null; then
    echo "FAIL $1: rows differ"; diff <(rows_of "$2") <(rows_of "$4") | head -5; exit 1
  fi
  if ! diff <(summary_of "$3") <(summary_of "$5"); then echo "FAIL $1: results differ"; exit 1; fi
  echo "ok $1: $(($(wc -l < "$2") - header_lines)) rows and the result identical"
}
