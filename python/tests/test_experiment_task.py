"""A task is a trajectory or a wrench set, never both silently; an experiment refuses settings its
task does not use unless at their default; budget 0 is 6n; an experiment file's relative paths
are its own directory's."""
import json
import os
import subprocess

import pytest

import modopt
from conftest import DATA

WRENCHES = os.path.join(DATA, "wrenches", "lateral-and-yaw.csv")


def test_a_trajectory_with_wrenches_is_refused(rect):
    for trajectory in ("hover", "lissajous"):  # the default name too: it was given
        with pytest.raises(ValueError, match="trajectory and wrenches exclude each other"):
            modopt.search(rect, trajectory=trajectory, wrenches=WRENCHES, method="subgroup")
        with pytest.raises(ValueError, match="trajectory and wrenches exclude each other"):
            modopt.design(3, trajectory=trajectory, wrenches=WRENCHES)
    alone = modopt.search(rect, wrenches=WRENCHES, method="subgroup", rows=False)
    assert alone["best_config"] is not None and alone["task"].startswith("wrench-set")


def test_an_experiment_refuses_settings_its_task_does_not_use():
    cases = [
        ({"simulation": {"integrator": "cvode", "split_substeps": 3}}, "simulation.split_substeps is not used"),
        ({"simulation": {"integrator": "split", "rel_tol": 1e-3}}, "simulation.rel_tol is not used"),
        ({"wrenches": WRENCHES, "simulation": {"dock_limit": 1e-6}}, "simulation.dock_limit is not used by a wrench"),
        ({"wrenches": WRENCHES, "trajectory": "hover"}, "trajectory 'hover' is not used by a wrench-set task"),
    ]
    for settings, message in cases:
        with pytest.raises(ValueError, match=message):
            modopt.Experiment({"form": "rect:2x3", **settings})
    # Every field at its default, as to_dict() writes it, is taken.
    printed = modopt.Experiment({"form": "rect:2x3", "wrenches": WRENCHES}).to_dict()
    assert modopt.Experiment(printed).to_dict() == printed
    assert modopt.Experiment({"simulation": {"integrator": "cvode", "split_substeps": 2}}).to_dict()


def test_an_experiments_search_refuses_its_config():
    experiment = modopt.Experiment({"form": "rect:2x3", "config": "001110", "trajectory": "hover:0.1"})
    with pytest.raises(ValueError, match="config '001110' is not used by search"):
        experiment.search(rows=False)


def test_budget_zero_is_six_n(rect):
    zero = modopt.search(rect, trajectory="hover:0.2", method="guided", budget=0, rows=False)
    six_n = modopt.search(rect, trajectory="hover:0.2", method="guided", budget=60, rows=False)
    assert zero["configurations_considered"] == 60
    assert zero["best_config"] == six_n["best_config"] and zero["best_effort"] == six_n["best_effort"]
    with pytest.raises(ValueError, match=r"must lie in \[0, 1000000000\], got -1"):
        modopt.search(rect, trajectory="hover:0.2", method="guided", budget=-1)


def test_an_experiment_files_relative_paths_are_its_own(tmp_path, monkeypatch):
    (tmp_path / "tee.txt").write_text("###\n.#.\n")
    path = tmp_path / "exp.json"
    path.write_text(json.dumps({"form": "tee.txt", "trajectory": "hover:0.1", "search": {"method": "exhaustive"}}))
    monkeypatch.chdir("/")
    e = modopt.Experiment.from_file(str(path))
    assert e.to_dict()["form"] == str(tmp_path / "tee.txt")
    assert e.to_dict()["trajectory"] == "hover:0.1"
    assert e.search(rows=False)["best_config"] is not None


def test_a_dicts_relative_paths_are_taken_when_it_is_made(tmp_path, monkeypatch):
    # They were kept relative, so that a later chdir changed which form the experiment searched.
    for name, picture in (("a", "###\n.#.\n"), ("b", "#####\n")):
        (tmp_path / name).mkdir()
        (tmp_path / name / "f.txt").write_text(picture)
    monkeypatch.chdir(tmp_path / "a")
    e = modopt.Experiment({"form": "f.txt", "trajectory": "hover:0.1", "search": {"method": "exhaustive"}})
    assert e.to_dict()["form"] == str(tmp_path / "a" / "f.txt")
    assert modopt.Experiment({"form": "rect:2x3"}).to_dict()["form"] == "rect:2x3"  # a spec is no path
    monkeypatch.chdir(tmp_path / "b")
    assert len(e.search()["rows"]) == 2**4  # a's 4 modules, not b's 5
    assert e.to_dict()["form"] == str(tmp_path / "a" / "f.txt")


def test_a_payload_list_is_a_list_of_dicts_in_to_dict(tmp_path):
    # to_dict() gave a payload list as its JSON text, where --print-experiment gives the list.
    payload = [{"mass_kg": 0.02, "cell": [0, 0]}, {"mass_kg": 0.01, "position_m": [0.1, 0.05, 0.0]}]
    e = modopt.Experiment({"form": "rect:2x3", "trajectory": "hover:0.1", "payload": payload})
    assert e.to_dict()["payload"] == payload
    assert modopt.Experiment(e.to_dict()).to_dict() == e.to_dict()
    (tmp_path / "e.json").write_text(json.dumps(e.to_dict()))
    exe = os.environ["MODOPT_CLI"]
    printed = subprocess.run([exe, "search", "--experiment", str(tmp_path / "e.json"), "--print-experiment"],
                             capture_output=True, text=True, check=True).stdout
    assert json.loads(printed)["payload"] == e.to_dict()["payload"]
    # A payload file stays its path.
    (tmp_path / "p.json").write_text(json.dumps(payload))
    assert modopt.Experiment({"payload": str(tmp_path / "p.json")}).to_dict()["payload"] == str(tmp_path / "p.json")
