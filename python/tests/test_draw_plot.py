"""modopt.draw equals `modopt draw` (the same SVG for the same options), and modopt.plot draws the
same glyphs as the SVG and the series of a flight, into figures that save to PNG and PDF."""
import json
import re

import matplotlib
import numpy as np
import pytest

import modopt
import modopt.plot
from conftest import PAPER_FORMS, form_path

matplotlib.use("Agg")


def cli_svg(cli, *args):
    return cli("draw", *args)["svg"]


@pytest.mark.parametrize("name", PAPER_FORMS)
def test_draw_equals_the_command_line(cli, name):
    s = modopt.Structure(form_path(name))
    bits = ("01" * s.n)[: s.n]
    assert modopt.draw(s) == cli_svg(cli, "--form", form_path(name))
    assert modopt.draw(form_path(name), bits, subgroups=True, cage_px=30, axes=False) == cli_svg(
        cli, "--form", form_path(name), "--config", bits, "--subgroups", "--cage-px", "30", "--no-axes")
    assert modopt.draw(s, [int(b) for b in bits]) == cli_svg(cli, "--form", form_path(name), "--config", bits)


def test_draw_of_a_loaded_structure_equals_the_command_line(cli):
    """`draw --payload` draws what modopt.draw draws of the loaded structure: S at its centre of mass."""
    payload = [{"mass_kg": 0.02, "cell": [1, 0]}, {"mass_kg": 0.01, "position_m": [0.05, -0.02, 0]}]
    loaded = modopt.Structure("rect:2x3", payload=payload)
    svg = cli_svg(cli, "--form", "rect:2x3", "--config", "001100", "--subgroups", "--payload", json.dumps(payload))
    assert svg == modopt.draw(loaded, "001100", subgroups=True)
    assert svg != modopt.draw(modopt.Structure("rect:2x3"), "001100", subgroups=True)


def test_draw_without_axes_has_none_and_bad_input_is_refused():
    s = modopt.Structure(modopt.load_form("rect:2x5"))
    assert 'class="axis' in modopt.draw(s) and 'class="axis' not in modopt.draw(s, axes=False)
    with pytest.raises(ValueError, match="bits"):
        modopt.draw(s, "0101")
    with pytest.raises(ValueError, match="cage size"):
        modopt.draw(s, cage_px=1)


def tilt_directions(svg):
    """{module: 'along-x' | 'along-y'} read from the SVG's force planes."""
    return {int(i): d for d, i in re.findall(r'class="force-plane (along-[xy])" data-index="(\d+)"', svg)}


@pytest.mark.parametrize("name", PAPER_FORMS)
def test_structure_plot_has_the_glyphs_of_the_svg(name):
    s = modopt.Structure(form_path(name))
    bits = ("011" * s.n)[: s.n]
    fig = matplotlib.figure.Figure()
    ax = modopt.plot.structure(fig.add_subplot(), s, bits, axes=True)
    cages = [p for p in ax.patches if isinstance(p, matplotlib.patches.Rectangle)]
    assert len(cages) == s.n
    centres = np.array([[c.get_x() + c.get_width() / 2, c.get_y() + c.get_height() / 2] for c in cages])
    np.testing.assert_allclose(centres, np.asarray(s.positions)[:, :2] / s.spacing_m, atol=1e-12)
    arrows = {p.get_gid(): p for p in ax.patches if (p.get_gid() or "").startswith("tilt ")}
    expected = tilt_directions(modopt.draw(s, bits))
    for i in range(s.n):
        (x0, y0), (x1, y1) = arrows[f"tilt {i}"]._posA_posB
        assert ("along-x" if abs(x1 - x0) > abs(y1 - y0) else "along-y") == expected[i], i
        assert matplotlib.colors.to_hex(cages[i].get_facecolor()[:3]) == modopt.plot.COLOURS[int(bits[i])]


def test_structure_plot_refuses_a_wrong_configuration():
    s = modopt.Structure(modopt.load_form("rect:2x5"))
    with pytest.raises(ValueError, match="10 bits"):
        modopt.plot.structure(matplotlib.figure.Figure().add_subplot(), s, "012")


def test_flight_plots_the_series_and_saves_png_and_pdf(tmp_path):
    s = modopt.Structure(modopt.load_form("rect:2x5"))
    run = modopt.simulate(s, "1000110001", trajectory="lissajous")
    fig = modopt.plot.flight(run)
    ax_xy, ax_err, ax_roll = fig.axes
    np.testing.assert_array_equal(ax_xy.lines[1].get_xydata(), run["position"][:, :2])
    np.testing.assert_allclose(ax_err.lines[0].get_ydata(),
                               100 * np.linalg.norm(run["position"] - run["position_desired"], axis=1))
    assert len(ax_roll.lines) == s.n
    for i, line in enumerate(ax_roll.lines):
        np.testing.assert_allclose(line.get_ydata(), np.degrees(run["roll"][:, i]))
        assert line.get_color() == modopt.plot.COLOURS[int("1000110001"[i])]
    assert "1000110001" in fig._suptitle.get_text()
    fig.savefig(tmp_path / "f.png", dpi=100)
    fig.savefig(tmp_path / "f.pdf")
    png, pdf = (tmp_path / "f.png").read_bytes(), (tmp_path / "f.pdf").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and pdf[:5] == b"%PDF-"
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert (width, height) == (700, 260)  # figsize (7, 2.6) inches at 100 dpi


def test_flight_refuses_what_is_not_a_run():
    with pytest.raises(ValueError, match="'roll' is missing"):
        modopt.plot.flight({"t": [], "position": [], "position_desired": [], "config": "0"})


def cli_stdout(*args):
    """`modopt ARGS` (no --json): its stdout as bytes and its exit code."""
    import os
    import subprocess

    done = subprocess.run([os.environ["MODOPT_CLI"], *args], capture_output=True, check=False)
    return done.stdout, done.returncode


@pytest.mark.parametrize("name,bits,trajectory", [("rect-2x5.txt", "0100000110", "lissajous:2"),
                                                   ("t-10.txt", "0101010101", "hover:1")])
def test_draw_with_loads_is_the_command_lines_svg(name, bits, trajectory):
    """loads= colours the docks as `modopt draw --loads` does: the same bytes (without a payload)."""
    svg = modopt.draw(form_path(name), bits, loads=trajectory)
    cli, code = cli_stdout("draw", "--form", form_path(name), "--config", bits, "--loads", trajectory)
    assert code == 0 and svg.encode() == cli
    assert 'class="worst-dock"' in svg and svg != modopt.draw(form_path(name), bits)
    assert modopt.draw(modopt.Structure(form_path(name)), bits, loads=trajectory) == svg


def test_draw_with_loads_reads_the_structures_magnets(tmp_path):
    params = {"dock": {"magnet_pull_n": 0.4}}
    (tmp_path / "weak.json").write_text('{"dock": {"magnet_pull_n": 0.4}}')
    s = modopt.Structure(form_path("rect-2x5.txt"), params=params)
    svg = modopt.draw(s, "0100000110", loads="lissajous:2", cage_px=30)
    cli, code = cli_stdout("draw", "--form", form_path("rect-2x5.txt"), "--config", "0100000110", "--loads",
                           "lissajous:2", "--cage-px", "30", "--params", str(tmp_path / "weak.json"))
    assert code == 0 and svg.encode() == cli
    assert svg != modopt.draw(form_path("rect-2x5.txt"), "0100000110", loads="lissajous:2", cage_px=30)


def test_draw_with_loads_of_a_flight_that_fails_warns_and_draws():
    """The command line prints the drawing and exits 1; Python returns it with a RuntimeWarning."""
    with pytest.warns(RuntimeWarning, match="the docks are not coloured"):
        svg = modopt.draw(form_path("rect-2x5.txt"), "0" * 10, loads="lissajous:1")
    cli, code = cli_stdout("draw", "--form", form_path("rect-2x5.txt"), "--config", "0" * 10, "--loads", "lissajous:1")
    assert code == 1 and svg.encode() == cli
    with pytest.raises(ValueError, match="loads needs config"):
        modopt.draw(form_path("rect-2x5.txt"), loads="lissajous:1")
