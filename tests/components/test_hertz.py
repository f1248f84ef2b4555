"""Hertz contact (closed forms, published table, quadrature)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from fourail.components.hertz import (
    contact_semi_axes,
    effective_modulus,
    hertz_constant,
    hertz_contact,
    hertz_stiffness,
)
from fourail.errors import InputError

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
