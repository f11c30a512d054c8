#!/usr/bin/env bash
# paper_figures/animate.py on a tiny flight, from the CSV that `modopt simulate --out` writes and
# from the same CSV in the newer layout (attitude quaternion qw,qx,qy,qz after z_m, effort_ns
# renamed effort_n_s); each GIF must be written and non-empty:
#   tiny_animation.sh PYTHON MODOPT ANIMATE_PY OUT_DIR
set -euo pipefail
python=$1 modopt=$2 script=$3 out=$4
mkdir -p "$out"
rm -f "$out/run.csv" "$out/run-quaternion.csv" "$out/run.gif" "$out/run-quaternion.gif"
"$modopt" simulate --form rect:2x2 --config 0110 --trajectory yaw:0.3 --out "$out/run.csv" > /dev/null
# The newer layout, with a made-up yaw of 4t rad so that the outline has an attitude to follow.
awk -F, -v OFS=, '{
  extra = NR == 1 ? "qw,qx,qy,qz" : cos(2 * $1) ",0,0," sin(2 * $1)
  line = $1; for (i = 2; i <= NF; ++i) { line = line OFS $i; if (i == 7) line = line OFS extra }
  if (NR == 1) sub(/effort_ns$/, "effort_n_s", line)
  print line
}' "$out/run.csv" > "$out/run-quaternion.csv"
for run in run run-quaternion; do
  "$python" "$script" "$out/$run.csv" "$out/$run.gif" --form rect:2x2 --config 0110 --modopt "$modopt" --frames 4
  [ -s "$out/$run.gif" ] || { echo "$out/$run.gif is missing or empty"; exit 1; }
  [ "$(head -c 4 "$out/$run.gif")" = GIF8 ] || { echo "$out/$run.gif is not a GIF"; exit 1; }
done
# A configuration that does not fit the form is refused with a message, before any frame.
if message=$("$python" "$script" "$out/run.csv" "$out/bad.gif" --form rect:2x2 --config 011 --modopt "$modopt" 2>&1); then
  echo "a 3-bit --config for 4 modules was accepted"; exit 1
fi
case "$message" in *"--config must have 4 bits"*) ;; *) echo "unexpected message: $message"; exit 1;; esac
echo "animations written"
