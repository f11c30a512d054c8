"""modopt.design(): the same designs as `modopt design --json`, its constraints and its file."""
import pytest

import modopt


def without_times(result):
    keep = ("form_index", "bits", "effort_n_s", "rank", "outcome", "cells")
    return [{k: d[k] for k in keep} for d in result["designs"]]


def test_design_equals_the_command_line(cli):
    py = modopt.design(3, trajectory="lissajous:2", method="exact", threads=1)
    line = cli("design", "--modules", "3", "--trajectory", "lissajous:2", "--method", "exact", "--threads", "1")
    assert without_times(py) == without_times(line)
    assert py["forms_candidate"] == 6 and py["best"]["outcome"] == "completed"
    efforts = [d["effort_n_s"] for d in py["designs"]]
    assert efforts == sorted(efforts)


def test_design_constraints_and_resume(tmp_path):
    out = tmp_path / "designs.csv"
    r = modopt.design(4, trajectory="lissajous:2", method="fast", max_extent=(3, 2), require_cells=[(0, 0)], out=out)
    assert r["forms_searched"] >= 1
    for d in r["designs"]:
        assert [0, 0] in d["cells"] and all(c < 3 and row < 2 for c, row in d["cells"])
    again = modopt.design(4, trajectory="lissajous:2", method="fast", max_extent=(3, 2), require_cells=[(0, 0)],
                          out=out, resume=True)
    assert again["forms_resumed"] == r["forms_searched"] and without_times(again) == without_times(r)


def test_design_refuses_bad_input():
    with pytest.raises(ValueError, match="unknown design method 'best'"):
        modopt.design(3, method="best")
    with pytest.raises(ValueError, match="modules must lie in"):
        modopt.design(0)


def test_design_local_mode_payload_and_docks():
    r = modopt.design(5, trajectory="lissajous:2", method="local", local_budget=20, form_budget=3, dock_loads=True,
                      payload=[{"mass_kg": 0.01, "cell": [0, 0]}], threads=1)
    assert r["mode"] == "local" and r["forms_screened"] <= 20 and r["forms_searched"] <= 3
    assert r["local_stop_reason"]
    for d in r["designs"]:
        assert [0, 0] in d["cells"]
    assert r["best"]["peak_dock_utilisation"] > 0
    with pytest.raises(ValueError, match="payload masses must sit at cells"):
        modopt.design(3, payload=[{"mass_kg": 0.01, "position_m": [0, 0, 0]}])
