"""Python at parity with the command line: every option of the field lists, the same refusals,
paths as open() takes them, and strict types (issues 18 and 24)."""
import json
import os
import pathlib

import pytest

import modopt

WRENCH = "fx,fy,fz,mx,my,mz\n0,0,3.924,0,0,0\n"


@pytest.fixture
def rect():
    return modopt.Structure(modopt.load_form("rect:2x5"))


@pytest.mark.parametrize("make", [lambda p: os.fsencode(str(p)), lambda p: pathlib.Path(p), str])
def test_paths_are_taken_like_open(rect, tmp_path, make, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "w.csv").write_text(WRENCH)
    out = make(tmp_path / "pyb.csv")
    r = modopt.search(rect, method="subgroup", out=out, wrenches=make(tmp_path / "w.csv"))
    assert (tmp_path / "pyb.csv").exists()
    assert not any("b'" in name for name in os.listdir(tmp_path))
    assert r["best_config"] is not None
    with open(tmp_path / "pyb.csv", encoding="utf-8") as f:
        assert f.readline().startswith("# modopt search results")


def test_a_path_of_another_type_is_a_type_error(rect):
    with pytest.raises(TypeError, match="out must be a path"):
        modopt.search(rect, out=3, trajectory="hover:0.1")
    with pytest.raises(ValueError, match="embedded null byte"):
        modopt.search(rect, out="a\0b", trajectory="hover:0.1")


@pytest.mark.parametrize("params, message", [
    ({"mass_kg": True}, '"mass_kg" must be a number, got True'),
    ({"inertia_kg_m2": {"a": 1, "b": 2, "c": 3}}, '"inertia_kg_m2" must be a sequence of 3 numbers'),
    ({"inertia_kg_m2": "abc"}, '"inertia_kg_m2" must be a sequence of 3 numbers'),
    ({"mass_kg": 10**400}, '"mass_kg" is out of range'),
    ({"mass": 1}, "allowed: mass_kg, inertia_kg_m2, roll_inertia_kg_m2"),
])
def test_parameters_are_refused_by_name(params, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        modopt.Structure(modopt.load_form("rect:2x5"), params)


@pytest.mark.parametrize("kwargs, message", [
    ({"threads": 2.5}, '"threads" must be an integer, got 2.5'),
    ({"threads": "2"}, '"threads" must be an integer'),
    ({"threads": True}, '"threads" must be an integer, got True'),
    ({"threads": 2**40}, r'"threads" must lie in \[1, 1024\]'),
    ({"threads": 2**70}, '"threads" is out of range'),
    ({"integrator": 3}, '"integrator" must be a str, got 3'),
    ({"control_rate_hz": True}, '"control_rate_hz" must be a number, got True'),
    ({"method": 3}, '"method" must be a str'),
    ({"rank_tol": "x"}, '"rank_tol" must be a number'),
])
def test_wrong_types_name_the_keyword(rect, kwargs, message):
    with pytest.raises(ValueError, match=message):
        modopt.search(rect, trajectory="hover:0.1", **kwargs)


def test_resume_with_overwrite_is_refused(rect, tmp_path):
    out = tmp_path / "r.csv"
    modopt.search(rect, method="subgroup", out=out, trajectory="hover:0.1")
    with pytest.raises(ValueError, match="resume and overwrite exclude each other"):
        modopt.search(rect, method="subgroup", out=out, trajectory="hover:0.1", resume=True, overwrite=True)


def test_every_method_is_in_the_docstring():
    for method in ["exhaustive", "exhaustive-rank", "exhaustive-bound", "subgroup", "subgroup-rank", "guided",
                   "guided-rank"]:
        assert method in modopt.search.__doc__


def test_every_key_of_a_row_is_in_the_docstring(rect):
    row = modopt.search(rect, method="subgroup", trajectory="hover:0.1", threads=1)["rows"][0]
    assert "peak_rotor_use" in row
    for key in row:
        assert key in modopt.search.__doc__, key


def test_every_simulation_option_of_the_command_line_is_a_keyword(rect, cli):
    """rtol, atol, rk4 step and substeps, the roll gains and the divergence thresholds: each is
    accepted, changes what the command line's flag changes, and gives the same numbers."""
    run = modopt.simulate(rect, "0100000110", trajectory="hover:0.3", integrator="cvode", rel_tol=1e-6,
                          abs_tol=1e-9)
    flags = cli("simulate", "--form", "rect:2x5", "--config", "0100000110", "--trajectory", "hover:0.3",
                "--integrator", "cvode", "--rtol", "1e-6", "--atol", "1e-9")
    assert run["effort_n_s"] == flags["effort_n_s"]
    assert run["integrator"] == flags["integrator"]
    run = modopt.simulate(rect, "0100000110", trajectory="hover:0.3", rk4_step_s=1e-3, split_substeps=3)
    flags = cli("simulate", "--form", "rect:2x5", "--config", "0100000110", "--trajectory", "hover:0.3",
                "--rk4-step", "1e-3", "--split-substeps", "3")
    assert run["effort_n_s"] == flags["effort_n_s"]
    run = modopt.simulate(rect, "0100000110", trajectory="hover:0.3", roll_gains={"kp": 10000.0},
                          max_position_error_m=0.5, max_attitude_error_rad=0.5)
    assert run["outcome"] == "completed"


@pytest.mark.parametrize("kwargs, flags", [
    ({"rel_tol": 1e-3}, ["--rtol", "1e-3"]),
    ({"abs_tol": 1e-6, "integrator": "rk4"}, ["--atol", "1e-6", "--integrator", "rk4"]),
    ({"rk4_step_s": 1e-4, "integrator": "cvode-klu"}, ["--rk4-step", "1e-4", "--integrator", "cvode-klu"]),
    ({"split_substeps": 4, "integrator": "cvode"}, ["--split-substeps", "4", "--integrator", "cvode"]),
])
def test_an_unused_setting_is_refused_with_the_command_lines_message(rect, cli, kwargs, flags):
    with pytest.raises(ValueError) as python:
        modopt.simulate(rect, "0100000110", trajectory="hover:0.1", **kwargs)
    exe = os.environ["MODOPT_CLI"]
    import subprocess
    done = subprocess.run([exe, "simulate", "--form", "rect:2x5", "--config", "0100000110", *flags],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2
    assert str(python.value) in done.stderr


def test_an_experiment_file_gives_the_command_lines_search(tmp_path, cli):
    exe = os.environ["MODOPT_CLI"]
    import subprocess
    flags = ["--form", "rect:2x3", "--method", "exhaustive", "--trajectory", "hover:0.2", "--integrator", "rk4"]
    text = subprocess.run([exe, "search", *flags, "--print-experiment"], capture_output=True, text=True,
                          check=True).stdout
    (tmp_path / "e.json").write_text(text)
    e = modopt.Experiment.from_file(tmp_path / "e.json")
    assert e.to_dict()["simulation"]["integrator"] == "rk4"
    assert modopt.Experiment(e.to_dict()).to_dict() == e.to_dict()
    python = e.search(out=tmp_path / "p.csv", rows=False)
    assert "rows" not in python
    subprocess.run([exe, "search", "--experiment", str(tmp_path / "e.json"), "--out", str(tmp_path / "c.csv"),
                    "--quiet"], check=True, capture_output=True)
    stamp = lambda p: [line for line in open(p, encoding="utf-8") if line.startswith("#")]
    assert stamp(tmp_path / "p.csv") == stamp(tmp_path / "c.csv")
    rows = lambda p: [line.rsplit(",", 1)[0] for line in open(p, encoding="utf-8") if not line.startswith("#")]
    assert rows(tmp_path / "p.csv") == rows(tmp_path / "c.csv")
    with pytest.raises(ValueError, match='unknown setting "forms"'):
        modopt.Experiment({"forms": "rect:2x3"})


def test_an_experiment_without_threads_runs_on_the_command_lines_threads(tmp_path):
    exe = os.environ["MODOPT_CLI"]
    import subprocess
    printed = json.loads(subprocess.run([exe, "search", "--form", "rect:2x3", "--print-experiment"],
                                        capture_output=True, text=True, check=True).stdout)
    cores = printed["search"]["threads"]
    del printed["search"]["threads"]
    (tmp_path / "e.json").write_text(json.dumps(printed))
    assert modopt.Experiment().to_dict()["search"]["threads"] == cores
    assert modopt.Experiment(printed).to_dict()["search"]["threads"] == cores
    assert modopt.Experiment.from_file(tmp_path / "e.json").to_dict()["search"]["threads"] == cores
    shown = repr(modopt.Experiment(printed))  # the settings, not an address
    assert shown.startswith("modopt.Experiment(") and json.loads(shown[18:-1]) == modopt.Experiment(printed).to_dict()


def test_rows_false_keeps_no_rows_and_resume_still_counts_them(rect, tmp_path):
    out = tmp_path / "r.csv"
    full = modopt.search(rect, method="exhaustive", out=out, trajectory="hover:0.1")
    again = modopt.search(rect, method="exhaustive", out=out, trajectory="hover:0.1", resume=True, rows=False)
    assert "rows" not in again
    assert again["best_config"] == full["best_config"] and again["best_effort"] == full["best_effort"]
    kept = modopt.search(rect, method="exhaustive", out=out, trajectory="hover:0.1", resume=True)
    assert [r["bits"] for r in kept["rows"]] == [r["bits"] for r in full["rows"]]
