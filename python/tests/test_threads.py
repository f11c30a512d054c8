"""The GIL is released during searches and flights; Ctrl-C stops a search and leaves a resumable file."""
import os
import signal
import threading
import time

import pytest

import modopt
from conftest import form_path


def count_while(work):
    """Runs work() while a second Python thread counts; returns the count reached during work."""
    count, done = [0], threading.Event()

    def counter():
        while not done.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    try:
        start = count[0]
        work()
        return count[0] - start
    finally:
        done.set()
        t.join()


def test_search_releases_the_gil(rect):
    # Without a progress callback the search never needs the GIL except to hand over rows.
    assert count_while(lambda: modopt.search(rect, method="exhaustive", threads=1)) > 100_000


def test_simulate_releases_the_gil():
    square = modopt.Structure(form_path("square-64.json"))
    assert count_while(lambda: modopt.simulate(square, "0" * 64, trajectory="hover:60")) > 10_000


def rows_of(path):
    return [line.rsplit(",", 1)[0] for line in open(path) if not line.startswith("#")]


@pytest.mark.parametrize("deliver", ["timer", "progress"])
def test_ctrl_c_leaves_a_resumable_file(rect, tmp_path, deliver):
    out = tmp_path / "interrupted.csv"
    progress = None
    # The timer's search is 5 times as long, so that the interrupt falls inside it on a fast machine
    # too (the whole search along lissajous took 0.25 s on 2 cores of one).
    trajectory = "lissajous:30" if deliver == "timer" else "lissajous"
    if deliver == "timer":
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
    else:
        def progress(p):
            if p["done"] == 300:
                os.kill(os.getpid(), signal.SIGINT)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        modopt.search(rect, trajectory=trajectory, method="exhaustive", threads=2, out=out, progress=progress)
    assert time.monotonic() - started < 5
    kept = rows_of(out)
    assert 1 < len(kept) < 1024 + 1  # the header and some rows, not all
    resumed = modopt.search(rect, trajectory=trajectory, method="exhaustive", threads=2, out=out, resume=True)
    whole = modopt.search(rect, trajectory=trajectory, method="exhaustive", threads=1, out=tmp_path / "whole.csv")
    assert resumed["best_config"] == whole["best_config"] and resumed["best_effort"] == whole["best_effort"]
    assert rows_of(out)[: len(kept)] == kept
    assert rows_of(out) == rows_of(tmp_path / "whole.csv")
    assert [r["bits"] for r in resumed["rows"]] == [r["bits"] for r in whole["rows"]]


def test_progress_exception_after_its_row(rect, tmp_path):
    def progress(p):
        if p["done"] == 5:
            raise ZeroDivisionError("stop here")
    out = tmp_path / "r.csv"
    with pytest.raises(ZeroDivisionError, match="stop here"):
        modopt.search(rect, method="exhaustive", threads=1, out=out, progress=progress)
    assert len(rows_of(out)) == 1 + 5  # the header and the row that came with the exception
