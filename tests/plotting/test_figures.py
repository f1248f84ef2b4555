"""Every PNG the command line and ``fourail reproduce --quick`` write: labelled axes, readable ticks, one style.

Each command is run with reduced settings while `fourail.plotting.save` is
wrapped (`tests.figure_checks.recording_saves`): every figure is drawn with
the Agg renderer and checked, from the text bounding boxes, for x and y
labels with a unit in brackets and for tick labels that do not overlap. The
reproduction is the session's shared one (`quick_reproduction`).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from fourail.cli import main

from ..figure_checks import figure_problems, recording_saves
from ..quick_tables import QUICK_TIMEDOMAIN

FIGURES = [f"fig{i:02d}.png" for i in range(2, 17)]
TITLE = "Figure test case"

TWO_WHEELS = f"""
title = "{TITLE}"
[track]
sleeper_spacing = {{L}}
[[wheels]]
position = 0.0
[[wheels]]
position = {{a2}}
[motion]
speed = 40.0
[roughness]
type = "harmonic"
amplitude = 5e-6
frequency = 500.0
[solver]
harmonics = 20
"""

BANDS = f"""
title = "{TITLE}"
[motion]
speed = 40.0
[solver]
harmonics = 20
[roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
seed = 2
shortest_wavelength = 0.04
"""

SIMULATE = f"""
title = "{TITLE}"
[motion]
speed = 20.0
""" + QUICK_TIMEDOMAIN + "harmonics = 4\n"


@pytest.fixture
def checked():
    with pytest.MonkeyPatch.context() as mp, recording_saves(mp) as found:
        yield found


def _case(tmp_path, text: str, name: str = "case.toml") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def _assert_clean(found, names):
    assert set(names) <= set(found), f"not drawn: {sorted(set(names) - set(found))}"
    bad = {n: found[n] for n in names if found[n]}
    assert not bad, bad


def _titled(found, names):
    for n in names:
        assert any(TITLE in t for t in found.texts[n]), (n, found.texts[n])


# -- every PNG of every command ---------------------------------------------------------
def test_reproduce_figures(quick_reproduction):
    folder, found = quick_reproduction
    _assert_clean(found, FIGURES)
    # fig11 says why 20 m/s is missing; marks are named in legends, not written on the curves
    assert any("20 m/s not drawn" in t for t in found.texts["fig11.png"])
    assert any("excitation 2000 Hz" in t for t in found.texts["fig08.png"])
    assert any("mid-span" in t for t in found.texts["fig11.png"])


@pytest.mark.parametrize("L, a2", [(0.6, -1.2), (0.65, -1.3)])
def test_run_figures(tmp_path, checked, capsys, L, a2):
    """Two wheels two bays apart have coinciding histories; any sleeper spacing gives readable L/k ticks."""
    case = _case(tmp_path, TWO_WHEELS.format(L=L, a2=a2))
    assert main(["run", case, "--out", str(tmp_path / "out")]) == 0
    names = ["force_spectrum.png", "position_history.png", "equivalent_roughness.png"]
    _assert_clean(checked, names)
    _titled(checked, names)


def test_run_default_case_figures(tmp_path, checked):
    assert main(["run", "--out", str(tmp_path / "out")]) == 0
    _assert_clean(checked, ["force_spectrum.png", "position_history.png", "equivalent_roughness.png"])


def test_sweep_figures(tmp_path, checked, capsys):
    case = _case(tmp_path, TWO_WHEELS.format(L=0.6, a2=-1.5))
    assert main(["sweep", case, "--points", "6", "--fmax", "1000", "--no-progress", "--out",
                 str(tmp_path / "one")]) == 0
    names = ["sweep_wheel0.png", "sweep_wheel1.png"]
    _assert_clean(checked, names)
    _titled(checked, names)
    text = " ".join(checked.texts["sweep_wheel0.png"])
    assert "40 m/s" in text and "10 µm" in text and " um" not in text


def test_bands_figures(tmp_path, checked, capsys):
    assert main(["bands", _case(tmp_path, BANDS), "--out", str(tmp_path / "out")]) == 0
    names = ["force_bands.png", "effective_roughness.png"]
    _assert_clean(checked, names)
    _titled(checked, names)


def test_receptance_stationary_figure(tmp_path, checked, capsys):
    case = _case(tmp_path, TWO_WHEELS.format(L=0.6, a2=-1.5))
    assert main(["receptance", case, "--fmin", "50", "--fmax", "2000", "--points", "30",
                 "--plot", str(tmp_path / "stationary.png")]) == 0
    assert (tmp_path / "stationary.png").read_bytes()[:4] == b"\x89PNG"
    _assert_clean(checked, ["receptance.png"])  # drawn as receptance.png, written as the --plot file
    _titled(checked, ["receptance.png"])


def test_receptance_moving_figure(tmp_path, checked, capsys):
    case = _case(tmp_path, TWO_WHEELS.format(L=0.6, a2=-1.5))
    assert main(["receptance", case, "--speed", "40", "--orders=-2:2", "--fmin", "100", "--fmax", "1500",
                 "--points", "12", "--out", str(tmp_path / "moving.png")]) == 0
    assert (tmp_path / "moving.png").read_bytes()[:4] == b"\x89PNG"
    _assert_clean(checked, ["receptance.png"])
    _titled(checked, ["receptance.png"])
    assert "$r_{-2}$" in checked.texts["receptance.png"]


def test_simulate_figure(tmp_path, checked, capsys):
    out = tmp_path / "out"
    assert main(["simulate", _case(tmp_path, SIMULATE), "--out", str(out)]) == 0
    assert (out / "contact_force.png").read_bytes()[:4] == b"\x89PNG"
    _assert_clean(checked, ["contact_force.png"])
    _titled(checked, ["contact_force.png"])


# -- the style's rules, on the plot functions ---------------------------------------------
def test_force_spectrum_is_drawn_as_stems(harmonic_result):
    from fourail import plotting

    ax = plotting.plot_force_spectrum(harmonic_result)
    assert ax.collections, "stems (vertical lines) expected"
    for line in ax.get_lines():
        assert line.get_linestyle() == "None"  # markers only: components are never joined
    f, a, _ = harmonic_result.spectrum(0)
    assert ax.get_ylim()[0] == pytest.approx(a.max() * 1e-3)  # 60 dB below the largest component
    plotting.pyplot().close(ax.figure)


def test_coinciding_histories_stay_distinct(harmonic_result):
    from fourail import plotting

    ax = plotting.plot_position_history(harmonic_result)
    w1, w2 = [ln for ln in ax.get_lines() if ln.get_label().startswith("wheel")]
    assert (w1.get_linestyle(), w1.get_marker()) != (w2.get_linestyle(), w2.get_marker())
    assert w1.get_color() != w2.get_color()
    plotting.pyplot().close(ax.figure)


def test_force_bands_gap_and_floor():
    """An empty band leaves a gap; a -45 dB numerical-noise band is not drawn and does not stretch the axis."""
    from fourail import plotting

    centres = 10.0 ** (np.array([20, 21, 22, 24, 25, 26]) / 10.0)  # band 23 empty
    levels = [110.0, 112.0, 115.0, 118.0, 114.0, -45.0]
    bands = SimpleNamespace(frequency_hz=tuple(centres), level_db=tuple(levels), speed=40.0, wheel=0)
    ax = plotting.plot_force_bands(bands)
    (line,) = [ln for ln in ax.get_lines() if ln.get_label() == "dynamic force"]
    y = np.asarray(line.get_ydata(), dtype=float)
    assert np.isnan(y).sum() == 1 and np.nanmin(y) == 110.0  # gap at band 23; -45 dB left out
    assert ax.get_ylim()[0] > 100.0
    labels = [t.get_text() for t in ax.get_xticklabels()]
    assert "100" in labels or "250" in labels  # nominal band centres, not decades
    assert not figure_problems(ax.figure)
    plotting.pyplot().close(ax.figure)


def test_receptance_phase_unwrapped_and_math_legend():
    from fourail import plotting

    f = np.geomspace(10.0, 1000.0, 50)
    r = np.exp(-1j * np.linspace(0.0, 4 * np.pi, f.size)) * 1e-9  # phase running through -720 deg
    am, ap = plotting.plot_receptance(f, {"r_-2": r}, ylabel="Moving-load receptance |r_m| [m/N]")
    phase = ap.get_lines()[0].get_ydata()
    assert np.max(np.abs(np.diff(phase))) < 30.0 and phase[-1] == pytest.approx(-720.0)
    assert [t.get_text() for t in am.get_legend().get_texts()] == ["$r_{-2}$"]
    assert am.get_ylabel().startswith("Moving-load receptance")
    plotting.pyplot().close(am.figure)
