"""The figure checks catch what they should, and the style's rules on the plot functions.

The checks of `tests.figure_checks` are tried on figures made wrong on
purpose (no title, a legend entry with nothing drawn, a line hidden under
another); the style's rules on small duck-typed results: glyphs no font
draws left out, the ends of every run of bands labelled, the growth-rate
axis cut at a stated floor, every rail point a panel, the omitted bands and
the roughness's cut-off marked.
"""

from __future__ import annotations

import warnings
from types import SimpleNamespace

import numpy as np
import pytest

from fourail import plotting
from fourail.plotting._style import drawable

from ..figure_checks import figure_problems, figure_texts, missing_series


def _close(ax):
    plotting.pyplot().close(np.ravel(ax)[0].figure)


def _axes(title="A case"):
    ax = plotting.new_axes()
    ax.set_title(title)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [N]")
    return ax


# -- the checks -------------------------------------------------------------------------
def test_a_figure_without_a_title_is_reported():
    ax = _axes(title="")
    ax.plot([0, 1], [0, 1])
    assert "the figure has no title" in figure_problems(ax.figure)
    _close(ax)


def test_two_lines_identical_in_the_same_style_are_reported_as_hidden():
    ax = _axes()
    x = np.linspace(0.0, 1.0, 50)
    ax.plot(x, np.sin(x), "b-", label="wheel 0")
    ax.plot(x, np.sin(x) + 1e-12, "b-", label="wheel 1")
    ax.legend()
    problems = figure_problems(ax.figure)
    assert any("'wheel 0' is hidden under 'wheel 1'" in p for p in problems), problems
    _close(ax)


def test_a_solid_line_over_a_thinner_one_hides_it_whatever_its_colour():
    ax = _axes()
    x = np.linspace(0.0, 1.0, 50)
    ax.plot(x, x, color="C0", lw=1.0, label="a")
    ax.plot(x, x, color="C1", lw=2.0, label="b")
    assert any("'a' is hidden under 'b'" in p for p in figure_problems(ax.figure))
    _close(ax)


def test_coinciding_curves_in_the_project_style_stay_visible():
    """Different dashes, or staggered markers, leave the lower curve visible: not reported."""
    from fourail.plotting._style import curve_style

    ax = _axes()
    x = np.linspace(0.0, 1.0, 60)
    ax.plot(x, x, markevery=(0, 10), label="wheel 0", **curve_style(0))
    ax.plot(x, x, markevery=(5, 10), label="wheel 1", **curve_style(1))
    ax.legend()
    assert not figure_problems(ax.figure)
    _close(ax)


def test_a_legend_entry_with_nothing_in_view_is_reported():
    ax = _axes()
    ax.plot([0, 1], [0, 1], label="30 m/s")
    ax.plot([0, 1], [np.nan, np.nan], label="60 m/s")
    ax.legend()
    problems = figure_problems(ax.figure)
    assert any("'60 m/s' has nothing in view" in p for p in problems), problems
    _close(ax)


def test_missing_series_reads_wrapped_texts():
    assert missing_series(["freight: 1 pass\nof 2 axles", "wheel 0"], ["freight: 1 pass of 2 axles", "wheel 0",
                                                                       "wheel 1"]) == ["wheel 1"]


# -- the style's rules ------------------------------------------------------------------
def test_glyphs_no_font_draws_are_left_out_and_the_rest_kept():
    assert drawable("Bogie 🚆 on ISO 3095") == "Bogie on ISO 3095"
    assert drawable("10 µm, ±1 s.d., λ_min → 4 cm") == "10 µm, ±1 s.d., λ_min → 4 cm"
    assert drawable("$r_{-2}$ 🚆") == "$r_{-2}$"
    ax = plotting.new_axes()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # matplotlib's "Glyph ... missing from font(s)"
        plotting.plot_sweep([SimpleNamespace(speed=40.0, frequency_hz=np.array([100.0, 200.0]), amplitude=1e-5,
                                             level_db_rms=lambda w, total=False: np.array([90.0, 91.0]))],
                            ax=ax, title="Track 🚆 A")
        ax.figure.canvas.draw()
    assert ax.get_title().startswith("Track A\n")
    assert any(t.startswith("Track A") for t in figure_texts(ax.figure))  # the legend heading too
    _close(ax)


def test_the_ends_of_every_run_of_bands_are_labelled():
    """63 cm alone, a gap, then 40 ... 2.5 cm: 63 and 40 are labelled, not only every third band."""
    lam = 10.0 ** (-np.array([2] + list(range(4, 17))) / 10.0)
    eff = SimpleNamespace(wavelength_m=lam, level_db=20.0 - np.arange(lam.size), actual_db=np.full(lam.size, np.nan),
                          equivalent_db=np.full(lam.size, np.nan), speed=40.0, wheel=0, wheel_position=0.0,
                          omitted=(10.0 ** (-0.3),))
    ax = plotting.plot_effective_roughness(eff, title="A case")
    labels = [t.get_text() for t in ax.get_xticklabels()]
    assert "63" in labels and "40" in labels and "25" in labels
    assert not figure_problems(ax.figure)
    assert "band without a roughness line" in figure_texts(ax.figure)  # the 50 cm band shaded and named
    _close(ax)


def test_growth_rates_are_cut_at_a_stated_floor():
    lam = np.geomspace(0.03, 3.0, 40)
    rate = np.where(lam > 0.5, 8.0, -210.0 * (lam < 0.05) - 5.0)
    rates = SimpleNamespace(wavelength_m=lam, rate_db_per_million_passes=rate, moving_roughness={},
                            traffic=(SimpleNamespace(label="freight", passes=2.0, speed=30.0, axles=4),))
    ax = plotting.plot_growth_rates(rates, title="A case")
    bottom, top = ax.get_ylim()
    assert bottom == pytest.approx(-35.0) and 8.0 < top < 12.0  # 4 x 8 dB, to the next 5 dB
    texts = figure_texts(ax.figure)
    below = int(np.count_nonzero(rate < -35.0))
    assert any(f"{below} of the 40 patterns below -35 dB" in " ".join(t.split()) for t in texts), texts
    assert not missing_series(texts, ["freight: 2 passes of 4 axles at 30 m/s", "A case"])
    assert not figure_problems(ax.figure)
    _close(ax)


def test_passby_figures_draw_every_point_and_mark_the_cut_off():
    t = np.linspace(-0.1, 0.1, 201)
    pulse = np.exp(-(t / 0.01) ** 2)
    pb = SimpleNamespace(time_s=t, speed=40.0, rail_x_m=np.array([0.0, 0.3]), sleeper_x_m=np.array([0.0, 0.6]),
                         sleeper_index=np.array([0, 1]), rail_displacement=[1e-3 * pulse, 1.1e-3 * pulse],
                         pad_force=[4e4 * pulse, 4.1e4 * pulse], static_pad_force=np.array([3.9e4, 3.9e4]),
                         passage_times=lambda x: np.array([x / 40.0]), band_hz=np.array([100.0, 125.0, 160.0]),
                         band_levels=lambda what, j: np.array([80.0, 82.0, 70.0]) + j,
                         shortest_wavelength_m=0.25)
    axes = plotting.plot_passby_history(pb, "rail_displacement", index=None, title="A case")
    assert len(axes) == 2
    assert not missing_series(figure_texts(axes[0].figure), ["rail at x = 0 m", "rail at x = 0.3 m", "A case"])
    assert not figure_problems(axes[0].figure)
    _close(axes)
    axes = plotting.plot_passby_history(pb, "pad_force", index=None, title="A case")
    assert not missing_series(figure_texts(axes[0].figure), ["sleeper j = 0", "sleeper j = 1", "static peak"])
    _close(axes)
    ax = plotting.plot_passby_bands(pb, title="A case")
    assert not missing_series(figure_texts(ax.figure), ["cut-off c/λ_min = 160 Hz (λ_min 25 cm)"])
    assert not figure_problems(ax.figure)
    _close(ax)


def test_force_bands_shade_the_empty_bands():
    centres = 10.0 ** (np.array([20, 21, 22, 24, 25]) / 10.0)
    bands = SimpleNamespace(frequency_hz=tuple(centres), level_db=(110.0, 112.0, 115.0, 118.0, 114.0), speed=40.0,
                            wheel=0, omitted=((10.0 ** 2.3, "empty", None),))
    ax = plotting.plot_force_bands(bands, title="A case", shortest_wavelength=0.125)
    texts = figure_texts(ax.figure)
    assert not missing_series(texts, ["no component in the band", "cut-off c/λ_min = 320 Hz", "A case"])
    assert len([p for p in ax.patches if p.get_gid() == "fourail-omitted"]) == 1
    assert not figure_problems(ax.figure)
    _close(ax)
