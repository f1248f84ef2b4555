"""The contact filter of the finite patch: limits, published forms, asymptotes, FFT application."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, special

from fourail.components.hertz import hertz_contact
from fourail.roughness.contact_filter import (
    apply_contact_filter,
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_band_db,
    contact_filter_transfer,
)
from fourail.errors import InputError


# ---------------------------------------------------------------------------
# Contact filter
# ---------------------------------------------------------------------------

A = 0.008  # patch semi-axis along the rail [m]
B = 0.0052  # across [m]

# Band mean of (ka)^-p over a 1/3-octave band, energy uniform in ln k, relative
# to its value at the centre: sinh(p h)/(p h) with h = ln(10)/20.
_H = math.log(10) / 20


def _band_factor(p: int) -> float:
    return math.sinh(p * _H) / (p * _H)


def test_filters_tend_to_0_db_at_long_wavelength():
    k = 2 * math.pi / np.array([2.0, 1.0])  # ka = 0.025 and 0.05
    x = k * A
    # Small-ka expansions: |2 J1(x)/x|^2 = 1 - x^2/4, |3 j1(x)/x|^2 = 1 - x^2/5.
    assert contact_filter_1d(k, A) == pytest.approx(1 - x**2 / 4, abs=1e-6)
    assert contact_filter_1d(k, A, weighting="pressure") == pytest.approx(1 - x**2 / 5, abs=1e-6)
    assert np.all(contact_filter_2d(k, A, B, 0.5) <= 1.0)
    assert contact_filter_2d(k, A, B, 0.5) == pytest.approx(1.0, abs=1e-3)
    att = contact_filter_band_db([0.4, 1.0], A, model="2d", half_width=B, alpha=0.5)
    assert np.all(np.abs(att) < 0.02)  # ka <= 0.13 in the 40 cm band: 1 - (ka)^2/4 ~ -0.02 dB
    assert contact_filter_transfer(0.0, A) == 1.0


def test_uniform_filter_is_the_transform_of_the_semi_elliptic_weight():
    """H(k) = int w(x) cos(kx) dx with w ~ sqrt(1 - x^2/a^2) (uniform) or 1 - x^2/a^2 (pressure)."""
    for weighting, w in (("uniform", lambda u: np.sqrt(1 - u * u)), ("pressure", lambda u: 1 - u * u)):
        norm = integrate.quad(w, -1, 1)[0]
        for ka in (0.7, 3.0, 7.5, 20.0):
            ref = integrate.quad(lambda u: w(u) * math.cos(ka * u), -1, 1, limit=200)[0] / norm
            assert contact_filter_transfer(ka / A, A, weighting=weighting) == pytest.approx(ref, abs=1e-10)


def test_two_dimensional_filter_matches_its_lateral_wavenumber_integral():
    """|H|^2 = (1/(2 alpha k)) int_{-alpha k}^{alpha k} |2 J1(q)/q|^2 dk_y, q^2 = (ka)^2 + (k_y b)^2."""
    alpha = 0.7
    for ka in (0.5, 3.0, 12.0, 40.0):
        k = ka / A

        def f(ky: float) -> float:
            q = math.hypot(k * A, ky * B)
            return (2 * special.j1(q) / q) ** 2

        ref = integrate.quad(f, 0, alpha * k, limit=400, epsabs=0, epsrel=1e-11)[0] / (alpha * k)
        assert contact_filter_2d(k, A, B, alpha) == pytest.approx(ref, rel=1e-8)


def test_two_dimensional_filter_reduces_to_one_dimensional_as_alpha_vanishes():
    k = np.array([0.3, 2.0, 3.8317, 9.0, 30.0]) / A  # includes the first zero of J1
    assert contact_filter_2d(k, A, B, 1e-7) == pytest.approx(contact_filter_1d(k, A), rel=1e-6, abs=1e-14)
    # Incoherent roughness across the width is averaged more: below the first
    # zero of J1 the 2-D filter attenuates more, and more so for larger alpha.
    k2 = 2.0 / A
    assert contact_filter_2d(k2, A, B, 2.0) < contact_filter_2d(k2, A, B, 0.5) < contact_filter_1d(k2, A)


# At ka = 100 (1 cm) and 1000 (1 mm) with a = 100 x (1 cm)/(2 pi): the band
# means approach the asymptotes up to the part of the oscillation that the
# band (relative width 0.23) does not average out, ~ 1/(0.23 ka): about 4 %
# (0.2 dB) at ka = 100 and 0.4 % (0.02 dB) at ka = 1000.
_LAM = np.array([0.01, 0.001])
_A_BIG = 100 * 0.01 / (2 * math.pi)
_KA = 2 * math.pi * _A_BIG / _LAM
_TOL = np.array([0.25, 0.05])


def test_uniform_1d_filter_falls_30_db_per_decade():
    """Band-averaged |2 J1(ka)/(ka)|^2 -> 4/(pi (ka)^3): -30 dB/decade, -9 dB/octave."""
    att = contact_filter_band_db(_LAM, _A_BIG)
    assert att[1] - att[0] == pytest.approx(-30.0, abs=0.3)
    asym = 10 * np.log10(4 / (math.pi * _KA**3) * _band_factor(3))
    assert np.all(np.abs(att - asym) < _TOL)


def test_pressure_weighted_1d_filter_falls_40_db_per_decade():
    """Band-averaged |3 j1(ka)/(ka)|^2 -> 9/(2 (ka)^4): -40 dB/decade, -12 dB/octave."""
    att = contact_filter_band_db(_LAM, _A_BIG, weighting="pressure")
    assert att[1] - att[0] == pytest.approx(-40.0, abs=0.4)
    asym = 10 * np.log10(9 / (2 * _KA**4) * _band_factor(4))
    assert np.all(np.abs(att - asym) < _TOL)


def test_two_dimensional_filter_falls_30_db_per_decade():
    """|H|^2 -> 4/(pi sqrt(1 + beta^2) (ka)^3), beta = alpha b / a."""
    alpha, b = 0.5, 0.65 * _A_BIG
    beta = alpha * b / _A_BIG
    att = contact_filter_band_db(_LAM, _A_BIG, model="2d", half_width=b, alpha=alpha)
    assert att[1] - att[0] == pytest.approx(-30.0, abs=0.3)
    asym = 10 * np.log10(4 / (math.pi * math.sqrt(1 + beta**2) * _KA**3) * _band_factor(3))
    assert np.all(np.abs(att - asym) < _TOL)


def test_band_attenuation_of_the_paper_contact_is_small_above_5_cm():
    """The paper keeps wavelengths > ~2 cm because the filter removes shorter ones (Sec. 2)."""
    c = hertz_contact(100e3, 0.575, 0.3)
    lam = np.array([0.1, 0.05, 0.02, 0.01, 0.005])
    att = contact_filter_band_db(lam, c.semi_axis_longitudinal)
    assert np.all(np.diff(att) < 0)  # band levels fall monotonically with wavelength
    assert att[0] > -0.5 and att[1] > -2.0
    assert att[-1] < -10.0


def test_apply_filter_scales_each_harmonic_by_the_transfer():
    period, n = 1.2, 4096
    x = np.arange(n) * period / n
    lam = period / 80  # 1.5 cm, an exact line
    k = 2 * math.pi / lam
    z = 1e-5 * np.cos(k * x + 0.3) + 2e-6
    out = apply_contact_filter(z, period, A)
    h = float(contact_filter_transfer(k, A))
    assert out == pytest.approx(h * (z - 2e-6) + 2e-6, abs=1e-18)
    out2 = apply_contact_filter(z, period, A, model="2d", half_width=B, alpha=0.5)
    h2 = math.sqrt(float(contact_filter_2d(k, A, B, 0.5)))
    assert out2 == pytest.approx(h2 * (z - 2e-6) + 2e-6, abs=1e-18)
    # Leading axes are separate profiles.
    both = apply_contact_filter(np.vstack([z, 2 * z]), period, A)
    assert both[1] == pytest.approx(2 * out, abs=1e-18)


def test_apply_filter_equals_averaging_over_the_patch():
    """The 1-D uniform filter is the running mean weighted by the patch chord sqrt(1 - x^2/a^2)."""
    rng = np.random.default_rng(4)
    period, n = 0.6, 6000  # dx = 0.1 mm, 80 samples per semi-axis
    dx = period / n
    z = rng.standard_normal(n) * 1e-6
    out = apply_contact_filter(z, period, A)
    j = np.arange(-int(A / dx), int(A / dx) + 1)
    w = np.sqrt(np.clip(1 - (j * dx / A) ** 2, 0, None))
    w /= w.sum()
    direct = np.array([np.dot(w, z[(i + j) % n]) for i in range(0, n, 97)])
    # The sampled weight misses the sqrt edge by ~(dx/a)^1.5 ~ 1e-3 of the patch mean.
    assert np.max(np.abs(out[::97] - direct)) < 0.02 * np.std(direct)


def test_filter_input_errors():
    with pytest.raises(InputError, match="half_length"):
        contact_filter_1d(10.0, 0.0)
    with pytest.raises(InputError, match="wavenumber"):
        contact_filter_1d(-1.0, A)
    with pytest.raises(InputError, match="alpha"):
        contact_filter_2d(10.0, A, B, -1.0)
    with pytest.raises(InputError, match="weighting"):
        contact_filter_1d(10.0, A, weighting="gauss")
    with pytest.raises(InputError, match="half_width"):
        contact_filter_band_db(0.01, A, model="2d")


def test_filtered_profile_band_levels_drop_by_the_band_attenuation():
    """Realise the ISO 3095 curve over 100 bays, filter it, analyse it: levels fall by the band attenuation.

    The profile's lines are evenly spaced in k with equal energy, while the
    band attenuation assumes energy evenly spread in ln k; over a band of
    relative width 0.23 the two weightings differ by up to +-12 %, which moves
    the band mean of a steep |H|^2 by a few tenths of a dB: hence 0.5 dB, and
    0.01 dB where the attenuation is below 1 dB.
    """
    from fourail.roughness.spectrum import analyse_profile, load_spectrum_preset
    from fourail.roughness.synthesis import realise_profile

    s = load_spectrum_preset("iso3095")
    period = 60.0
    x, z = realise_profile(s, period, seed=2)
    for model, kw in (("1d", {}), ("2d", dict(half_width=B, alpha=0.5))):
        zf = apply_contact_filter(z, period, A, model=model, **kw)
        drop = np.array(analyse_profile(x, zf, period, band_wavelengths=s.wavelength_m).level_db) - s.level_db
        att = contact_filter_band_db(s.wavelength_m, A, model=model, **kw)
        assert np.all(np.abs(drop - att) < 0.5)
        mild = att > -1.0
        assert np.all(np.abs(drop - att)[mild] < 0.01)
