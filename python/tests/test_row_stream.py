"""Rows as they are written: on_row and rows="iterator" give the rows of rows=True, in order, without
holding them; a generator closed early stops the search and its file resumes to the full result."""
import itertools

import modopt

TASK = dict(method="exhaustive", trajectory="hover:0.1", threads=2)


def results(rows):
    """The rows without their wall times, which differ from run to run (and are rounded in the file)."""
    return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in rows]


def test_on_row_sees_every_row_of_the_file_in_order(rect, tmp_path):
    full = modopt.search(rect, out=tmp_path / "a.csv", **TASK)
    seen = []
    summary = modopt.search(rect, out=tmp_path / "b.csv", rows=False, on_row=seen.append, **TASK)
    assert "rows" not in summary and results(seen) == results(full["rows"])
    again = []  # resumed rows are handed over too
    modopt.search(rect, out=tmp_path / "b.csv", resume=True, rows=False, on_row=again.append, **TASK)
    assert results(again) == results(full["rows"])


def test_the_iterator_yields_the_rows_and_returns_the_summary(rect):
    full = modopt.search(rect, **TASK)
    rows = modopt.search(rect, rows="iterator", **TASK)
    got = []
    try:
        while True:
            got.append(next(rows))
    except StopIteration as end:
        summary = end.value
    assert results(got) == results(full["rows"]) and len(got) == 2 ** 10
    del full["rows"]
    for key in ("best_config", "best_effort", "configurations_considered"):
        assert summary[key] == full[key]


def test_closing_the_iterator_early_keeps_the_file_resumable(rect, tmp_path):
    out = tmp_path / "r.csv"
    first = list(itertools.islice(modopt.search(rect, out=out, rows="iterator", **TASK), 100))
    assert len(first) == 100
    written = [line for line in open(out, encoding="utf-8") if not line.startswith("#")]
    assert 100 <= len(written) < 2 ** 10  # the search stopped soon after the consumer left
    resumed = modopt.search(rect, out=out, resume=True, **TASK)
    assert results(resumed["rows"][:100]) == results(first)
    assert [r["bits"] for r in resumed["rows"]] == [r["bits"] for r in modopt.search(rect, **TASK)["rows"]]


def test_an_experiment_streams_its_rows_too():
    e = modopt.Experiment({"form": "rect:2x3", "trajectory": "hover:0.1", "search": {"method": "exhaustive"}})
    assert len(list(e.search(rows="iterator"))) == 2 ** 6


def test_an_existing_results_file_names_the_keywords_that_replace_or_continue_it(rect, tmp_path):
    out = tmp_path / "r.csv"
    modopt.search(rect, out=out, rows=False, **TASK)
    try:
        modopt.search(rect, out=out, rows=False, **TASK)
    except ValueError as e:
        assert str(e) == f"results file '{out}' exists: pass overwrite=True to replace it or resume=True to continue it"
    else:
        raise AssertionError("an existing results file was not refused")


def test_guided_reports_its_phases_before_its_first_flight():
    seen = []
    modopt.search(modopt.Structure("rect:3x4"), method="guided", trajectory="lissajous:1", threads=1, rows=False,
                  progress=lambda p: seen.append((p["phase"], p["done"], p["total"])))
    phases = [phase for phase, _, _ in seen]
    assert phases.index("screening") < phases.index("previews") < phases.index(None)
    assert all(phase is None for phase in phases[phases.index(None):])  # then configurations, counted
    assert seen[-1][1] == seen[-1][2] == 6 * 12  # guided's budget, all considered
