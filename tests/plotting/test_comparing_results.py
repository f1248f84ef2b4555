"""Two results drawn on one Axes can be told apart: own labels, next curve style, shared marks drawn once.

Each test draws two results (or the same one twice, under two names) on
one Axes through the public ``plot`` methods and reads the Axes back: the
legend texts, the styles of the data curves, and how many sleeper marks,
limit lines and legend entries of the shared marks there are.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.plotting import pyplot
from fourail.plotting._style import CURVE_GID, SLEEPER_GID


def _legend(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def _curves(ax) -> list:
    return [ln for ln in ax.get_lines() if ln.get_gid() == CURVE_GID]


def _styles_differ(a, b) -> bool:
    return a.get_color() != b.get_color() and (a.get_linestyle(), a.get_marker()) != (b.get_linestyle(),
                                                                                        b.get_marker())


@pytest.fixture(scope="module")
def two_decay_rates():
    """The paper track and the same track with a pad 4 times stiffer, 400-1000 Hz, 4 frequencies per band."""
    from fourail.track_response.decay import track_decay_rates

    soft = fourail.paper_track()
    pad = dataclasses.replace(soft.support.pad, stiffness=4.0 * soft.support.pad.stiffness)
    stiff = dataclasses.replace(soft, support=dataclasses.replace(soft.support, pad=pad))
    opts = dict(fmin=400.0, fmax=1000.0, frequencies_per_band=4)
    return track_decay_rates(soft, **opts), track_decay_rates(stiff, **opts)


def test_two_decay_rates_are_labelled_and_the_limits_drawn_once(two_decay_rates):
    """The stiffer pad decays differently: both curves are in the legend by name, ISO 3095 and DR_min once."""
    a, b = two_decay_rates
    assert not np.allclose(a.decay_rate_db_per_m, b.decay_rate_db_per_m, rtol=0.05)  # two different tracks
    ax = a.plot(label="soft pad")
    b.plot(ax=ax, label="stiff pad", lw=2.5)
    texts = _legend(ax)
    assert "soft pad" in texts and "stiff pad" in texts
    assert "soft pad: propagating Floquet wave" in texts and "stiff pad: propagating Floquet wave" in texts
    assert texts.count("ISO 3095 minimum (vertical)") == 1 and texts.count("DR_min = 4.343/x_max") == 1
    assert sum(1 for ln in ax.get_lines() if ln.get_gid() == "fourail-decay-minimum") == 1
    first, second = _curves(ax)
    assert _styles_differ(first, second)
    assert second.get_linewidth() == 2.5  # styling keywords reach the curve
    np.testing.assert_allclose(second.get_ydata(), b.decay_rate_db_per_m)
    assert [t.get_text() for t in ax.get_xticklabels()] == ["400", "500", "630", "800", "1000"]
    pyplot().close(ax.figure)


def test_a_second_history_takes_the_next_style_and_sleepers_are_marked_once(default_result, harmonic_result):
    """Two results' force position-histories: new colour, sleepers and their legend entry once."""
    ax = default_result.plot(kind="history", label="smooth rail")
    default_result.plot(kind="history", ax=ax, label="again", dynamic_only=True)
    first, second = _curves(ax)
    assert _styles_differ(first, second)
    texts = _legend(ax)
    assert texts.count("sleeper") == 1 and "smooth rail" in texts and "again" in texts
    marks = [ln for ln in ax.get_lines() if ln.get_gid() == SLEEPER_GID]
    assert sum(len(m.get_xdata()) for m in marks) == 2  # x = 0 and L, each once
    harmonic_result.plot(kind="history", ax=ax, label="harmonic", bays=2)  # two wheels, two bays
    texts = _legend(ax)
    assert "harmonic, wheel 0" in texts and "harmonic, wheel 1" in texts and texts.count("sleeper") == 1
    xs = np.concatenate([m.get_xdata() for m in ax.get_lines() if m.get_gid() == SLEEPER_GID])
    np.testing.assert_allclose(np.sort(xs), [0.0, 0.6, 1.2])  # the third sleeper added, none repeated
    assert ax.get_xlim()[1] > 1.2
    assert len({ln.get_color() for ln in _curves(ax)}) == 4
    pyplot().close(ax.figure)


def test_second_force_spectrum_and_equivalent_roughness_take_the_next_style(default_result):
    ax = default_result.plot(kind="spectrum", label="a")
    default_result.plot(kind="spectrum", ax=ax, label="b")
    assert _legend(ax) == ["a", "b"] and _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)
    ax = default_result.plot(kind="equivalent_roughness", label="a")
    default_result.plot(kind="equivalent_roughness", ax=ax, label="b")
    assert _legend(ax) == ["a", "b"] and _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)


def test_contact_force_title_comes_from_the_data():
    """No model is named unless the caller names it; ``what`` replaces the panel title."""
    from fourail.plotting.timedomain import plot_contact_force

    x = np.linspace(0.0, 1.2, 50)
    ax = plot_contact_force([x], [1e5 + 1e3 * np.sin(x)], ["Fourier series"], sleeper_spacing=0.6, speed=40.0)
    assert ax.get_title() == "Wheel/rail contact force, 40 m/s"
    plot_contact_force([x], [1e5 + 2e3 * np.sin(x)], ["other"], ax=ax, sleeper_spacing=0.6, speed=40.0,
                       what="Two models compared", title="Case A")
    assert ax.get_title() == "Case A\nTwo models compared"
    assert _legend(ax) == ["Fourier series", "other", "sleeper"]  # the marks after the results
    assert _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)


def test_left_edge_sleeper_with_rounding_error_is_marked():
    from fourail.plotting import mark_sleepers, new_axes

    ax = new_axes()
    mark_sleepers(ax, 3 * 0.6, 3 * 0.6 + 1.2, 0.6)  # 3 * 0.6 == 1.7999999999999998
    (marks,) = [ln for ln in ax.get_lines() if ln.get_gid() == SLEEPER_GID]
    np.testing.assert_allclose(marks.get_xdata(), [1.8, 2.4, 3.0])
    pyplot().close(ax.figure)


def test_iso3095_legend_label_is_its_short_name_and_the_layout_holds(tmp_path):
    """The legend names the preset briefly (the full source stays in the data) and the axes keep their width."""
    import warnings

    from fourail.roughness import RoughnessSpectrum, load_spectrum_preset

    iso = load_spectrum_preset("iso3095")
    assert iso.name == "ISO 3095:2013 limit" and "EN 15610:2009 Annex B" in iso.source
    ax = iso.plot()
    assert _legend(ax) == ["ISO 3095:2013 limit"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # "constrained_layout not applied because axes sizes collapsed"
        ax.figure.canvas.draw()
    assert ax.get_position().width > 0.5
    pyplot().close(ax.figure)
    path = iso.to_csv(tmp_path / "iso.csv")
    back = RoughnessSpectrum.from_csv(path)
    assert (back.name, back.source) == (iso.name, iso.source)
    unnamed = RoughnessSpectrum(iso.wavelength_m, iso.level_db, iso.source)
    ax = unnamed.plot()
    (label,) = _legend(ax)
    assert len(label) <= 41 and iso.source.startswith(label.rstrip("…"))
    pyplot().close(ax.figure)


def test_force_bands_take_a_label_and_the_next_style():
    """``label=`` used to collide with the fixed label (TypeError); two cases now get two entries."""
    from types import SimpleNamespace

    from fourail import plotting

    centres = 10.0 ** (np.array([20, 21, 22]) / 10.0)
    a = SimpleNamespace(frequency_hz=tuple(centres), level_db=(110.0, 112.0, 115.0), speed=40.0, wheel=0)
    b = SimpleNamespace(frequency_hz=tuple(centres), level_db=(100.0, 102.0, 105.0), speed=80.0, wheel=0)
    ax = plotting.plot_force_bands(a, label="40 m/s")
    plotting.plot_force_bands(b, ax=ax, label="80 m/s")
    assert _legend(ax) == ["40 m/s", "80 m/s"] and _styles_differ(*_curves(ax))
    stats = SimpleNamespace(frequency_hz=tuple(centres), levels_db=None, mean_db=(105.0, 107.0, 110.0),
                            std_db=(1.0, 1.5, 1.0), realisations=4, speed=60.0, wheel=0)
    plotting.plot_force_bands(stats, ax=ax, label="60 m/s")  # error bars: one curve, its caps not counted
    assert _legend(ax)[2] == "60 m/s: mean ± 1 s.d. of 4 realisations"
    assert len(_curves(ax)) == 3 and len({ln.get_color() for ln in _curves(ax)}) == 3
    pyplot().close(ax.figure)


def test_other_plot_functions_name_the_result_and_continue_the_styles():
    """Sweeps, growth rates and spectra, receptances, roughness spectra: named by ``label``, next style."""
    from types import SimpleNamespace

    from fourail import plotting

    f = np.geomspace(100.0, 1000.0, 20)
    sw = SimpleNamespace(speed=40.0, frequency_hz=f, amplitude=1e-5, level_db_rms=lambda w, total=False: 0 * f + 90)
    ax = plotting.plot_sweep([sw], label="soft")
    plotting.plot_sweep([sw], ax=ax, label="stiff")
    assert _legend(ax) == ["soft, 40 m/s", "stiff, 40 m/s"] and _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)

    lam = np.array([0.1, 0.05, 0.02])
    rates = SimpleNamespace(wavelength_m=lam, rate_db_per_million_passes=np.array([1.0, 2.0, -1.0]),
                            moving_roughness={})
    ax = plotting.plot_growth_rates(rates, label="A")
    plotting.plot_growth_rates(rates, ax=ax, label="B")
    assert _legend(ax) == ["A: moving wheels (eigenvalues)", "B: moving wheels (eigenvalues)"]
    assert _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)

    am, _ = plotting.plot_receptance(f, {"a": 1e-9 / f})
    plotting.plot_receptance(f, {"b": 2e-9 / f}, ax=(am, _))
    assert _styles_differ(*_curves(am))
    pyplot().close(am.figure)

    from fourail.roughness import load_spectrum_preset

    iso = load_spectrum_preset("iso3095")
    ax = iso.plot(label="rail A")
    iso.plot(ax=ax, label="rail B")
    assert _legend(ax) == ["rail A", "rail B"] and _styles_differ(*_curves(ax))
    pyplot().close(ax.figure)


def test_passby_histories_and_effective_roughness_are_named_and_passages_marked_once():
    from types import SimpleNamespace

    from fourail import plotting

    t = np.linspace(0.0, 0.1, 101)

    def passby(scale):
        return SimpleNamespace(time_s=t, rail_x_m=np.array([0.3]), sleeper_x_m=np.array([0.0]),
                               rail_displacement=[scale * 1e-3 * np.exp(-((t - 0.05) / 0.01) ** 2)],
                               passage_times=lambda x: np.array([0.05]), band_hz=np.array([100.0, 125.0]),
                               band_levels=lambda what, j: np.array([80.0, 82.0]) * scale)

    ax = plotting.plot_passby_history(passby(1.0), label="paper pads")
    plotting.plot_passby_history(passby(1.5), ax=ax, label="soft pads")
    assert _legend(ax) == ["paper pads", "soft pads"] and _styles_differ(*_curves(ax))
    assert sum(1 for ln in ax.get_lines() if ln.get_gid() == "fourail-passage") == 1  # same passage: one line
    pyplot().close(ax.figure)
    ax = plotting.plot_passby_bands(passby(1.0), label="A")
    plotting.plot_passby_bands(passby(1.1), ax=ax, label="B")
    assert _legend(ax) == ["A: rail at x = 0.3 m", "A: sleeper at 0 m", "B: rail at x = 0.3 m", "B: sleeper at 0 m"]
    assert len({ln.get_color() for ln in _curves(ax)}) == 4
    pyplot().close(ax.figure)

    lam = 10.0 ** (np.array([-10, -11, -12]) / 10.0)
    eff = SimpleNamespace(wavelength_m=lam, level_db=np.array([5.0, 4.0, 3.0]), actual_db=np.array([4.0, 3.0, 2.0]),
                          equivalent_db=np.full(3, np.nan), speed=40.0, wheel=0, wheel_position=0.0)
    ax = plotting.plot_effective_roughness(eff, label="40 m/s")
    plotting.plot_effective_roughness(eff, ax=ax, label="again")
    texts = _legend(ax)
    assert texts == ["40 m/s: total effective roughness", "40 m/s: actual roughness",
                     "again: total effective roughness", "again: actual roughness"]
    assert len({ln.get_color() for ln in _curves(ax)}) == 4
    pyplot().close(ax.figure)
