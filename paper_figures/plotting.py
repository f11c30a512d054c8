"""Shared plotting module for the figure scripts: reads the studies' stamped long-format CSV
("# key: value" lines, then a header) and writes each figure as PNG and PDF.

Every script calls main(description, required_columns, draw) and takes the CSV path and an
output prefix as arguments, so one module serves every figure."""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Methods, allocators and integrators get colours by their position in the library's own lists,
# which every study CSV stamps ("# methods: ...", "# allocators: ...", "# integrators: ..."),
# so no name is typed here; anything else (the min-norm floor) is grey.
PALETTE = ["#1f77b4", "#17becf", "#9467bd", "#d62728", "#ff7f0e", "#2ca02c", "#8c564b", "#e377c2"]
VOCABULARIES = ("methods", "allocators", "integrators")
_positions = {}


class Table:
    """The rows of one study CSV, with its stamp."""

    def __init__(self, path):
        self.path = path
        self.stamp = {}
        lines = []
        with open(path, newline="") as f:
            for line in f:
                if line.startswith("#"):
                    key, _, value = line[1:].partition(":")
                    self.stamp[key.strip()] = value.strip()
                else:
                    lines.append(line)
        for vocabulary in VOCABULARIES:
            for i, name in enumerate(filter(None, self.stamp.get(vocabulary, "").split(","))):
                _positions[name] = i
        reader = csv.DictReader(lines)
        self.columns = reader.fieldnames or []
        self.rows = list(reader)

    def require(self, columns):
        missing = [c for c in columns if c not in self.columns]
        if missing:
            sys.exit(f"{self.path}: missing column(s) {', '.join(missing)} (study {self.stamp.get('study', '?')})")
        if not self.rows:
            sys.exit(f"{self.path}: no data rows")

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


def label(ax, xlabel, ylabel, title=None, log=(), legend=8, legend_outside=False):
    """Axis labels, optional title, log scales ("x", "y" in log), grid and legend (font size;
    0 for none), optionally to the right of the axes."""
    if "x" in log:
        ax.set_xscale("log")
    if "y" in log:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, which="major", alpha=0.3)
    if legend and legend_outside:
        ax.legend(fontsize=legend, bbox_to_anchor=(1.01, 1), loc="upper left")
    elif legend:
        ax.legend(fontsize=legend)


def save(fig, prefix, dpi):
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{prefix}.{ext}", dpi=dpi)
    plt.close(fig)
    print(f"wrote {prefix}.png and {prefix}.pdf")


def main(description, required_columns, draw):
    """draw(table) returns a matplotlib figure."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("csv", help="study CSV written by the benchmark executable")
    parser.add_argument("out", help="output prefix: writes OUT.png and OUT.pdf")
    parser.add_argument("--dpi", type=int, default=150)
    args = parser.parse_args()
    try:
        table = Table(args.csv)
    except OSError as e:
        sys.exit(f"{args.csv}: {e.strerror}")
    table.require(required_columns)
    save(draw(table), args.out, args.dpi)
