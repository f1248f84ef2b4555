"""Hertz contact between wheel and rail: patch semi-axes, approach, constant and stiffness.

Two elastic bodies of the same material touch at a point. Along the rail
(``x``) the wheel has its rolling radius ``R_w`` and the rail is straight;
across it (``y``) the rail head has its crown radius ``R_r`` and the wheel
tread its transverse radius (flat by default). The gap is ``h = A x^2 + B
y^2`` with

.. math:: A = \\frac{1}{2 R_w}, \\qquad B = \\frac{1}{2}\\Big(\\frac{1}{R_r} + \\frac{1}{R_{w,t}}\\Big),

and Hertz theory (Johnson 1985, Sec. 4.2) gives an elliptical patch with
semi-axes ``a`` (along ``x``) and ``b`` (along ``y``), the approach ``delta``
and ``F = C_H delta^{3/2}``. The elliptic integrals are written in Carlson's
symmetric form (``scipy.special.elliprf``/``elliprd``), free of cancellation
in the nearly circular and the very slender limits: ``K(m) = R_F(0, 1-m,
1)``, ``K(m) - E(m) = (m/3) R_D(0, 1-m, 1)``, ``E(m)/(1-m) - K(m) = (m/3)
R_D(0, 1, 1-m)``.

For the reference paper's wheel (``R_w = 0.575`` m, ``W = 100`` kN) on a
0.3 m crown radius, steel ``E = 2.1e11`` Pa, ``nu = 0.3``, they give ``C_H =
1.00e11 N/m^1.5`` and ``k_H = 1.50e9 N/m`` (``a = 7.98`` mm, ``b = 5.18`` mm,
``p0 = 1.16`` GPa). The paper's ``k_H = 1.4e9 N/m`` (rail radius not given)
corresponds to a crown radius of about 0.185 m; the empirical formula of
Jenkins et al. (1974), ``delta = G W^{2/3}``, ``G = 4.57e-8 R_w^{-0.149}
m/N^{2/3}``, gives ``k_H = 1.5 W^{1/3}/G = 1.40e9 N/m``, probably its origin.
The contact filter of the finite patch is `fourail.roughness.contact_filter`.

References
----------
K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, Ch. 4.
H. H. Jenkins et al., "The effect of track and vehicle parameters on
wheel/rail vertical dynamic forces", Railway Engineering Journal 3 (1974) 2-16.
S. P. Timoshenko and J. N. Goodier, *Theory of Elasticity*, 3rd ed., 1970,
Sec. 140 (table of the coefficients ``m`` and ``n``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

from ..validation import check_finite, check_finite_array, check_positive


def _special():
    """``scipy.special``, imported on first use (it takes a quarter of a second)."""
    from scipy import special

    return special


__all__ = [
    "HertzSolution",
    "effective_modulus",
    "hertz_contact",
    "hertz_constant",
    "hertz_stiffness",
    "contact_semi_axes",
]


# ---------------------------------------------------------------------------
# Hertz contact
# ---------------------------------------------------------------------------


def effective_modulus(youngs_modulus: float = 2.1e11, poisson: float = 0.3) -> float:
    """Contact modulus ``E* = E / (2 (1 - nu^2))`` [Pa] of two bodies of the same material.

    Parameters
    ----------
    youngs_modulus : float
        Young's modulus ``E`` [Pa], > 0.
    poisson : float
        Poisson's ratio ``nu`` [-], in (-1, 0.5].

    Returns
    -------
    float
    """
    e = check_positive("youngs_modulus", youngs_modulus, "Pa")
    nu = check_finite("poisson", poisson)
    if not -1.0 < nu <= 0.5:
        raise InputError(f"poisson must be in (-1, 0.5], got {poisson!r}")
    return e / (2.0 * (1.0 - nu * nu))


def _curvatures(wheel_radius: float, rail_radius: float, wheel_transverse_radius: float) -> tuple[float, float]:
    """Relative curvatures ``A`` (rolling direction) and ``B`` (lateral) [1/m]."""
    rw = check_positive("wheel_radius", wheel_radius, "m")
    rr = check_positive("rail_radius", rail_radius, "m")
    try:
        rwt = float(wheel_transverse_radius)
    except (TypeError, ValueError):
        rwt = math.nan
    if isinstance(wheel_transverse_radius, bool) or math.isnan(rwt) or rwt == 0.0:
        raise InputError(
            "wheel_transverse_radius must be a non-zero length [m] (positive convex, "
            f"negative concave, inf flat), got {wheel_transverse_radius!r}"
        )
    a_curv = 0.5 / rw
    b_curv = 0.5 * (1.0 / rr + 1.0 / rwt)
    if not b_curv > 0.0:
        raise InputError(
            "wheel_transverse_radius: a concave wheel profile must be flatter than the rail "
            f"crown (|R_wt| > rail_radius = {rr:g} m), got {wheel_transverse_radius!r}"
        )
    return a_curv, b_curv


def _axis_ratio(curvature_ratio: float) -> float:
    """Semi-axis ratio ``g = b/a <= 1`` solving ``B/A = R_D(0, 1, g^2) / R_D(0, g^2, 1)`` for ``B/A >= 1``."""
    if curvature_ratio <= 1.0 + 1e-14:
        return 1.0

    def f(log_g: float) -> float:
        g2 = math.exp(2.0 * log_g)
        return _special().elliprd(0.0, 1.0, g2) / _special().elliprd(0.0, g2, 1.0) - curvature_ratio

    lo = -1.0
    while f(lo) < 0.0:  # the ratio grows without bound as g -> 0
        lo *= 2.0
        if lo < -200.0:
            raise InputError(f"curvature ratio B/A = {curvature_ratio:g} is too large for a point contact")
    from scipy.optimize import brentq  # imported here: scipy.optimize is slow to import

    return math.exp(brentq(f, lo, 0.0, xtol=1e-15, rtol=1e-14))


@dataclass(frozen=True)
class HertzSolution:
    """Result of a Hertz contact calculation (see `hertz_contact`).

    Parameters
    ----------
    load : float or ndarray
        Normal load ``W`` [N].
    constant : float
        ``C_H`` in ``F = C_H delta^{3/2}`` [N/m^1.5].
    stiffness : float or ndarray
        Linearised stiffness ``k_H = dF/d delta = 1.5 C_H^{2/3} W^{1/3}`` [N/m].
    deflection : float or ndarray
        Mutual approach ``delta = (W / C_H)^{2/3}`` [m].
    semi_axis_longitudinal, semi_axis_lateral : float or ndarray
        Semi-axes ``a`` (rolling direction) and ``b`` (across the rail) of the
        contact ellipse [m].
    max_pressure : float or ndarray
        Peak pressure ``p0 = 3 W / (2 pi a b)`` [Pa].
    """

    load: float | np.ndarray
    constant: float
    stiffness: float | np.ndarray
    deflection: float | np.ndarray
    semi_axis_longitudinal: float | np.ndarray
    semi_axis_lateral: float | np.ndarray
    max_pressure: float | np.ndarray


def hertz_contact(
    load: ArrayLike,
    wheel_radius: float,
    rail_radius: float,
    *,
    wheel_transverse_radius: float = math.inf,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.3,
) -> HertzSolution:
    """Full Hertz solution for a wheel on a rail head.

    Parameters
    ----------
    load : float or array_like
        Normal load ``W`` [N], > 0.
    wheel_radius : float
        Rolling radius of the wheel ``R_w`` [m], > 0.
    rail_radius : float
        Transverse (crown) radius of the rail head ``R_r`` [m], > 0 (the rail is
        straight along its length).
    wheel_transverse_radius : float, optional
        Transverse radius of the wheel tread ``R_wt`` [m]: positive convex,
        negative concave (then ``|R_wt| > R_r``), ``inf`` (default) flat.
    youngs_modulus : float, optional
        Young's modulus of wheel and rail [Pa].
    poisson : float, optional
        Poisson's ratio [-].

    Returns
    -------
    HertzSolution

    Notes
    -----
    With ``A'`` the smaller and ``B'`` the larger relative curvature and
    ``g = b'/a' <= 1`` the ratio of the semi-axes along them (the major axis
    lies along the smaller curvature),

    .. math::
        \\frac{B'}{A'} = \\frac{R_D(0,1,g^2)}{R_D(0,g^2,1)}, \\quad
        a'^3 = \\frac{W R_D(0,g^2,1)}{2\\pi A' E^*}, \\quad
        \\delta = 3 A' a'^2 \\frac{R_F(0,g^2,1)}{R_D(0,g^2,1)}, \\quad
        C_H = \\frac{2\\pi}{3} E^* \\frac{\\sqrt{R_D(0,g^2,1)/3}}{\\sqrt{A'}\\,R_F(0,g^2,1)^{3/2}}.

    For equal curvatures (``A' = B' = 1/(2R)``) these reduce to the circular
    contact ``a^3 = 3WR/(4E*)``, ``delta = a^2/R``, ``C_H = (4/3) E* sqrt(R)``.
    """
    w = check_finite_array("load", load)
    if np.any(w <= 0):
        raise InputError(f"load must be > 0 N, got {load!r}")
    a_curv, b_curv = _curvatures(wheel_radius, rail_radius, wheel_transverse_radius)
    e_star = effective_modulus(youngs_modulus, poisson)

    small, large = min(a_curv, b_curv), max(a_curv, b_curv)
    g = _axis_ratio(large / small)
    g2 = g * g
    rd = float(_special().elliprd(0.0, g2, 1.0))
    rf = float(_special().elliprf(0.0, g2, 1.0))

    major = np.cbrt(w * rd / (2.0 * math.pi * small * e_star))
    minor = g * major
    delta = 3.0 * small * major**2 * rf / rd
    c_h = (2.0 * math.pi / 3.0) * e_star * math.sqrt(rd / 3.0) / (math.sqrt(small) * rf**1.5)
    k_h = 1.5 * c_h ** (2.0 / 3.0) * np.cbrt(w)
    # The major axis lies along the direction of the smaller curvature.
    a_long, b_lat = (major, minor) if a_curv <= b_curv else (minor, major)
    p0 = 3.0 * w / (2.0 * math.pi * a_long * b_lat)

    def out(v: np.ndarray) -> float | np.ndarray:
        return float(v) if np.ndim(v) == 0 else v

    return HertzSolution(
        load=out(w),
        constant=c_h,
        stiffness=out(k_h),
        deflection=out(delta),
        semi_axis_longitudinal=out(a_long),
        semi_axis_lateral=out(b_lat),
        max_pressure=out(p0),
    )


def hertz_constant(
    wheel_radius: float,
    rail_radius: float,
    *,
    wheel_transverse_radius: float = math.inf,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.3,
) -> float:
    """Hertz constant ``C_H`` [N/m^1.5] in ``F = C_H delta^{3/2}`` (independent of the load).

    Parameters
    ----------
    wheel_radius, rail_radius, wheel_transverse_radius, youngs_modulus, poisson : As `hertz_contact`.

    Returns
    -------
    float
    """
    return hertz_contact(
        1.0,
        wheel_radius,
        rail_radius,
        wheel_transverse_radius=wheel_transverse_radius,
        youngs_modulus=youngs_modulus,
        poisson=poisson,
    ).constant


def hertz_stiffness(
    load: ArrayLike,
    wheel_radius: float,
    rail_radius: float,
    *,
    wheel_transverse_radius: float = math.inf,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.3,
) -> float | np.ndarray:
    """Linearised contact stiffness ``k_H = 1.5 C_H^{2/3} W^{1/3}`` [N/m] at load ``W`` [N].

    The tangent stiffness ``dF/d delta`` at the static load: the contact spring
    of the reference paper (Sec. 2, "linearised Hertz contact spring").

    Parameters
    ----------
    load, wheel_radius, rail_radius, wheel_transverse_radius, youngs_modulus, poisson : As `hertz_contact`.

    Returns
    -------
    float or ndarray
        Shaped like `load`.
    """
    return hertz_contact(
        load,
        wheel_radius,
        rail_radius,
        wheel_transverse_radius=wheel_transverse_radius,
        youngs_modulus=youngs_modulus,
        poisson=poisson,
    ).stiffness


def contact_semi_axes(
    load: ArrayLike,
    wheel_radius: float,
    rail_radius: float,
    *,
    wheel_transverse_radius: float = math.inf,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.3,
) -> tuple[float | np.ndarray, float | np.ndarray]:
    """Semi-axes ``(a, b)`` [m] of the Hertz contact ellipse along and across the rail at load ``W`` [N].

    Parameters
    ----------
    load, wheel_radius, rail_radius, wheel_transverse_radius, youngs_modulus, poisson : As `hertz_contact`.

    Returns
    -------
    a, b : float or ndarray
    """
    c = hertz_contact(
        load,
        wheel_radius,
        rail_radius,
        wheel_transverse_radius=wheel_transverse_radius,
        youngs_modulus=youngs_modulus,
        poisson=poisson,
    )
    return c.semi_axis_longitudinal, c.semi_axis_lateral
