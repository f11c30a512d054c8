"""The Python results equal `modopt ... --json` on the paper's forms."""
import json
import math
import os

import numpy as np
import pytest

import modopt
from conftest import DATA, PAPER_FORMS, form_path


@pytest.mark.parametrize("name", PAPER_FORMS)
def test_subgroups(cli, name):
    assert modopt.subgroups(modopt.load_form(form_path(name))) == cli("subgroups", "--form", form_path(name))["subgroups"]


@pytest.mark.parametrize("name", PAPER_FORMS)
def test_rank(cli, name):
    s = modopt.Structure(form_path(name))
    for bits in ["0" * s.n, "1" * s.n, ("01" * s.n)[: s.n], "1" + "0" * (s.n - 1)]:
        py, c = modopt.rank(s, bits), cli("rank", "--form", form_path(name), "--config", bits)
        assert py["rank"] == c["rank"] and py["singular"] == c["singular"] and py["lost"] == c["lost"]
        np.testing.assert_array_equal(py["singular_values"], c["singular_values"])
        expected = math.inf if c["condition_number"] is None else c["condition_number"]
        assert py["condition_number"] == expected


@pytest.mark.parametrize("allocator", ["active-set", "ipopt"])
def test_allocate(cli, rect, allocator):
    wrench = [0.1, -0.05, 4.2, 0.01, -0.02, 0.003]
    py = modopt.allocate(rect, "1111100000", wrench, allocator=allocator)
    c = cli("allocate", "--form", form_path("rect-2x5.txt"), "--config", "1111100000",
            "--wrench", ",".join(repr(w) for w in wrench), "--allocator", allocator)
    assert py["status"] == c["status"] == "completed"
    np.testing.assert_array_equal(py["forces"], np.array(c["forces"]))
    assert py["objective"] == c["objective"] and py["bounds"] == c["bounds"]


def test_allocate_infeasible_is_a_status(cli, rect):
    py = modopt.allocate(rect, "0000000000", [50, 0, 0, 0, 0, 0])
    c = cli("allocate", "--form", form_path("rect-2x5.txt"), "--config", "0000000000", "--wrench", "50,0,0,0,0,0")
    assert py["status"] == c["status"] == "infeasible"
    assert np.isnan(py["forces"]).all()


@pytest.mark.parametrize("name,bits,trajectory", [
    ("rect-2x5.txt", "1111100000", "lissajous"),
    ("plus-10.txt", "0101010101", "lissajous"),
    ("corner-3.json", "010", os.path.join(DATA, "trajectories", "lissajous-slow.json")),
    ("rect-2x5.txt", "0000000000", "lissajous"),
])
def test_simulate(cli, name, bits, trajectory):
    py = modopt.simulate(modopt.Structure(form_path(name)), bits, trajectory=trajectory)
    c = cli("simulate", "--form", form_path(name), "--config", bits, "--trajectory", trajectory)
    assert py["outcome"] == c["outcome"] and py["reason"] == c["reason"]
    for key in ["rms_position_error_m", "max_position_error_m", "max_attitude_error_rad", "simulated_time_s",
                "control_steps", "integrator", "allocator", "trajectory", "parameters", "saturated_rotor_updates"]:
        assert py[key] == c[key], key
    if c["effort_n_s"] is None:
        assert py["effort_n_s"] is None
    else:
        assert py["effort_n_s"] == pytest.approx(c["effort_n_s"], rel=1e-12, abs=1e-12)


def test_simulate_options_match_the_command_line(cli, rect):
    py = modopt.simulate(rect, "1111100000", trajectory="hover:1", integrator="rk4", control_rate_hz=100)
    c = cli("simulate", "--form", form_path("rect-2x5.txt"), "--config", "1111100000", "--trajectory", "hover:1",
            "--integrator", "rk4", "--rate", "100")
    assert py["effort_n_s"] == pytest.approx(c["effort_n_s"], rel=1e-12) and py["integrator"] == c["integrator"]


@pytest.mark.parametrize("method", ["subgroup", "exhaustive-bound"])
def test_search(cli, method, tmp_path):
    s = modopt.Structure(form_path("rect-2x5.txt"))
    py = modopt.search(s, method=method, threads=2, out=tmp_path / "py.csv")
    c = cli("search", "--form", form_path("rect-2x5.txt"), "--method", method, "--threads", "2",
            "--out", str(tmp_path / "cli.csv"))
    for key in ["best_config", "best_effort", "method", "configurations_total", "configurations_considered",
                "configurations_simulated", "pruned_singular", "pruned_bound", "control_steps", "form", "task",
                "message", "failures", "static_reasons"]:
        assert py[key] == c[key], key
    assert len(py["rows"]) == c["configurations_considered"]
    # The same results file (the wall-time column aside).
    strip = lambda p: [line.rsplit(",", 1)[0] for line in open(p)]
    assert strip(tmp_path / "py.csv") == strip(tmp_path / "cli.csv")


def test_wrench_set_search(cli, tmp_path):
    wrenches = tmp_path / "wrenches.csv"
    wrenches.write_text("fx,fy,fz,mx,my,mz\n0.2,0,3.9,0,0,0\n0,0.3,4.1,0.01,0,0.002\n")
    py = modopt.search(modopt.Structure(form_path("rect-2x5.txt")), method="exhaustive", threads=2, wrenches=wrenches)
    c = cli("search", "--form", form_path("rect-2x5.txt"), "--method", "exhaustive", "--threads", "2",
            "--wrenches", str(wrenches))
    assert (py["best_config"], py["best_effort"], py["task"]) == (c["best_config"], c["best_effort"], c["task"])


def test_loads(cli, rect, tmp_path):
    """modopt.loads is `modopt loads --json`, with the time series of `--out` as arrays."""
    py = modopt.loads(rect, "0100000110", trajectory="lissajous:2")
    out = tmp_path / "loads.csv"
    c = cli("loads", "--form", form_path("rect-2x5.txt"), "--config", "0100000110", "--trajectory", "lissajous:2",
            "--out", str(out))
    assert py["outcome"] == c["outcome"] == "completed"
    assert py["worst_dock"] == c["worst_dock"] and py["peak_utilisation"] == c["peak_utilisation"] > 0
    assert py["docks"] == c["docks"] and py["cuts"] == c["cuts"]
    lines = [line for line in out.read_text().splitlines() if not line.startswith("#")]  # the stamp
    series = np.loadtxt(lines[1:], delimiter=",")
    np.testing.assert_allclose(py["t"], series[:, 0], rtol=1e-9)
    np.testing.assert_allclose(py["utilisation"], series[:, 1:], rtol=1e-9, atol=1e-12)
    assert py["utilisation"].shape == (len(py["t"]), len(c["docks"]))
    np.testing.assert_array_equal(py["dock_modules"], [d["modules"] for d in c["docks"]])
    np.testing.assert_array_equal(py["dock_peak_utilisation"], py["utilisation"].max(axis=0))
    assert py["dock_peak_utilisation"].max() == py["peak_utilisation"]


def test_loads_of_a_flight_stopped_at_the_start_measure_nothing(cli, rect):
    """Configuration 0 cannot give lissajous' Fx at t = 0: no load was measured, so no peak is 0."""
    py = modopt.loads(rect, "0" * 10, trajectory="lissajous:1")
    c = cli("loads", "--form", form_path("rect-2x5.txt"), "--config", "0" * 10, "--trajectory", "lissajous:1")
    assert py["outcome"] == c["outcome"] == "infeasible" and py["simulated_time_s"] == 0
    assert py["peak_utilisation"] is None and py["worst_dock"] is None and py["docks"] == c["docks"]
    assert all(d["peak_utilisation"] is None for d in py["docks"]) and py["utilisation"].shape == (0, 13)
    assert np.isnan(py["dock_peak_utilisation"]).all() and np.isnan(py["dock_peak_time_s"]).all()


def test_loads_reads_the_dock_parameters_of_the_structure(rect):
    """Twice the magnet pull halves every utilisation (both terms scale with 1/P)."""
    weak = modopt.loads(rect, "0100000110", trajectory="lissajous:1")
    strong = modopt.loads(modopt.Structure(form_path("rect-2x5.txt"), params={"dock": {"magnet_pull_n": 2.0}}),
                          "0100000110", trajectory="lissajous:1")
    np.testing.assert_allclose(strong["utilisation"], weak["utilisation"] / 2, rtol=1e-12, atol=1e-15)


def test_dock_aware_allocation_lowers_the_peak_of_a_flight(rect):
    """allocation.dock_utilisation_max below the box allocation's peak: the flight's docks carry less."""
    free = modopt.loads(rect, "0100000110", trajectory="lissajous:2")
    limit = 0.8 * free["peak_utilisation"]
    held = modopt.loads(rect, "0100000110", trajectory="lissajous:2", allocation={"dock_utilisation_max": limit})
    assert held["outcome"] == "completed"
    assert held["peak_utilisation"] < free["peak_utilisation"]
    # The allocation meets the limit at every update; the recorded thrusts follow the roll loop's
    # lag, so the flight's peak may sit slightly above it.
    assert held["peak_utilisation"] < 1.05 * limit


# Arrays that modopt.loads adds to `modopt loads --json`; every other key is the command line's.
LOADS_ARRAYS = {"t", "utilisation", "dock_modules", "dock_peak_utilisation", "dock_peak_time_s"}


@pytest.mark.parametrize("dock", [None, {"magnet_pull_n": 1.7, "magnet_friction": 0.3, "cage_height_m": 0.05}])
def test_loads_has_the_command_lines_keys_and_values(cli, tmp_path, dock):
    """config, trajectory and dock_parameters too: the key set of `modopt loads --json`, value for value."""
    params, args = None, []
    if dock is not None:
        params = {"dock": dock}
        (tmp_path / "params.json").write_text(json.dumps(params))
        args = ["--params", str(tmp_path / "params.json")]
    py = modopt.loads(modopt.Structure(form_path("t-10.txt"), params=params), [0, 1] * 5, trajectory="lissajous:1")
    c = cli("loads", "--form", form_path("t-10.txt"), "--config", "0101010101", "--trajectory", "lissajous:1", *args)
    assert set(py) - LOADS_ARRAYS == set(c)
    assert {k: v for k, v in py.items() if k not in LOADS_ARRAYS} == c
    assert py["config"] == "0101010101" and py["trajectory"] == "lissajous"
    if dock is not None:
        assert all(py["dock_parameters"][k] == v for k, v in dock.items())


def without_wall_times(top):
    return {**top, "configurations": [{k: v for k, v in row.items() if k != "wall_time_s"}
                                      for row in top["configurations"]]}


@pytest.mark.parametrize("method,k", [("subgroup", 3), ("exhaustive-bound", 4), ("exhaustive", 2)])
def test_search_top_is_the_command_lines(cli, method, k):
    """top=K gives the "top" of `modopt search --top K --json` (row wall times aside)."""
    s = modopt.Structure(form_path("rect-2x5.txt"))
    py = modopt.search(s, method=method, trajectory="lissajous:2", threads=2, top=k, rows=False)
    c = cli("search", "--form", form_path("rect-2x5.txt"), "--method", method, "--trajectory", "lissajous:2",
            "--threads", "2", "--top", str(k))
    assert without_wall_times(py["top"]) == without_wall_times(c["top"])
    assert len(py["top"]["configurations"]) == k and py["top"]["configurations"][0]["bits"] == py["best_config"]
    assert "top" not in modopt.search(s, method=method, trajectory="lissajous:2", threads=2, rows=False)


def test_search_top_counts_resumed_rows_and_is_refused_when_not_a_count(tmp_path):
    s = modopt.Structure(form_path("rect-2x5.txt"))
    out = tmp_path / "rows.csv"
    whole = modopt.search(s, method="subgroup", trajectory="lissajous:2", threads=1, top=2, out=out)
    resumed = modopt.search(s, method="subgroup", trajectory="lissajous:2", threads=1, top=2, out=out, resume=True)
    assert without_wall_times(resumed["top"]) == without_wall_times(whole["top"])
    e = modopt.Experiment({"form": form_path("rect-2x5.txt"), "trajectory": "lissajous:2",
                           "search": {"method": "subgroup", "threads": 1}})
    assert without_wall_times(e.search(top=2)["top"]) == without_wall_times(whole["top"])
    for bad in [0, -1, True, 2.0, "2"]:
        with pytest.raises(ValueError, match="top must be None or a whole number of at least 1"):
            modopt.search(s, method="subgroup", trajectory="hover:0.2", threads=1, top=bad)


def test_rank_takes_rank_tol_as_search_and_the_command_line_do(cli):
    s = modopt.Structure(form_path("rect-2x5.txt"))
    bits = "0101010101"
    for tol in [1e-9, 0.5]:
        py = modopt.rank(s, bits, rank_tol=tol)
        c = cli("rank", "--form", form_path("rect-2x5.txt"), "--config", bits, "--rank-tol", repr(tol))
        assert (py["rank"], py["tolerance"], py["lost"]) == (c["rank"], c["tolerance"], c["lost"])
    assert modopt.rank(s, bits, rank_tol=0.5)["rank"] < modopt.rank(s, bits)["rank"]
    with pytest.raises(TypeError):
        modopt.rank(s, bits, rel_tol=0.5)


# What a Python result holds beyond the command line's `--json` (docs/python.md): arrays only.
SIMULATE_SERIES = {"t", "position", "position_desired", "attitude", "attitude_error", "wrench", "thrust", "roll",
                   "effort"}


def test_results_have_the_keys_of_the_command_line(cli, rect):
    f, bits = form_path("rect-2x5.txt"), "0100000110"
    cases = [
        (modopt.allocate(rect, bits, [0, 0, 2.9, 0, 0, 0]),
         cli("allocate", "--form", f, "--config", bits, "--wrench", "0,0,2.9,0,0,0"), set()),
        (modopt.allocate(rect, "0" * 10, [50, 0, 0, 0, 0, 0]),
         cli("allocate", "--form", f, "--config", "0" * 10, "--wrench", "50,0,0,0,0,0"), set()),
        (modopt.rank(rect, bits), cli("rank", "--form", f, "--config", bits), {"lost_basis"}),
        (modopt.simulate(rect, bits, trajectory="hover:0.2"),
         cli("simulate", "--form", f, "--config", bits, "--trajectory", "hover:0.2"), SIMULATE_SERIES),
        (modopt.loads(rect, bits, trajectory="hover:0.2"),
         cli("loads", "--form", f, "--config", bits, "--trajectory", "hover:0.2"), LOADS_ARRAYS),
    ]
    for py, c, extra in cases:
        assert not extra & set(c)
        assert set(py) == set(c) | extra, (sorted(set(py) - set(c)), sorted(set(c) - set(py)))
    py = modopt.search(rect, method="subgroup", trajectory="hover:0.2", threads=1)
    c = cli("search", "--form", f, "--method", "subgroup", "--trajectory", "hover:0.2", "--threads", "1", "--quiet")
    assert set(py) - set(c) == {"rows"} and set(c) - set(py) == {"best_row", "workers"}


def test_allocate_reports_the_roll_limit_as_the_command_line(cli):
    """Modules 2 and 3 of 001100 on rect:2x3 lean past the roll limit for this wrench: both sides name them."""
    s = modopt.Structure("rect:2x3")
    wrench = [-0.8, 0, 2.3544, 0, 0, 0]
    py = modopt.allocate(s, "001100", wrench)
    c = cli("allocate", "--form", "rect:2x3", "--config", "001100", "--wrench", ",".join(repr(w) for w in wrench))
    assert py["roll_limit"]["clamped_modules"] == c["roll_limit"]["clamped_modules"] != []
    for key in ["delivered_wrench", "shortfall"]:
        np.testing.assert_array_equal(py["roll_limit"][key], c["roll_limit"][key])
    assert py["roll_limit"]["shortfall_norm"] == c["roll_limit"]["shortfall_norm"] > 0
    for key in ["thrust", "roll", "positions_m"]:
        np.testing.assert_array_equal(py[key], np.array(c[key]))
    np.testing.assert_array_equal(py["positions_m"], s.positions[:, :2])
    clamped = np.abs(py["roll"]) >= s.params["roll_limit_rad"]
    assert list(np.flatnonzero(clamped)) == c["roll_limit"]["clamped_modules"]


def test_subgroups_of_a_loaded_structure_are_rings_about_its_centre_of_mass(cli):
    """Alg. 2 about S, which the payload moves off the centroid (docs/conventions.md, docs/payload.md)."""
    payload = [{"mass_kg": 0.05, "cell": [0, 0]}]
    s = modopt.Structure(form_path("rect-2x5.txt"), payload=payload)
    g = s.positions[:, :2] / s.spacing_m
    key = [(round(float(np.abs(p).max()), 9), round(float(np.hypot(*p)), 9)) for p in g]
    oracle = [[i for i in range(s.n) if key[i] == k] for k in sorted(set(key), reverse=True)]
    assert len(oracle) == 10  # no two modules alike about S
    assert modopt.subgroups(s) == oracle
    assert cli("subgroups", "--form", form_path("rect-2x5.txt"), "--payload", json.dumps(payload))["subgroups"] == oracle
    r = modopt.search(s, method="subgroup", trajectory="hover:0.2", threads=1)
    assert r["configurations_total"] == sum(2 ** len(x) for x in oracle) == 20
    assert modopt.subgroups(modopt.Structure(form_path("rect-2x5.txt"))) == [[0, 4, 5, 9], [1, 3, 6, 8], [2, 7]]
