#!/usr/bin/env bash
# Each script's --help prints its usage and exits 0, and an unknown argument exits 2, both before
# any work: each runs alone in a scratch copy with no setup.sh or data/ beside it, so a script that
# went on would fail or leave files there.
#   script_usage.sh PYTHON SOURCE_DIR SCRATCH_DIR
set -euo pipefail
python=$1 source=$2 scratch=$3
checked=0
for script in test.sh fuzz.sh random_polyominoes.py figures.sh; do
  rm -rf "$scratch" && mkdir -p "$scratch/scripts"
  cp "$source/scripts/$script" "$scratch/scripts/"
  run=(bash) && [[ "$script" == *.py ]] && run=("$python")
  help=$("${run[@]}" "$scratch/scripts/$script" --help) || { echo "$script --help: exit $?"; exit 1; }
  [[ "$help" == usage:* ]] || { echo "$script --help printed no usage: $help"; exit 1; }
  status=0 && "${run[@]}" "$scratch/scripts/$script" --no-such-option 2> /dev/null || status=$?
  [[ $status == 2 ]] || { echo "$script --no-such-option: exit $status, not 2"; exit 1; }
  if [[ "$script" == figures.sh ]]; then  # an option that needs a value, given none
    status=0 && message=$(bash "$scratch/scripts/$script" --out 2>&1) || status=$?
    [[ $status == 2 && "$message" == *"--out needs a folder"*usage:* ]] ||
      { echo "figures.sh --out without a value: exit $status: $message"; exit 1; }
  fi
  left=$(ls -A "$scratch")
  [[ "$left" == scripts ]] || { echo "$script left files in its folder: $left"; exit 1; }
  checked=$((checked + 1))
done
echo "script usage: $checked scripts"
