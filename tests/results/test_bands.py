"""1/3-octave band outputs: force levels, equivalent and total effective roughness, statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fourail
from fourail import bands as fbands
from fourail.results import bands
from fourail.roughness.periodic import Harmonic, Profile
from fourail.io.roughness_table import roughness_realisations
from fourail import plotting
from fourail.solver import solve_realisations
from fourail.solver.interaction import InteractionSolver
from fourail.roughness import RoughnessSpectrum, load_spectrum_preset, realise_profile
from fourail.errors import InputError

SPEED = 40.0  # m/s: sleeper-passing frequency 66.7 Hz
K = 30  # enough for a profile limited to 2 cm (k <= 0.6/0.02 = 30)
N = 2  # bays of the random profiles (blocks sigma = 0 and 1/2)


@pytest.fixture(scope="module")
def solver():
    return InteractionSolver(fourail.paper_track(), [fourail.paper_wheel()], SPEED, harmonics=K)


@pytest.fixture(scope="module")
def smooth(solver):
    return solver.solve()


@pytest.fixture(scope="module")
def rough(solver):
    """The ISO 3095 limit roughness, one seeded realisation over 2 bays, moving axle load included."""
    x, z = realise_profile(load_spectrum_preset("iso3095"), N * 0.6, seed=11)
    return solver.solve(Profile.from_samples(x, z, N, 0.6))


# ---------------------------------------------------------------------------
# Band assignment
# ---------------------------------------------------------------------------


def test_single_force_line_lands_in_its_band_with_its_level():
    """A 1000 N amplitude line at 100 Hz is 10 log10(1000^2/2) = 56.99 dB re 1 N in the 100 Hz band."""
    band, energy, lines = fbands.band_energies([100.0], [0.5 * 1000.0**2], "frequency")
    assert band.tolist() == [20] and lines.tolist() == [1]
    assert 10 * np.log10(energy[0]) == pytest.approx(20 * np.log10(1000 / math.sqrt(2)), abs=1e-12)
    lo, hi = fbands.band_edges(fbands.band_centre(20))
    assert lo == pytest.approx(89.125, rel=1e-4) and hi == pytest.approx(112.20, rel=1e-4)
    # just inside either edge: the lower edge belongs to the band, the upper one to the next
    band, _, _ = fbands.band_energies([lo * (1 + 1e-9), hi * (1 - 1e-9), hi * (1 + 1e-9)], [1, 1, 1], "frequency")
    assert band.tolist() == [20, 21]
    assert fbands.nominal(fbands.band_centre(15)) == 31.5


def test_equivalent_roughness_lines_are_assigned_to_the_bands_containing_them(smooth):
    """0.6 m and 0.3 m are alone in the 63 and 31.5 cm bands; 0.6/7 and 0.6/8 m share the 8 cm band."""
    eff = bands.effective_roughness(smooth)
    lam, lev = smooth.equivalent_roughness_levels(0)
    assert eff.level_at(0.6, "equivalent") == pytest.approx(lev[0], abs=1e-9)
    assert eff.level_at(0.3, "equivalent") == pytest.approx(lev[1], abs=1e-9)
    both = 10 * np.log10(10 ** (lev[6] / 10) + 10 ** (lev[7] / 10))
    assert lam[6] == pytest.approx(0.6 / 7) and lam[7] == pytest.approx(0.075)
    assert eff.level_at(0.08, "equivalent") == pytest.approx(both, abs=1e-9)
    # no L/k falls in the 50, 40 or 25 cm bands
    centres = [round(100 * w, 1) for w in eff.wavelength_m]
    for missing in (50.1, 39.8, 25.1):
        assert missing not in centres
    assert 63.1 in centres and 31.6 in centres


# ---------------------------------------------------------------------------
# Force bands
# ---------------------------------------------------------------------------


def _mean_square_of_dynamic_force(result, n_bays):
    period = n_bays * 0.6 / SPEED
    n_t = 4096  # > 2 x the highest harmonic (K + 1) N of the period: the sampled mean is exact
    t = np.arange(n_t) * period / n_t
    p = result.force_history(t) - fourail.paper_wheel().static_load
    return float(np.mean(p**2))


def test_force_band_energies_sum_to_the_mean_square_of_the_dynamic_force(smooth, rough):
    """Parseval: sum of band mean squares = <(P(t) - W)^2> over one period N L / c.

    On the smooth rail (one block, orders -K..K) every line has its conjugate;
    the solver's conjugate symmetry holds to ~1e-10 (receptance quadrature).
    """
    fb = bands.force_bands(smooth, complete=False)
    assert fb.total_mean_square() == pytest.approx(_mean_square_of_dynamic_force(smooth, 1), rel=1e-8)
    # With the block n/N = 1/2 the top line (K + 1/2) c/L has no solved conjugate:
    # the real history holds |P|^2/2 of it, the band sum the pair's 2|P|^2.
    fb = bands.force_bands(rough, complete=False)
    f = rough.frequencies()
    top = np.abs(rough.coefficients[1, 0, np.isclose(f[1], (K + 0.5) * SPEED / 0.6)])[0]
    expected = _mean_square_of_dynamic_force(rough, N) + 1.5 * top**2
    assert fb.total_mean_square() == pytest.approx(expected, rel=1e-8)
    # the complete bands are a subset and lie below K c/L, where all lines are paired
    full = bands.force_bands(rough)
    assert set(full.frequency_hz) < set(fb.frequency_hz)
    assert max(full.frequency_hz) * 10**0.05 <= K * SPEED / 0.6
    assert full.total_mean_square() < fb.total_mean_square()


def test_roughness_harmonic_force_dominates_its_own_band(solver):
    """Roughness at L/10.5 (700 Hz at 40 m/s): the force peaks in the 630 Hz band at the level of its line.

    The parametric sidebands at 700 +- 66.7 Hz are > 15 dB below the line,
    so the band level exceeds the single line's level by < 0.1 dB.
    """
    res = solver.solve(Harmonic(amplitude=10e-6, wavelength=0.6 / 10.5), axle_load=False)
    fb = bands.force_bands(res)
    f, amp, _ = res.spectrum(0)
    i = int(np.argmax(amp))
    assert f[i] == pytest.approx(700.0)
    line_db = 20 * np.log10(amp[i] / math.sqrt(2))
    j = int(np.argmax(fb.level_db))
    assert fb.nominal_hz()[j] == 630.0
    assert 0.0 <= fb.level_db[j] - line_db < 0.1


def test_force_bands_csv_and_dict(rough, tmp_path):
    fb = bands.force_bands(rough)
    text = fb.to_csv(tmp_path / "force.csv").read_text()
    rows = [r for r in text.splitlines() if not r.startswith("#")]
    assert rows[0] == "frequency_hz,nominal_hz,level_db,mean_square_n2,lines"
    assert len(rows) - 1 == len(fb)
    assert float(rows[1].split(",")[2]) == fb.level_db[0]
    d = fb.to_dict()
    assert d["speed_m_s"] == SPEED and d["wheel"] == 0
    assert [b["nominal_hz"] for b in d["bands"]][:2] == [31.5, 63.0]


# ---------------------------------------------------------------------------
# Total effective roughness
# ---------------------------------------------------------------------------


def test_smooth_rail_effective_roughness_at_sleeper_wavelengths_is_the_axle_load_term(smooth):
    """Paper Sec. 4.1 / Fig. 2: at 0.6 m and 0.3 m the equivalent roughness exceeds 0 dB re 1 um."""
    eff = bands.effective_roughness(smooth)
    assert all(np.isneginf(eff.actual_db))
    for lam in (0.6, 0.3):
        assert eff.level_at(lam) == eff.level_at(lam, "equivalent")
        assert eff.level_at(lam) > 0.0
    # below a third of the spacing it falls off (the "linear relationship" of Sec. 4.1)
    assert eff.level_at(0.6) > eff.level_at(0.3) > eff.level_at(0.2) > eff.level_at(0.1)


def test_iso3095_roughness_dominates_the_axle_load_term_at_short_wavelengths(rough, smooth):
    """With the ISO 3095 limit roughness the actual roughness carries > 90 % of each band from 10 cm down.

    The equivalent roughness falls from about 1 dB at 0.2 m to below -8 dB at
    0.1 m and further at shorter wavelength, the limit curve only from 11 to
    -6 dB: from 10 cm down the margin is at least 10 dB.
    """
    eff = bands.effective_roughness(rough)
    iso = load_spectrum_preset("iso3095")
    frac = eff.equivalent_fraction()
    lam = np.asarray(eff.wavelength_m)
    short = (lam <= 0.1 * 1.01) & np.isfinite(eff.actual_db)
    assert short.sum() >= 6  # 10 ... 2.5 cm
    assert np.all(frac[short] < 0.1)
    # the actual part is the realised spectrum itself, the equivalent part that of the smooth rail
    for w, a, e in zip(eff.wavelength_m, eff.actual_db, eff.equivalent_db):
        if math.isfinite(a):
            assert a == pytest.approx(iso.level_db[iso.wavelength_m.index(w)], abs=1e-9)
        if math.isfinite(e):
            assert e == pytest.approx(bands.effective_roughness(smooth).level_at(w, "equivalent"), abs=1e-9)
    # energy sum of the parts, and the 63 cm band (outside ISO 3095) is the axle-load term alone
    t = 10 * np.log10(10 ** (np.asarray(eff.actual_db) / 10) + 10 ** (np.asarray(eff.equivalent_db) / 10))
    assert np.allclose(eff.level_db, t, atol=1e-12)
    assert eff.level_at(0.6) == eff.level_at(0.6, "equivalent")
    # a band reaching below the profile's 2 cm limit is incomplete and dropped
    assert min(eff.wavelength_m) == pytest.approx(10**-1.6)


def test_given_actual_spectrum_extends_to_short_wavelengths(smooth):
    iso = load_spectrum_preset("iso3095")
    eff = bands.effective_roughness(smooth, actual=iso, complete=False)
    assert eff.level_at(0.00315, "actual") == pytest.approx(-11.0, abs=1e-9)
    with pytest.raises(InputError, match="band centre"):
        bands.effective_roughness(smooth, actual=RoughnessSpectrum((0.45,), (1.0,)))


def test_effective_roughness_csv_loads_back_as_a_spectrum(rough, tmp_path):
    eff = bands.effective_roughness(rough)
    path = tmp_path / "total.csv"
    eff.to_csv(path)
    back = RoughnessSpectrum.from_csv(path)
    assert back.wavelength_m == eff.wavelength_m
    assert back.level_db == eff.level_db
    assert "40 m/s" in back.source and "wheel 0" in back.source
    header = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")][0]
    assert header == "wavelength_m,level_db,actual_db,equivalent_db"
    assert eff.to_dict()["bands"][0]["actual_db"] is None  # 63 cm: no actual roughness (null in JSON)


# ---------------------------------------------------------------------------
# Statistics over realisations
# ---------------------------------------------------------------------------


def test_realisation_statistics_and_batched_solution(solver):
    spec = {"type": "spectrum", "preset": "iso3095", "period_bays": N, "seed": 5, "realisations": 3}
    rs = roughness_realisations(spec, None, speed=SPEED, track=solver.track)
    results = solve_realisations(solver, rs)
    one = solver.solve(rs[2])
    assert np.allclose(results[2].coefficients, one.coefficients, rtol=0, atol=1e-9 * np.abs(one.coefficients).max())
    stats = bands.force_band_statistics(results)
    levels = np.array([bands.force_bands(r).level_db for r in results])
    assert stats.realisations == 3
    assert np.allclose(stats.mean_db, levels.mean(axis=0), atol=1e-12)
    assert np.allclose(stats.std_db, levels.std(axis=0, ddof=1), atol=1e-12)
    # random phases change how the periodic track mixes the lines: the band levels scatter
    assert stats.std_db.max() > 0.5
    # the sleeper-passing band is set by the axle load, hardly by the roughness phases
    assert stats.std_db[stats.frequency_hz.index(fbands.band_centre(18))] < 0.2
    d = stats.to_dict()
    assert d["realisations"] == 3 and len(d["bands"]) == len(stats.frequency_hz)
    with pytest.raises(InputError):
        bands.force_band_statistics([])


# ---------------------------------------------------------------------------
# Plots
# ---------------------------------------------------------------------------


def test_plots_are_written(rough, solver, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax = plotting.plot_effective_roughness(bands.effective_roughness(rough))
    assert len(ax.get_lines()) == 3
    assert ax.get_xlim()[0] > ax.get_xlim()[1]  # long to short
    assert [c.get_xlabel() for c in ax.child_axes] == [f"Frequency at {SPEED:g} m/s [Hz]"]  # capitalised (one style)
    ax.figure.savefig(tmp_path / "eff.png")
    ax2 = plotting.plot_force_bands(bands.force_bands(rough))
    ax2.figure.savefig(tmp_path / "force.png")
    assert (tmp_path / "eff.png").stat().st_size > 1000 and (tmp_path / "force.png").stat().st_size > 1000
    plt.close("all")


def test_band_numbers_between_nominal_limits_include_their_own_bands():
    """50 Hz to 5 kHz are the 21 bands n = 17..37 (nominal limits select the bands of exact 50.1 and 5012 Hz)."""
    n = fbands.band_numbers(50.0, 5000.0)
    assert n.tolist() == list(range(17, 38))
    assert fbands.nominal(fbands.band_centre(n[[0, -1]])).tolist() == [50.0, 5000.0]
    assert fbands.band_numbers(1000.0, 1000.0).tolist() == [30]
    assert fbands.band_numbers(1050.0, 1200.0).size == 0  # between 1000 and 1250 Hz
