"""Why nothing flew: the failure summary and the static reasons of search and simulate, against
closed forms and against the rows (docs/static_feasibility.md)."""
import json
import math

import pytest

import modopt


def test_a_module_heavier_than_its_rotors_lift_explains_the_empty_search():
    heavy = modopt.Structure("rect:2x2", {"mass_kg": 0.07})
    r = modopt.search(heavy, method="exhaustive", trajectory="hover:0.2", threads=1)
    assert r["best_config"] is None
    # The counts are numbers, and the failures add up to the rows, outcome by outcome.
    assert r["configurations_total"] == 16 and isinstance(r["configurations_total"], int)
    assert r["configurations_total_means"].startswith("2^n")
    f = r["failures"]
    assert f["failed"] == 16 == sum(f["by_outcome"].values()) == sum(f["by_reason"].values())
    by_outcome = {}
    for row in r["rows"]:
        by_outcome[row["outcome"]] = by_outcome.get(row["outcome"], 0) + 1
    assert f["by_outcome"] == by_outcome
    earliest = min(r["rows"], key=lambda row: row["time_reached_s"])
    assert f["earliest_failure"]["time_reached_s"] == earliest["time_reached_s"]
    (reason,) = r["static_reasons"]
    assert reason["quantity"] == "hover" and reason["unit"] == "N"
    assert reason["asked"] == pytest.approx(0.07 * 9.81 / 4, rel=1e-12)
    assert reason["available"] == 0.149 and reason["at_s"] is None
    assert "hover needs 0.172 N per rotor" in reason["message"]


def test_a_completed_search_has_no_static_reason(rect):
    r = modopt.search(rect, method="subgroup", trajectory="hover:0.1", threads=1, rows=False)
    assert r["best_config"] is not None and r["static_reasons"] == []
    assert r["configurations_total"] == 36 and r["failures"]["failed"] == 0


def test_simulate_names_the_configurations_lateral_bound(tmp_path):
    # Every module of 0000 pushes along y: a sway along x (1 m/s^2 at t = 0) is beyond it.
    s = modopt.Structure("rect:2x2")
    sway = {"type": "lissajous", "amplitude_m": [1, 0, 0], "frequency_rad_s": [1, 1, 1],
            "phase_rad": [math.pi / 2, 0, 0], "duration_s": 1}
    (tmp_path / "sway.json").write_text(json.dumps(sway))
    sway = str(tmp_path / "sway.json")
    run = modopt.simulate(s, "0000", trajectory=sway)
    assert run["outcome"] != "completed" and run["effort_n_s"] is None
    (reason,) = run["static_reasons"]
    assert reason["quantity"] == "lateral x" and reason["available"] == 0
    assert reason["asked"] == pytest.approx(1.0, rel=1e-9)
    assert modopt.simulate(s, "1001", trajectory=sway)["static_reasons"] == []
