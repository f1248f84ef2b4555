"""1/3-octave roughness spectra, the ISO 3095 limit preset, random periodic profiles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourail.bands import REFERENCE_ROUGHNESS, band_centre, band_edges, band_label, band_number, band_numbers, nominal
from fourail.io.csv import read_profile_csv, write_profile_csv
from fourail.roughness.spectrum import (
    RoughnessSpectrum,
    analyse_profile,
    available_spectrum_presets,
    energy_sum,
    load_spectrum_preset,
)
from fourail.roughness.synthesis import realise_profile
from fourail.errors import InputError

# ISO 3095:2013 Figure 2 / EN 15610:2009 Annex B (2007 TSI limit), dB re 1 um.
ISO3095_LABELS_CM = [
    "40", "31.5", "25", "20", "16", "12.5", "10", "8", "6.3", "5", "4",
    "3.15", "2.5", "2", "1.6", "1.25", "1", "0.8", "0.63", "0.5", "0.4", "0.315",
]  # fmt: skip
ISO3095_DB = [
    17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
    -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0,
]  # fmt: skip


# ---------------------------------------------------------------------------
# Bands
# ---------------------------------------------------------------------------


def band_centres(longest: float = 0.4, shortest: float = 0.00315) -> tuple:
    """Exact band centres [m] from `longest` to `shortest`: the EN 15610 range by default."""
    return tuple(np.asarray(band_centre(band_numbers(shortest, longest)))[::-1].tolist())


def test_band_centres_and_edges_follow_the_base_10_formula():
    """Centres 10^(n/10) m for n = -4 ... -25; edges 10^(+-1/20) x centre; contiguous bands."""
    c = np.array(band_centres())
    n = np.arange(-4, -26, -1)
    assert c.size == 22
    assert c == pytest.approx(10.0 ** (n / 10), rel=1e-14)
    short, long_ = band_edges(c)
    assert long_ == pytest.approx(10.0 ** ((n + 0.5) / 10), rel=1e-14)
    assert short == pytest.approx(10.0 ** ((n - 0.5) / 10), rel=1e-14)
    assert short[:-1] == pytest.approx(long_[1:], rel=1e-14)  # no gap, no overlap
    assert long_ / short == pytest.approx(10.0 ** 0.1, rel=1e-14)  # one third of an octave, base 10


def test_nominal_labels_are_those_of_en_15610():
    c = band_centres()
    assert [band_label(w) for w in c] == ISO3095_LABELS_CM
    assert band_label(c[0], "mm") == "400" and band_label(c[-1], "m") == "0.00315"
    # Nominal values map back to the same band and to the exact edges.
    labels = [float(s) / 100 for s in ISO3095_LABELS_CM]
    assert list(band_number(labels)) == list(range(-4, -26, -1))
    assert band_edges(labels)[0] == pytest.approx(band_edges(c)[0], rel=1e-14)
    assert nominal(10**-2.5) == 0.00315
    with pytest.raises(InputError, match="band centre"):
        band_number(0.0036)  # between bands


# ---------------------------------------------------------------------------
# Spectrum object, CSV, energy addition, interpolation
# ---------------------------------------------------------------------------


def test_iso3095_preset_matches_the_tabulated_limit():
    assert "iso3095" in available_spectrum_presets()
    s = load_spectrum_preset("iso3095")
    assert len(s) == 22
    assert list(s.level_db) == ISO3095_DB  # exactly as tabulated, each value
    assert s.labels("cm") == ISO3095_LABELS_CM
    assert np.array(s.wavelength_m) == pytest.approx(10.0 ** (np.arange(-4, -26, -1) / 10), rel=1e-14)
    assert "ISO 3095" in s.source
    with pytest.raises(InputError, match="unknown roughness preset"):
        load_spectrum_preset("nonexistent")


def test_csv_round_trip_keeps_full_precision(tmp_path):
    s = RoughnessSpectrum((0.1, 0.0794328234724281, 0.01 / 3), (1.0 / 3, -2.5, 7.123456789012345), "line one")
    path = tmp_path / "s.csv"
    s.to_csv(path)
    text = path.read_text()
    assert [ln for ln in text.splitlines() if not ln.startswith("#")][0] == "wavelength_m,level_db"
    back = RoughnessSpectrum.from_csv(path)
    assert back == s


def test_csv_rows_are_sorted_long_to_short_and_errors_are_clear(tmp_path):
    p = tmp_path / "a.csv"
    p.write_text("wavelength_m,level_db\n0.01,1\n0.1,2\n")
    s = RoughnessSpectrum.from_csv(p)
    assert s.wavelength_m == (0.1, 0.01) and s.level_db == (2.0, 1.0)
    p.write_text("lambda,L\n0.1,2\n")
    with pytest.raises(InputError, match="header"):
        RoughnessSpectrum.from_csv(p)
    p.write_text("wavelength_m,level_db\n0.1,abc\n")
    with pytest.raises(InputError, match="row 2"):
        RoughnessSpectrum.from_csv(p)
    with pytest.raises(InputError, match="cannot read"):
        RoughnessSpectrum.from_csv(tmp_path / "missing.csv")


def test_spectrum_validation():
    with pytest.raises(InputError, match="decreasing"):
        RoughnessSpectrum((0.01, 0.1), (0.0, 0.0))
    with pytest.raises(InputError, match="equal length"):
        RoughnessSpectrum((0.1, 0.01), (0.0,))
    with pytest.raises(InputError, match="level_db"):
        RoughnessSpectrum((0.1,), (math.nan,))
    with pytest.raises(InputError, match="> 0"):
        RoughnessSpectrum((0.1, -0.01), (0.0, 0.0))


def test_energy_sum_of_wheel_and_rail_roughness():
    """10 log10(10^(L1/10) + 10^(L2/10)) on the common bands; equal levels add 3.01 dB."""
    c = band_centres(0.2, 0.01)
    rail = RoughnessSpectrum(c, tuple(np.linspace(10, -5, len(c))), "rail")
    wheel = RoughnessSpectrum(c[2:], tuple(np.linspace(4, 2, len(c) - 2)), "wheel")
    total = rail.energy_add(wheel)
    assert total.wavelength_m == c[2:]
    ref = 10 * np.log10(10 ** (np.array(rail.level_db[2:]) / 10) + 10 ** (np.array(wheel.level_db) / 10))
    assert np.array(total.level_db) == pytest.approx(ref, abs=1e-12)
    same = energy_sum(rail, rail)
    assert np.array(same.level_db) - np.array(rail.level_db) == pytest.approx(10 * math.log10(2), abs=1e-12)
    # Nominal-valued centres match exact ones.
    labelled = RoughnessSpectrum(tuple(float(nominal(w)) for w in c), rail.level_db)
    assert len(energy_sum(rail, labelled)) == len(c)
    with pytest.raises(InputError, match="no band in common"):
        energy_sum(RoughnessSpectrum((1.0,), (0.0,)), RoughnessSpectrum((0.01,), (0.0,)))


def test_interpolation_onto_bands_is_linear_in_log_wavelength():
    s = RoughnessSpectrum((0.3, 0.03), (10.0, -10.0))  # 20 dB per decade
    bands = s.interpolate()
    assert bands.wavelength_m == pytest.approx(band_centres(0.25, 0.0316))
    expect = 10.0 + 20.0 * np.log10(np.array(bands.wavelength_m) / 0.3)
    assert np.array(bands.level_db) == pytest.approx(expect, abs=1e-12)
    with pytest.raises(InputError, match="range"):
        s.interpolate([0.5])


def test_mean_square_of_a_17_db_band_is_that_of_a_10_um_harmonic():
    """A 10 um amplitude harmonic has z_rms^2 = 50 um^2, i.e. 16.99 dB (the paper's '17 dB')."""
    s = RoughnessSpectrum((0.1,), (10 * math.log10(50.0),))
    assert s.total_mean_square() == pytest.approx(50e-12, rel=1e-14)
    x = np.arange(1000) * 1.2 / 1000
    z = 10e-6 * np.sin(2 * math.pi * x / 0.1)
    band = analyse_profile(x, z, 1.2, band_wavelengths=[0.1])
    assert band.level_db[0] == pytest.approx(16.9897, abs=1e-4)


# ---------------------------------------------------------------------------
# Random periodic profiles
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("bays", [2, 5, 20])
def test_realised_profile_reproduces_the_band_levels(bays):
    """Band levels of the generated profile match the input within 0.5 dB (here to rounding)."""
    s = load_spectrum_preset("iso3095")
    period = bays * 0.6
    x, z = realise_profile(s, period, seed=11)
    assert x[0] == 0.0 and x[1] - x[0] == pytest.approx(period / x.size)
    assert x[-1] < period
    back = analyse_profile(x, z, period)
    assert back.wavelength_m == pytest.approx(s.wavelength_m, rel=1e-14)
    err = np.abs(np.array(back.level_db) - np.array(s.level_db))
    assert np.all(err < 0.5)
    # Amplitudes are deterministic (equal share per line), only phases random:
    # the levels are reproduced to rounding.
    assert np.max(err) < 1e-9


def test_parseval_between_profile_and_spectrum():
    """Mean square of the profile = sum of band mean squares when all energy lies in the bands."""
    s = load_spectrum_preset("iso3095")
    x, z = realise_profile(s, 6.0, seed=5, realisations=3)
    assert z.shape == (3, x.size)
    assert np.mean(z**2, axis=-1) == pytest.approx(s.total_mean_square(), rel=1e-10)
    assert np.mean(z, axis=-1) == pytest.approx(0.0, abs=1e-12 * math.sqrt(s.total_mean_square()))
    for zi in z:
        back = analyse_profile(x, zi, 6.0)
        assert back.total_mean_square() == pytest.approx(np.mean(zi**2), rel=1e-10)


def test_parseval_for_an_arbitrary_profile():
    """Band analysis of a random (white) profile: band energies sum to the line energies they cover."""
    rng = np.random.default_rng(0)
    n, period = 2048, 2.4
    x = np.arange(n) * period / n
    z = 1e-6 * rng.standard_normal(n) + 3e-6
    c = np.fft.rfft(z) / n
    # Parseval for the lines themselves: 2|Z_m|^2 below Nyquist, |Z_m|^2 at it.
    assert np.sum(2 * np.abs(c[1:-1]) ** 2) + np.abs(c[-1]) ** 2 == pytest.approx(np.var(z), rel=1e-12)
    lam = period / np.arange(1, n // 2)
    lo, hi = 10 ** (-25.5 / 10), 10 ** (-2.5 / 10)  # outer edges of the 50 cm ... 0.315 cm bands
    inside = (lam > lo) & (lam <= hi)
    ms_inside = float(np.sum(2 * np.abs(c[1 : n // 2][inside]) ** 2))
    back = analyse_profile(x, z, period, band_wavelengths=band_centres(0.5, 0.00315))
    assert back.total_mean_square() == pytest.approx(ms_inside, rel=1e-12)
    # The default bands: all complete bands holding lines (2.5 m ... 0.315 cm here).
    default = analyse_profile(x, z, period)
    assert default.wavelength_m[0] == pytest.approx(10**0.4) and default.wavelength_m[-1] == pytest.approx(10**-2.5)
    lam_lo = 10 ** (-25.5 / 10)
    assert default.total_mean_square() == pytest.approx(float(np.sum(2 * np.abs(c[1 : n // 2][lam > lam_lo]) ** 2)), rel=1e-12)
    with pytest.raises(InputError, match="holds no line"):
        analyse_profile(x, z, period, band_wavelengths=[2.0])  # lines 2.4, 1.2: none in 1.78-2.24 m


def test_realisations_are_seeded():
    s = load_spectrum_preset("iso3095")
    _, z1 = realise_profile(s, 3.0, seed=42)
    _, z2 = realise_profile(s, 3.0, seed=42)
    _, z3 = realise_profile(s, 3.0, seed=43)
    assert np.array_equal(z1, z2)
    assert not np.allclose(z1, z3)
    # Different phases, same band levels.
    assert analyse_profile(np.arange(z3.size) * 3.0 / z3.size, z3, 3.0).level_db == pytest.approx(s.level_db)
    _, zz = realise_profile(s, 3.0, seed=42, realisations=2)
    assert not np.allclose(zz[0], zz[1])


def test_each_band_shares_its_energy_equally_between_its_lines():
    s = RoughnessSpectrum((0.1,), (0.0,))  # 1 um^2 in the 10 cm band
    period = 6.0  # lines P/m in (0.0891, 0.1122]: m = 54 ... 67
    x, z = realise_profile(s, period, n_samples=1024, seed=1)
    c = np.fft.rfft(z) / z.size
    ms = 2 * np.abs(c) ** 2
    m = np.arange(54, 68)
    assert ms[m] == pytest.approx(np.full(m.size, 1e-12 / m.size), rel=1e-10)
    others = np.delete(ms, m)
    assert np.all(others < 1e-30)  # wavelengths outside the band get no energy


def test_too_short_period_and_too_coarse_sampling_are_reported():
    s = load_spectrum_preset("iso3095")
    with pytest.raises(InputError, match="40 cm band contains no wavelength"):
        realise_profile(s, 0.6)  # lines 0.6, 0.3, ...: none in 35.5-44.7 cm
    with pytest.raises(InputError, match="Nyquist"):
        realise_profile(s, 1.2, n_samples=512)
    with pytest.raises(InputError, match="n_samples"):
        realise_profile(s, 1.2, n_samples=1001)
    with pytest.raises(InputError, match="period_length"):
        realise_profile(s, -1.0)
    with pytest.raises(InputError, match="realisations"):
        realise_profile(s, 1.2, realisations=0)
    with pytest.raises(InputError, match="overlap"):
        realise_profile(RoughnessSpectrum((0.1, 0.09), (0.0, 0.0)), 6.0)


def test_analyse_rejects_uneven_sampling():
    x = np.linspace(0, 1.2, 100)  # includes the end point: spacing != P/n
    with pytest.raises(InputError, match="evenly spaced"):
        analyse_profile(x, np.zeros(100), 1.2)


def test_profile_csv_round_trip(tmp_path):
    s = load_spectrum_preset("iso3095")
    x, z = realise_profile(s, 1.2, seed=3)
    path = tmp_path / "p.csv"
    write_profile_csv(path, x, z)
    assert [ln for ln in path.read_text().splitlines() if not ln.startswith("#")][0] == "x_m,z_m"
    x2, z2 = read_profile_csv(path)
    assert np.array_equal(x, x2) and np.array_equal(z, z2)


def test_plot_spectrum_draws_levels_and_a_frequency_axis():
    import matplotlib

    matplotlib.use("Agg")
    from fourail.plotting.roughness import plot_spectrum

    s = load_spectrum_preset("iso3095")
    ax = plot_spectrum(s, speed=40.0)
    line = ax.get_lines()[0]
    assert np.asarray(line.get_ydata()) == pytest.approx(s.level_db)
    assert np.asarray(line.get_xdata()) == pytest.approx(np.array(s.wavelength_m) * 100)
    lo, hi = ax.get_xlim()
    assert lo > hi  # long wavelengths on the left
    assert REFERENCE_ROUGHNESS == 1e-6
    import matplotlib.pyplot as plt

    plt.close(ax.figure)
