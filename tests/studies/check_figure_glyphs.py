"""Fig. 3 draws each module's arrow as `modopt draw` does: for every configuration of the tiny
study's CSV, the arrow of module i is horizontal exactly where `modopt draw --config` marks module i
"along-x". And the legibility rule of paper_figures/plotting.py catches small text.

usage: check_figure_glyphs.py MODOPT FIG3_CSV FORM   (paper_figures/ on PYTHONPATH)"""
import re
import subprocess
import sys

import fig3
import plotting
from matplotlib.patches import FancyArrowPatch


def main():
    modopt, csv, form = sys.argv[1:4]
    table = plotting.Table(csv)
    fig = fig3.draw(table)
    rows = table.where(instance=table.rows[0]["instance"])
    for ax, row in zip(fig.axes, rows):
        arrows = [p for p in ax.patches if isinstance(p, FancyArrowPatch)]
        svg = subprocess.run([modopt, "draw", "--form", form, "--config", row["config"]], capture_output=True,
                             text=True, check=True).stdout
        expected = dict((int(i), d) for d, i in re.findall(r'force-plane (along-[xy])" data-index="(\d+)"', svg))
        assert len(arrows) == len(expected) == len(row["config"]), (len(arrows), expected)
        for i, arrow in enumerate(arrows):
            (x0, y0), (x1, y1) = arrow._posA_posB
            drawn = "along-x" if abs(x1 - x0) > abs(y1 - y0) else "along-y"
            assert drawn == expected[i], f"k = {row['config']}, module {i}: fig3 {drawn}, modopt draw {expected[i]}"
    fig.axes[0].set_title("tiny", fontsize=5)
    assert any("'tiny' at 5.0 pt" in t for t in plotting.illegible(fig)), plotting.illegible(fig)
    print(f"fig3 glyphs: {len(rows)} configurations as modopt draw draws them")


if __name__ == "__main__":
    main()
