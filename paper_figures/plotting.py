"""Shared plotting module for the figure scripts: reads the studies' stamped long-format CSV
("# key: value" lines, then a header) and writes each figure as PNG and PDF.

Every script calls main(description, required_columns, draw) and takes the CSV path and an
output prefix as arguments, so one module serves every figure. A script that prints instead
(tables.py, guided_table.py) runs its body through run(). Either way, what the data cannot
give (a missing file or column, a short row, too few rows) ends the script with one line on
stderr and exit 1, by raising FigureError, and a bad argument with argparse's usage and exit 2."""
import argparse
import csv
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Every figure is drawn at its print size, one paper column (85 mm) wide, so that a point is a
# point on paper; save() refuses text smaller than MIN_PT there or outside the figure.
COLUMN_IN = 85 / 25.4
MIN_PT = 7
plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "xtick.labelsize": 7,
                     "ytick.labelsize": 7, "legend.fontsize": 7, "figure.titlesize": 8, "legend.frameon": False})

# Methods, allocators and integrators get colours by their position in the library's own lists,
# which every study CSV stamps ("# methods: ...", "# allocators: ...", "# integrators: ..."),
# so no name is typed here; anything else (the min-norm floor) is grey.
PALETTE = ["#1f77b4", "#17becf", "#9467bd", "#d62728", "#ff7f0e", "#2ca02c", "#8c564b", "#e377c2"]
VOCABULARIES = ("methods", "allocators", "integrators")
_positions = {}


class FigureError(Exception):
    """What the data cannot give; run() prints it as one line."""


class Table:
    """The rows of one study CSV, with its stamp; refuses a missing file and rows whose cell count
    is not the header's (a study stopped mid-row, or another file)."""

    def __init__(self, path):
        self.path = path
        self.stamp = {}
        lines = []
        try:
            with open(path, newline="") as f:
                for line in f:
                    if line.startswith("#"):
                        key, _, value = line[1:].partition(":")
                        self.stamp[key.strip()] = value.strip()
                    else:
                        lines.append(line)
        except OSError as e:
            raise FigureError(f"{path}: {e.strerror} (run its study first, or give its CSV)") from None
        for vocabulary in VOCABULARIES:
            for i, name in enumerate(filter(None, self.stamp.get(vocabulary, "").split(","))):
                _positions[name] = i
        reader = csv.DictReader(lines)
        self.columns = reader.fieldnames or []
        self.rows = []
        for row in reader:
            if None in row or None in row.values():
                cells = sum(v is not None for k, v in row.items() if k is not None) + len(row.get(None) or [])
                raise FigureError(f"{path}: data row {len(self.rows) + 1} has {cells} cells for "
                                  f"{len(self.columns)} columns")
            self.rows.append(row)

    def require(self, columns, min_rows=1):
        missing = [c for c in columns if c not in self.columns]
        if missing:
            raise FigureError(f"{self.path}: missing column(s) {', '.join(missing)} "
                              f"(study {self.stamp.get('study', '?')})")
        if len(self.rows) < min_rows:
            raise FigureError(f"{self.path}: {len(self.rows) or 'no'} data row(s), the figure needs {min_rows}")
        return self

    def params(self):
        """The suite's effective parameters (the "# params:" stamp), {} when absent."""
        try:
            return json.loads(self.stamp.get("params", "{}"))
        except ValueError:
            return {}

    def where(self, **match):
        return [r for r in self.rows if all(r[k] == v for k, v in match.items())]

    def distinct(self, column, rows=None):
        seen = []
        for r in rows if rows is not None else self.rows:
            if r[column] not in seen:
                seen.append(r[column])
        return seen


def number(text):
    """A CSV cell as a float: empty cells are NaN."""
    return float(text) if text not in ("", None) else math.nan


def numbers(rows, column):
    return [number(r[column]) for r in rows]


def short(instance):
    """'../forms/rect-2x5.txt' -> 'rect-2x5'; specs stay as they are."""
    name = instance.rsplit("/", 1)[-1]
    return name.rsplit(".", 1)[0] if "." in name else name


def color(key):
    return PALETTE[_positions[key] % len(PALETTE)] if key in _positions else "#7f7f7f"


def subplots(rows, cols=1, row_height_in=2.0, **kw):
    """A figure one column wide with rows x cols panels (a 2-D array of axes)."""
    return plt.subplots(rows, cols, figsize=(COLUMN_IN, rows * row_height_in), squeeze=False, **kw)


def label(ax, xlabel, ylabel, title=None, log=(), legend=MIN_PT):
    """Axis labels, optional title, log scales ("x", "y" in log), grid and legend (font size;
    0 for none)."""
    if "x" in log:
        ax.set_xscale("log")
    if "y" in log:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, which="major", alpha=0.3)
    if legend:
        ax.legend(fontsize=legend)


def drawn_texts(fig):
    """Every text the figure prints: titles, annotations, legends, and the labels of visible axes."""
    texts = list(fig.texts) + ([fig._suptitle] if fig._suptitle else [])
    for ax in fig.axes:
        texts += [ax.title, ax._left_title, ax._right_title, *ax.texts]
        if ax.get_legend():
            texts += [*ax.get_legend().get_texts(), ax.get_legend().get_title()]
        if ax.axison:
            for axis in (ax.xaxis, ax.yaxis):
                low, high = sorted(axis.get_view_interval())
                texts += [axis.label] + [tick.label1 for tick in axis.get_major_ticks() + axis.get_minor_ticks()
                                         if tick.label1.get_visible() and low <= tick.get_loc() <= high]
    return texts


def illegible(fig):
    """The texts that would print smaller than MIN_PT at a column's width, or reach outside the figure."""
    fig.canvas.draw()
    scale = min(1.0, COLUMN_IN / fig.get_figwidth())
    box = fig.bbox.padded(1)
    found = []
    for text in drawn_texts(fig):
        if not text.get_visible() or not text.get_text().strip():
            continue
        extent = text.get_window_extent()
        if text.get_fontsize() * scale < MIN_PT - 1e-9:
            found.append(f"{text.get_text()!r} at {text.get_fontsize() * scale:.1f} pt")
        elif not (box.contains(extent.x0, extent.y0) and box.contains(extent.x1, extent.y1)):
            found.append(f"{text.get_text()!r} outside the figure")
    return found


def legend_panel(panel, source):
    """The legend of the axes `source` alone in the axes `panel` (a column has no room beside a plot)."""
    panel.set_axis_off()
    handles, labels = source.get_legend_handles_labels()
    columns = 2 if max(map(len, labels), default=0) <= 24 else 1  # two columns of 24 characters fill 85 mm
    panel.legend(handles, labels, loc="center", ncol=columns, fontsize=MIN_PT)


def save(fig, prefix, dpi):
    fig.tight_layout()
    bad = illegible(fig)
    if bad:
        sys.exit(f"{prefix}: text not legible at {round(COLUMN_IN * 25.4)} mm width: " + "; ".join(bad))
    for ext in ("png", "pdf"):
        fig.savefig(f"{prefix}.{ext}", dpi=dpi)
    plt.close(fig)
    print(f"wrote {prefix}.png and {prefix}.pdf")


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a positive integer")
    return value


def output(path):
    """`path`, or FigureError when its folder does not exist (checked before any drawing)."""
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise FigureError(f"{folder}: no such output folder")
    return path


def run(body, *args):
    """body(*args), with a FigureError (or a row the script did not expect: a missing key or index,
    a cell that is no number) as one line on stderr and exit 1 instead of a traceback."""
    script = os.path.basename(sys.argv[0])
    try:
        return body(*args)
    except FigureError as e:
        sys.exit(f"{script}: error: {e}")
    except (KeyError, IndexError, ValueError, ZeroDivisionError, StopIteration, statistics.StatisticsError) as e:
        sys.exit(f"{script}: error: the CSV does not hold what the figure needs ({type(e).__name__}: {e})")


def main(description, required_columns, draw):
    """draw(table) returns a matplotlib figure."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("csv", help="study CSV written by the benchmark executable")
    parser.add_argument("out", help="output prefix: writes OUT.png and OUT.pdf")
    parser.add_argument("--dpi", type=positive_int, default=150)
    args = parser.parse_args()

    def body():
        out = output(args.out)  # the folder first, before any drawing
        save(draw(Table(args.csv).require(required_columns)), out, args.dpi)

    run(body)
