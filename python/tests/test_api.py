"""Shapes, dtypes, views and errors as documented."""
import numpy as np
import pytest

import modopt
from conftest import form_path


def test_form():
    f = modopt.load_form(form_path("rect-2x5.txt"))
    assert f.n == 10 and f.cells.shape == (10, 2) and f.cells.dtype == np.int32
    assert not f.cells.flags.writeable
    assert modopt.load_form("corner:3").n == 3 and f.name


def test_a_forms_spacing_is_held_to_its_range_when_read(tmp_path):
    picture = tmp_path / "sp.txt"
    picture.write_text("name: sp\nspacing_m: 0.005\n###\n")
    with pytest.raises(ValueError, match=r"form 'sp': its spacing_m must lie in \[0.01, 10\], got 0.005"):
        modopt.load_form(picture)
    picture.write_text("spacing_m: 10\n###\n")
    assert modopt.load_form(picture).n == 3


def test_structure(rect):
    assert rect.positions.shape == (10, 3) and rect.positions.dtype == np.float64
    np.testing.assert_allclose(rect.positions.mean(axis=0), 0, atol=1e-15)
    assert rect.inertia.shape == (3, 3) and np.allclose(rect.inertia, rect.inertia.T)
    assert rect.mass_kg == pytest.approx(10 * 0.040)
    heavy = modopt.Structure(rect.form, {"mass_kg": 0.05})
    assert heavy.mass_kg == pytest.approx(0.5) and heavy.params["mass_kg"] == 0.05
    # A view keeps its structure alive.
    positions = modopt.Structure("rect:2x5").positions
    assert positions.shape == (10, 3) and np.isfinite(positions).all()


def test_a_forms_spacing_is_in_the_structures_params(tmp_path):
    picture = tmp_path / "pic.txt"
    picture.write_text("spacing_m: 0.2\n##.\n.##\n")
    s = modopt.Structure(str(picture))
    assert s.spacing_m == 0.2 and s.params["spacing_m"] == 0.2


def test_matrices_and_config_forms(rect):
    bits = "1111100000"
    s = rect.matrix(bits)
    a = rect.allocation_matrix(bits)
    assert s.shape == (6, 30) and a.shape == (6, 20) and s.dtype == a.dtype == np.float64
    np.testing.assert_allclose(np.delete(s, np.arange(0, 30, 3), axis=1), a, atol=1e-15)  # Rz(pi/2) rounding
    as_list = [int(c) for c in bits]
    for config in [as_list, np.array(as_list), np.array(as_list, dtype=np.uint8), np.array(as_list, dtype=bool)]:
        np.testing.assert_array_equal(rect.matrix(config), s)


def test_results_shapes(rect):
    r = modopt.rank(rect, "1111100000")
    assert r["rank"] == 6 and r["singular_values"].shape == (6,) and r["lost_basis"].shape == (0, 6)
    corner = modopt.rank(modopt.Structure("corner:3"), "000")
    assert corner["lost"] == ["cannot produce Fx"] and corner["lost_basis"].shape == (1, 6)
    a = modopt.allocate(rect, "1111100000", np.array([0, 0, 3.924, 0, 0, 0]))
    assert a["forces"].shape == (10, 2) and a["thrust"].shape == (10,) and a["roll"].shape == (10,)
    np.testing.assert_allclose(a["forces"][:, 1], 0.3924)
    run = modopt.simulate(rect, "1111100000", trajectory="hover:0.5")
    steps = run["control_steps"]
    assert steps == 100 and run["t"].shape == (steps,) and run["effort"].shape == (steps,)
    for key, shape in [("position", (steps, 3)), ("position_desired", (steps, 3)), ("attitude", (steps, 4)),
                       ("wrench", (steps, 6)), ("thrust", (steps, 10)), ("roll", (steps, 10))]:
        assert run[key].shape == shape and run[key].dtype == np.float64, key
    assert run["attitude_error"].shape == (steps,)


def test_none_is_lissajous_everywhere(rect):
    """simulate() and loads() read trajectory=None as search() and design() do (both raised TypeError)."""
    none = modopt.simulate(rect, "0100000110", trajectory=None)
    assert none["effort_n_s"] == modopt.simulate(rect, "0100000110")["effort_n_s"]
    loads = modopt.loads(rect, "0100000110", trajectory=None)
    assert loads["simulated_time_s"] == modopt.loads(rect, "0100000110")["simulated_time_s"]


def test_numpy_values_in_an_experiments_payload():
    """Experiment takes numpy numbers and arrays in a payload as Structure does (it raised TypeError)."""
    e = modopt.Experiment({"form": "rect:2x3", "payload": [{"mass_kg": np.float64(0.02), "cell": np.array([1, 0])}]})
    mass = e.to_dict()["payload"][0]
    assert mass["mass_kg"] == 0.02 and list(mass["cell"]) == [1, 0]


@pytest.mark.parametrize("call,message", [
    (lambda s: s.matrix("0101"), "configuration '0101' has 4 bits but the form has 10 modules"),
    (lambda s: s.matrix("01010101x1"), "configuration '01010101x1': bit 8 is 'x', expected 0 or 1"),
    (lambda s: s.matrix([0, 1, 2, 0, 0, 0, 0, 0, 0, 0]), "configuration '0120000000': bit 2 is '2', expected 0 or 1"),
    (lambda s: s.matrix([0.5] * 10), "a configuration is a bit string"),
    (lambda s: modopt.allocate(s, "0" * 10, [1, 2, 3]), "a wrench is 6 numbers"),
    (lambda s: modopt.allocate(s, "0" * 10, [0] * 6, allocator="qp"), "unknown"),
    (lambda s: modopt.simulate(s, "0" * 10, trajectory="nowhere"), "nowhere"),
    (lambda s: modopt.simulate(s, "0" * 10, integrator="euler"), "euler"),
    (lambda s: modopt.simulate(s, "0" * 10, speed=3), 'unknown simulation option "speed"'),
    (lambda s: modopt.search(s, method="greedy"), "greedy"),
    (lambda s: modopt.search(s, resume=True), "resume needs out=FILE"),
    (lambda s: modopt.Structure(s.form, {"mass": 1}), 'unknown parameter "mass"'),
    (lambda s: modopt.Structure(s.form, {"mass_kg": -1}), "mass_kg"),
    (lambda s: modopt.load_form("rect:0x5"), "rect"),
])
def test_bad_input_is_value_error(rect, call, message):
    with pytest.raises(ValueError, match=None) as error:
        call(rect)
    assert message in str(error.value)


def test_search_keywords_are_checked_before_any_row(tmp_path):
    small = modopt.Structure("rect:2x2")
    with pytest.raises(ValueError, match='unknown search option "methd"') as error:
        modopt.search(small, trajectory="hover:0.1", methd="exhaustive")
    assert "method" in str(error.value) and "budget" in str(error.value) and "integrator" in str(error.value)
    with pytest.raises(ValueError, match="overwrite needs out=FILE"):
        modopt.search(small, trajectory="hover:0.1", overwrite=True)
    out = tmp_path / "none.csv"
    for keyword in ("progress", "on_row"):
        with pytest.raises(TypeError, match=keyword + " must be None or a callable, got 5"):
            modopt.search(small, trajectory="hover:0.1", method="exhaustive", out=out, **{keyword: 5})
        assert not out.exists()  # refused before the results file was written


def test_gains_in_designs_module_are_sent_to_design():
    with pytest.raises(ValueError, match=r"pass them to design\(\) as the keywords gains="):
        modopt.design(3, trajectory="hover:0.1", module={"controller": {"kp": 11}})


def test_a_form_says_whether_it_is_ever_fully_actuated(cli):
    for spec in ("line:4", "rect:2x3"):
        form, printed = modopt.load_form(spec), cli("form", "--form", spec)
        assert form.never_fully_actuated == printed["never_fully_actuated"]
        assert form.reason == printed["reason"]
    assert modopt.load_form("line:4").never_fully_actuated and not modopt.load_form("rect:2x3").never_fully_actuated


def test_error_message_equals_the_command_line(cli, rect):
    with pytest.raises(ValueError) as error:
        modopt.rank(rect, "01")
    assert cli("rank", "--form", form_path("rect-2x5.txt"), "--config", "01")["error"]["message"] == str(error.value)


def test_refused_results_file(rect, tmp_path):
    out = tmp_path / "r.csv"
    modopt.search(rect, method="subgroup", out=out, trajectory="hover:0.1")
    with pytest.raises(ValueError):
        modopt.search(rect, method="subgroup", out=out, trajectory="hover:0.1")
    with pytest.raises(ValueError):  # another task's file
        modopt.search(rect, method="subgroup", out=out, trajectory="hover:0.2", resume=True)


def test_margins_and_the_dock_limit():
    small = modopt.Structure("rect:2x3")
    run = modopt.simulate(small, "100001", trajectory="lissajous:2", dock_loads=True)
    assert run["outcome"] == "completed" and 0 < run["peak_rotor_use"] < 1
    assert run["peak_dock_utilisation"] > 0 and run["saturated_rotor_updates"] == 0
    assert modopt.simulate(small, "100001", trajectory="lissajous:2")["peak_dock_utilisation"] is None
    over = modopt.simulate(small, "100001", trajectory="lissajous:2", dock_limit=run["peak_dock_utilisation"] / 2)
    assert over["outcome"] == "dock-overload" and "between cells" in over["reason"]
    found = modopt.search(small, method="exhaustive", trajectory="lissajous:2", dock_limit=1.0)
    assert all("peak_dock_utilisation" in row for row in found["rows"])


def test_payload_as_data():
    # numpy cells and masses are numbers like any other (adversarial finding 5).
    plain = modopt.Structure("rect:2x3", payload=[{"mass_kg": 0.01, "cell": [0, 0]}])
    numpy_cells = modopt.Structure("rect:2x3", payload=[{"mass_kg": np.float64(0.01), "cell": np.array([0, 0])}])
    assert numpy_cells.mass_kg == plain.mass_kg
    np.testing.assert_array_equal(numpy_cells.positions, plain.positions)
    assert modopt.Structure("rect:2x3", payload=[{"mass_kg": 0.01, "cell": (np.int64(0), np.int32(0))}]).mass_kg == \
        plain.mass_kg
    # One mass not in a list is refused as the command line refuses it.
    with pytest.raises(ValueError, match="a payload is a JSON list of masses .*; got an object"):
        modopt.Structure("rect:2x3", payload={"mass_kg": 0.01, "cell": [0, 0]})
