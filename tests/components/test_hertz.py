"""Hertz contact (closed forms, published table, quadrature) and the contact filter."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, special

from fourail.components.hertz import (
    apply_contact_filter,
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_band_db,
    contact_filter_transfer,
    contact_semi_axes,
    effective_modulus,
    hertz_constant,
    hertz_contact,
    hertz_stiffness,
)
from fourail.validation import InputError

E_STAR = effective_modulus(2.1e11, 0.3)


# ---------------------------------------------------------------------------
# Hertz contact
# ---------------------------------------------------------------------------


def test_effective_modulus_of_equal_steels():
    """1/E* = 2 (1 - nu^2)/E for two bodies of the same material."""
    assert E_STAR == pytest.approx(2.1e11 / (2 * (1 - 0.09)), rel=1e-15)


@pytest.mark.parametrize(
    "wheel_radius, rail_radius, wheel_transverse_radius",
    [(0.3, 0.3, math.inf), (0.5, 0.3, -0.75)],  # the second: a concave tread making B = A
)
def test_equal_curvatures_give_the_circular_closed_form(wheel_radius, rail_radius, wheel_transverse_radius):
    """Equal relative curvatures 1/(2R): a^3 = 3WR/(4E*), delta = a^2/R, C_H = 4/3 E* sqrt(R)."""
    load = 80e3
    r = wheel_radius  # A = 1/(2 R_w) = B in both cases
    c = hertz_contact(load, wheel_radius, rail_radius, wheel_transverse_radius=wheel_transverse_radius)
    a = (3 * load * r / (4 * E_STAR)) ** (1 / 3)
    assert c.semi_axis_longitudinal == pytest.approx(a, rel=1e-12)
    assert c.semi_axis_lateral == pytest.approx(a, rel=1e-12)
    assert c.deflection == pytest.approx(a * a / r, rel=1e-12)
    assert c.constant == pytest.approx(4 / 3 * E_STAR * math.sqrt(r), rel=1e-12)
    assert c.max_pressure == pytest.approx(3 * load / (2 * math.pi * a * a), rel=1e-12)


# Timoshenko & Goodier, Theory of Elasticity (3rd ed., Sec. 140), table of the
# coefficients m, n with a = m [3 W / (4 E* (A + B))]^(1/3), b = n [...]^(1/3)
# and cos(theta) = (B - A)/(B + A). The table is printed to three decimals and
# its reprints differ by up to 2 units in the last place, hence abs = 0.003.
TIMOSHENKO_TABLE = [
    (30, 2.731, 0.493),
    (35, 2.397, 0.530),
    (40, 2.136, 0.567),
    (45, 1.926, 0.604),
    (50, 1.754, 0.641),
    (55, 1.611, 0.678),
    (60, 1.486, 0.717),
    (65, 1.378, 0.759),
    (70, 1.284, 0.802),
    (75, 1.202, 0.846),
    (80, 1.128, 0.893),
    (85, 1.061, 0.944),
    (90, 1.000, 1.000),
]


@pytest.mark.parametrize("theta, m, n", TIMOSHENKO_TABLE)
def test_semi_axes_match_the_published_hertz_table(theta, m, n):
    wheel_radius = 0.5
    a_curv = 1 / (2 * wheel_radius)
    cos_t = math.cos(math.radians(theta))
    b_curv = a_curv * (1 + cos_t) / (1 - cos_t)
    rail_radius = 1 / (2 * b_curv)
    load = 100e3
    a, b = contact_semi_axes(load, wheel_radius, rail_radius)
    scale = (3 * load / (4 * E_STAR * (a_curv + b_curv))) ** (1 / 3)
    assert a / scale == pytest.approx(m, abs=0.003)
    assert b / scale == pytest.approx(n, abs=0.003)


def _k_e(m: float) -> tuple[float, float]:
    """Complete elliptic integrals K(m), E(m) from their defining integrals (quadrature)."""
    k = integrate.quad(lambda t: 1 / math.sqrt(1 - m * math.sin(t) ** 2), 0, math.pi / 2, epsabs=0, epsrel=1e-13)[0]
    e = integrate.quad(lambda t: math.sqrt(1 - m * math.sin(t) ** 2), 0, math.pi / 2, epsabs=0, epsrel=1e-13)[0]
    return k, e


@pytest.mark.parametrize("wheel_radius, rail_radius", [(0.575, 0.3), (0.46, 0.08), (0.2, 0.9), (0.45, 0.44)])
def test_solution_satisfies_johnsons_equations_by_quadrature(wheel_radius, rail_radius):
    """Johnson (1985) Eqs. 4.36-4.39 with K, E by quadrature, not by the Carlson forms used inside.

    With a' >= b' the semi-axes along the smaller (A') and larger (B')
    curvature and e^2 = 1 - (b'/a')^2:
    B'/A' = ((a'/b')^2 E - K)/(K - E), A' = p0 b' (K - E)/(E* a'^2 e^2), delta = p0 b' K / E*.
    """
    load = 100e3
    c = hertz_contact(load, wheel_radius, rail_radius)
    a_curv, b_curv = 1 / (2 * wheel_radius), 1 / (2 * rail_radius)
    if a_curv <= b_curv:
        small, large, major, minor = a_curv, b_curv, c.semi_axis_longitudinal, c.semi_axis_lateral
    else:
        small, large, major, minor = b_curv, a_curv, c.semi_axis_lateral, c.semi_axis_longitudinal
    assert major >= minor
    e2 = 1 - (minor / major) ** 2
    k, e = _k_e(e2)
    p0 = 3 * load / (2 * math.pi * major * minor)
    assert p0 == pytest.approx(c.max_pressure, rel=1e-12)
    assert ((major / minor) ** 2 * e - k) / (k - e) == pytest.approx(large / small, rel=1e-7)
    assert p0 * minor * (k - e) / (E_STAR * major**2 * e2) == pytest.approx(small, rel=1e-7)
    assert p0 * minor * k / E_STAR == pytest.approx(c.deflection, rel=1e-9)
    assert load == pytest.approx(c.constant * c.deflection**1.5, rel=1e-12)


def test_stiffness_is_the_tangent_of_the_hertz_law():
    """k_H = dF/d delta at the static load = 1.5 C_H^(2/3) W^(1/3), and scales as W^(1/3)."""
    load = 100e3
    c = hertz_contact(load, 0.575, 0.3)
    d0 = c.deflection
    h = 1e-4 * d0
    slope = (c.constant * (d0 + h) ** 1.5 - c.constant * (d0 - h) ** 1.5) / (2 * h)
    assert c.stiffness == pytest.approx(slope, rel=1e-7)  # central difference error ~ (h/d0)^2
    assert c.stiffness == pytest.approx(1.5 * c.constant ** (2 / 3) * load ** (1 / 3), rel=1e-12)
    assert hertz_stiffness(8 * load, 0.575, 0.3) / hertz_stiffness(load, 0.575, 0.3) == pytest.approx(2.0, rel=1e-12)


def test_swapping_the_radii_swaps_the_semi_axes():
    a1, b1 = contact_semi_axes(60e3, 0.46, 0.3)
    a2, b2 = contact_semi_axes(60e3, 0.3, 0.46)
    assert (a1, b1) == pytest.approx((b2, a2), rel=1e-12)
    assert hertz_constant(0.46, 0.3) == pytest.approx(hertz_constant(0.3, 0.46), rel=1e-12)
    # The ellipse is longer in the direction of the smaller curvature (R_w > R_r: along the rail).
    assert a1 > b1


def test_load_is_vectorised():
    loads = np.array([20e3, 50e3, 100e3, 150e3])
    k = hertz_stiffness(loads, 0.575, 0.3)
    a, b = contact_semi_axes(loads, 0.575, 0.3)
    assert k.shape == a.shape == b.shape == loads.shape
    for i, w in enumerate(loads):
        assert k[i] == pytest.approx(hertz_stiffness(float(w), 0.575, 0.3), rel=1e-14)
        assert a[i] == pytest.approx(contact_semi_axes(float(w), 0.575, 0.3)[0], rel=1e-14)


def test_paper_wheel_on_a_0p3_m_crown_against_the_stated_stiffness():
    """The paper's wheel (R_w = 0.575 m, W = 100 kN) on a 0.3 m rail crown.

    Full Hertz theory gives k_H = 1.50e9 N/m (C_H = 1.00e11 N/m^1.5,
    a = 7.98 mm, b = 5.18 mm); the paper states 1.4e9 N/m without the rail
    radius. The paper's value is reproduced (1.40e9 N/m) by the empirical
    formula of Jenkins et al. (1974), delta = G W^(2/3) with
    G = 4.57e-8 R_w^(-0.149) m/N^(2/3), and by full Hertz theory with a
    crown radius of about 0.185 m. This test records the comparison: the
    two agree within 10 %, and the Hertz value is the larger one.
    """
    c = hertz_contact(100e3, 0.575, 0.3)
    assert 1.0 < c.stiffness / 1.4e9 < 1.1
    assert c.semi_axis_longitudinal > c.semi_axis_lateral
    g = 4.57e-8 * 0.575**-0.149
    assert 1.5 * (100e3) ** (1 / 3) / g == pytest.approx(1.4e9, rel=0.01)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(load=-1.0), "load"),
        (dict(wheel_radius=0.0), "wheel_radius"),
        (dict(rail_radius=-0.3), "rail_radius"),
        (dict(poisson=0.6), "poisson"),
        (dict(youngs_modulus=0.0), "youngs_modulus"),
        (dict(wheel_transverse_radius=-0.2), "wheel_transverse_radius"),
    ],
)
def test_bad_input_names_the_field(kwargs, field):
    args = dict(load=100e3, wheel_radius=0.575, rail_radius=0.3)
    args.update(kwargs)
    with pytest.raises(InputError, match=field):
        hertz_contact(**args)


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
    from fourail.roughness.spectrum import analyse_profile, load_spectrum_preset, realise_profile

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
