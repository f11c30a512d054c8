"""A trajectory as a Python callable, tabulated once (modopt.tabulate), and arrays in a search: the
callable flies the built-in trajectory it writes down, and a search over arrays gives the rows of
the same samples read from a CSV file."""
import math

import numpy as np
import pytest

import modopt

A, W, D = np.array([2.0, 1.0, 0.5]), np.array([1.0, 2.0, 1.0]), np.array([math.pi / 2, 0.0, 0.0])


def lissajous(t):
    """The built-in `lissajous` (docs/conventions.md), written out: p, v, a at t."""
    phase = W * t + D
    return A * np.sin(phase) - A * np.sin(D), A * W * np.cos(phase), -A * W**2 * np.sin(phase)


def test_a_tabulated_callable_flies_the_trajectory_it_writes_down(rect):
    builtin = modopt.simulate(rect, "0100000110", trajectory="lissajous")
    tabulated = modopt.simulate(rect, "0100000110", trajectory=(lissajous, 2 * math.pi))
    assert tabulated["outcome"] == builtin["outcome"] == "completed"
    assert tabulated["effort_n_s"] == pytest.approx(builtin["effort_n_s"], rel=1e-8)
    np.testing.assert_allclose(tabulated["position"], builtin["position"], atol=1e-8)


def test_tabulate_samples_at_the_rate_and_refuses_what_it_cannot_use():
    arrays = modopt.tabulate(lissajous, 1.0, rate_hz=400)
    assert arrays["t"].shape == (401,) and arrays["p"].shape == arrays["v"].shape == arrays["a"].shape == (401, 3)
    np.testing.assert_allclose(arrays["p"][200], lissajous(0.5)[0])
    with pytest.raises(ValueError, match="at least 200 Hz"):
        modopt.tabulate(lissajous, 1.0, rate_hz=50)
    with pytest.raises(ValueError, match="positive number of seconds"):
        modopt.tabulate(lissajous, float("nan"))
    with pytest.raises(ValueError, match=r"returns \(p, v, a\)"):
        modopt.tabulate(lambda t: (0, 0), 1.0)
    with pytest.raises(ValueError, match="v must be 3 numbers"):
        modopt.tabulate(lambda t: ([0, 0, t], [0, 0], [0, 0, 0]), 1.0)
    # More samples than a task takes is refused before the function is called once (1e9 s at 1 kHz
    # tried to allocate 7 TiB; 200 s called it 200001 times to be refused by the reader).
    calls = []
    for duration, rate in [(200.0, 1000.0), (1e9, 1000.0), (1.0, 1e308)]:
        with pytest.raises(ValueError, match=f"a sampled task takes at most {modopt._modopt.MAX_TRAJECTORY_SAMPLES}"):
            modopt.tabulate(lambda t: calls.append(t) or lissajous(t), duration, rate_hz=rate)
    assert not calls


def test_a_search_over_arrays_equals_the_search_over_their_csv_file(tmp_path):
    s = modopt.Structure("rect:2x3")
    arrays = modopt.tabulate(lissajous, 0.5, rate_hz=200)
    csv = tmp_path / "samples.csv"
    with open(csv, "w", encoding="utf-8") as f:
        f.write("t,x,y,z,vx,vy,vz,ax,ay,az\n")
        for i, t in enumerate(arrays["t"]):
            f.write(",".join(repr(float(x)) for x in [t, *arrays["p"][i], *arrays["v"][i], *arrays["a"][i]]) + "\n")
    task = dict(method="exhaustive", threads=2)
    from_file = modopt.search(s, trajectory=str(csv), out=tmp_path / "a.csv", **task)
    from_arrays = modopt.search(s, trajectory=arrays, out=tmp_path / "b.csv", **task)
    from_callable = modopt.search(s, trajectory=(lissajous, 0.5, 200), **task)
    bits = lambda r: [(row["bits"], row["outcome"], row["effort_n_s"]) for row in r["rows"]]
    assert bits(from_arrays) == bits(from_file) == bits(from_callable) and len(from_file["rows"]) == 64
    stamp = lambda p: [line for line in open(p, encoding="utf-8") if line.startswith("# task")]
    assert stamp(tmp_path / "a.csv") == stamp(tmp_path / "b.csv")  # samples hashed, not the file's name
    streamed = list(modopt.search(s, trajectory=arrays, rows="iterator", **task))
    assert [(r["bits"], r["effort_n_s"]) for r in streamed] == [(r[0], r[2]) for r in bits(from_file)]


def test_a_structure_takes_a_preset_or_a_parameter_file_by_name(tmp_path):
    paper = modopt.Structure("rect:2x3", "paper")
    assert paper.mass_kg == pytest.approx(6 * 0.33) and paper.params["spacing_m"] == 0.6
    assert modopt.Structure("rect:2x3", "crazyflie-modquad").params == modopt.Structure("rect:2x3").params
    tuned = tmp_path / "tuned.json"
    tuned.write_text('{"mass_kg": 0.05, "controller": {"kp": 12.0}}')
    with pytest.raises(ValueError, match="also sets controller or roll gains"):
        modopt.Structure("rect:2x3", tuned)
    # The same gains as a dict: the same advice, not "unknown parameter" (docs/parameters.md lists both).
    for gains in ({"controller": {"kp": 12.0}}, {"mass_kg": 0.05, "roll": {"kd": 200.0}}):
        with pytest.raises(ValueError, match=r"gains=\{\.\.\.\} and roll_gains"):
            modopt.Structure("rect:2x3", params=gains)
    with pytest.raises(ValueError, match="presets: "):
        modopt.Structure("rect:2x3", "no-such-preset")
