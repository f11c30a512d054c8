#!/usr/bin/env python3
"""Seeded random edge-connected polyominoes for the guided-search benchmark (data/suites/bench_guided.json).

Each form grows from one cell: at every step one cell of the frontier (free cells sharing an
edge with the form, sorted) is added, chosen by random.Random(seed). The same (n, seed) always
gives the same picture. Writes data/forms/random/poly-N-sSEED.txt:
    scripts/random_polyominoes.py [N:SEED ...]   (default: the suite's list below)"""
import argparse
import pathlib
import random

SUITE = ["8:1", "8:2", "8:3", "8:4", "9:5", "9:6", "9:7", "9:8", "11:9", "11:10", "11:11", "11:12",
         "12:13", "12:14", "12:15", "12:16", "13:17", "13:18", "14:19", "14:20",
         "10:21", "11:22", "12:23", "12:24", "13:25", "13:26", "16:27",
         "10:28", "11:29", "11:30", "12:31", "12:32", "12:33", "10:34", "11:35", "11:36", "12:37",
         "10:38", "11:39", "12:40", "10:41", "11:42", "12:43",
         "10:44", "11:45", "12:46", "11:47", "12:48", "10:49",
         "10:50", "11:51", "12:52", "10:53", "11:54", "12:55"]


def grow(n, seed):
    rng = random.Random(seed)
    cells = {(0, 0)}
    while len(cells) < n:
        frontier = sorted({(x + dx, y + dy) for x, y in cells for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))} - cells)
        cells.add(frontier[rng.randrange(len(frontier))])
    return cells


def picture(cells):
    xs, ys = [x for x, _ in cells], [y for _, y in cells]
    return ["".join("#" if (x, y) in cells else "." for x in range(min(xs), max(xs) + 1))
            for y in range(max(ys), min(ys) - 1, -1)]


def size_and_seed(item):
    """N:SEED as two integers, N at least 1; anything else is a usage error (exit 2)."""
    try:
        n, seed = (int(v) for v in item.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{item}' is not N:SEED (two integers)") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"'{item}': N must be at least 1")
    return n, seed


def main():
    parser = argparse.ArgumentParser(description="Writes data/forms/random/poly-N-sSEED.txt, one seeded random "
                                     "polyomino of N modules each (default: bench_guided's list).")
    parser.add_argument("forms", nargs="*", type=size_and_seed, metavar="N:SEED")
    forms = parser.parse_args().forms or [size_and_seed(item) for item in SUITE]
    out = pathlib.Path(__file__).resolve().parent.parent / "data" / "forms" / "random"
    out.mkdir(parents=True, exist_ok=True)
    for n, seed in forms:
        path = out / f"poly-{n}-s{seed}.txt"
        lines = [f"name: poly-{n}-s{seed} (random polyomino, scripts/random_polyominoes.py n={n} seed={seed})"]
        path.write_text("\n".join(lines + picture(grow(n, seed))) + "\n")
        print(path)


if __name__ == "__main__":
    main()
