"""fig9.py draws the "SubGroup − optimum" inset against the exhaustive optimum, and against
exhaustive-bound's when that is the optimum the CSV holds (quick mode): the same insets either way.
    check_fig9_inset.py FIG9_CSV   (PYTHONPATH holds paper_figures/)"""
import sys

import fig9
import plotting


def insets(table):
    return sum(inset.get_title() == "SubGroup − optimum [mN s]" for ax in fig9.draw(table).axes for inset in ax.child_axes)


table = plotting.Table(sys.argv[1])
expected = insets(table)
if expected == 0:
    sys.exit("FAIL: no inset against exhaustive, so this check has no case")
for r in table.rows:
    if r["method"] == "exhaustive":
        r["method"] = "exhaustive-bound"
got = insets(table)
if got != expected:
    sys.exit(f"FAIL: {got} insets against exhaustive-bound, {expected} against exhaustive")
print(f"fig9 inset: {got} with exhaustive-bound as the optimum, as with exhaustive")
