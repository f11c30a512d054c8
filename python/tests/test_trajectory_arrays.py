"""A trajectory given as arrays flies exactly as the same samples given as a CSV file."""
import math

import numpy as np
import pytest

import modopt


def arc(with_derivatives):
    t = np.linspace(0.0, 2.0, 21)
    w = math.pi / 4
    p = np.stack([np.cos(w * t) - 1, np.sin(w * t), 0.1 * t], axis=1)
    d = {"t": t, "p": p, "yaw": 0.2 * t}
    if with_derivatives:
        d["v"] = np.stack([-w * np.sin(w * t), w * np.cos(w * t), 0.1 + 0 * t], axis=1)
        d["a"] = np.stack([-w * w * np.cos(w * t), -w * w * np.sin(w * t), 0 * t], axis=1)
    return d


def write_csv(path, d):
    columns = ["t", "x", "y", "z"] + (["vx", "vy", "vz", "ax", "ay", "az"] if "v" in d else []) + ["yaw"]
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for i in range(len(d["t"])):
            row = [d["t"][i], *d["p"][i]] + ([*d["v"][i], *d["a"][i]] if "v" in d else []) + [d["yaw"][i]]
            f.write(",".join(repr(float(x)) for x in row) + "\n")


@pytest.mark.parametrize("with_derivatives", [False, True])
def test_arrays_fly_exactly_as_the_csv_file(tmp_path, with_derivatives):
    s = modopt.Structure("rect:2x3")
    d = arc(with_derivatives)
    path = tmp_path / "arc.csv"
    write_csv(path, d)
    from_file = modopt.simulate(s, "011010", trajectory=str(path))
    from_arrays = modopt.simulate(s, "011010", trajectory=d)
    assert from_file["outcome"] == "completed"
    assert from_arrays["effort_n_s"] == from_file["effort_n_s"]
    assert np.array_equal(from_arrays["position"], from_file["position"])
    assert np.array_equal(from_arrays["thrust"], from_file["thrust"])
    # Lists work as arrays do.
    lists = {k: v.tolist() for k, v in d.items()}
    assert modopt.simulate(s, "011010", trajectory=lists)["effort_n_s"] == from_file["effort_n_s"]


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(p=d["p"][:, :2]), 'trajectory["p"] must have shape (21, 3), got (21, 2)'),
    (lambda d: d.update(q=d["t"]), "unknown key 'q'"),
    (lambda d: d.pop("p"), 'need "t" and "p"'),
    (lambda d: d.update(a=d["p"]), '"a" needs "v"'),
    (lambda d: d["t"].__setitem__(5, d["t"][4]), "sample k - 2, from 0):7: t = 0.4 is not after t = 0.4"),
    (lambda d: d["p"].__setitem__((3, 1), float("nan")), "nan"),
])
def test_bad_arrays_are_refused_naming_the_problem(change, message):
    d = arc(False)
    change(d)
    with pytest.raises(ValueError, match=None) as error:
        modopt.simulate(modopt.Structure("rect:2x3"), "011010", trajectory=d)
    assert message in str(error.value)


def test_a_payload_given_as_a_list_moves_the_centre_of_mass():
    bare = modopt.Structure("rect:2x3")
    s = modopt.Structure("rect:2x3", payload=[{"mass_kg": 0.06, "cell": (0, 0)}])
    assert s.mass_kg == pytest.approx(bare.mass_kg + 0.06, abs=1e-15)
    c = s.centre_of_mass_offset
    # Cell (0, 0) is at (-0.115, -0.0575) from the centroid of the 3 x 2 cells.
    assert c[0] == pytest.approx(0.06 * -0.115 / s.mass_kg, abs=1e-15)
    assert c[1] == pytest.approx(0.06 * -0.0575 / s.mass_kg, abs=1e-15)
    r = modopt.simulate(s, "011010", trajectory="hover:1")
    assert r["outcome"] == "completed" and r["max_position_error_m"] < 1e-9
    with pytest.raises(ValueError, match=r"payload mass 0: mass_kg must lie in \(0, 1000\], got -1"):
        modopt.Structure("rect:2x3", payload=[{"mass_kg": -1, "cell": (0, 0)}])


def test_an_experiment_takes_the_payload_list_and_searches_as_the_structure_does():
    payload = [{"mass_kg": 0.03, "cell": [0, 0]}, {"mass_kg": 0.01, "position_m": [0.2, 0.06, 0]}]
    e = modopt.Experiment({"form": "rect:2x3", "payload": payload, "trajectory": "hover:0.3",
                           "search": {"method": "exhaustive", "threads": 1}})
    by_experiment = e.search(rows=False)
    by_structure = modopt.search(modopt.Structure("rect:2x3", payload=payload), trajectory="hover:0.3",
                                 method="exhaustive", threads=1, rows=False)
    assert by_experiment["best_effort"] == by_structure["best_effort"]
    unloaded = modopt.search(modopt.Structure("rect:2x3"), trajectory="hover:0.3", method="exhaustive", threads=1,
                             rows=False)
    assert by_experiment["best_effort"] > unloaded["best_effort"]
    assert modopt.Experiment(e.to_dict()).search(rows=False)["best_effort"] == by_experiment["best_effort"]
