"""Hertz contact between wheel and rail, and the contact filter of the finite patch.

Hertz contact
-------------
Two elastic bodies of the same material touch at a point. In the rolling
direction ``x`` the wheel has its rolling radius ``R_w`` and the rail is
straight (infinite longitudinal radius); across the rail (``y``) the rail head
has its crown radius ``R_r`` and the wheel tread its transverse profile
radius (flat, i.e. infinite, by default). The gap between the undeformed
surfaces is ``h = A x^2 + B y^2`` with

.. math:: A = \\frac{1}{2 R_w}, \\qquad B = \\frac{1}{2}\\Big(\\frac{1}{R_r} + \\frac{1}{R_{w,t}}\\Big),

and full Hertz theory (Johnson 1985, Sec. 4.2) gives an elliptical patch with
semi-axes ``a`` (along ``x``) and ``b`` (along ``y``), the approach
``delta`` and ``F = C_H delta^{3/2}``. The eccentricity equation is solved by
root finding on the complete elliptic integrals, written in Carlson's
symmetric form (``scipy.special.elliprf``/``elliprd``) so that the nearly
circular and the very slender limits are both free of cancellation:
``K(m) = R_F(0, 1-m, 1)``, ``K(m) - E(m) = (m/3) R_D(0, 1-m, 1)`` and
``E(m)/(1-m) - K(m) = (m/3) R_D(0, 1, 1-m)``.

For the reference paper's wheel (``R_w = 0.575`` m, ``W = 100`` kN) on a rail
with a 0.3 m crown radius, steel ``E = 2.1e11`` Pa, ``nu = 0.3``, these
functions give ``C_H = 1.00e11 N/m^1.5`` and ``k_H = 1.50e9 N/m``
(``a = 7.98`` mm, ``b = 5.18`` mm, ``p0 = 1.16`` GPa). The paper states
``k_H = 1.4e9 N/m`` without giving the rail radius; full Hertz theory gives
that value for a crown radius of about 0.185 m. The empirical formula of
Jenkins et al. (1974), ``delta = G W^{2/3}`` with
``G = 4.57e-8 R_w^{-0.149} m/N^{2/3}``, gives ``k_H = 1.5 W^{1/3}/G = 1.40e9 N/m``
for the paper's wheel, which is probably where the paper's value comes from.
The difference is recorded here and in the tests, not tuned away.

Contact filter
--------------
A patch of half-length ``a`` cannot follow roughness of wavelength
comparable to ``2a``: the roughness that excites the wheel/track system is the
roughness averaged over the patch. For wavenumber ``k = 2 pi / lambda``
[rad/m] this module gives the power transfer ``|H(k)|^2`` of

* the one-dimensional filter (roughness the same across the patch width),
  with the patch-averaging weight either uniform over the elliptical area
  (``2 J_1(ka)/(ka)``) or the full Hertz pressure (``3 j_1(ka)/(ka)``), and
* the two-dimensional filter of Remington (1987) and Thompson (1993, 1996) for
  roughness that is incoherent across the patch width, with its correlation
  parameter ``alpha``,

their 1/3-octave band attenuations in dB, and their application to a sampled
periodic profile by FFT.

References
----------
K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, Ch. 4.
H. H. Jenkins et al., "The effect of track and vehicle parameters on
wheel/rail vertical dynamic forces", Railway Engineering Journal 3 (1974) 2-16.
S. P. Timoshenko and J. N. Goodier, *Theory of Elasticity*, 3rd ed., 1970,
Sec. 140 (table of the coefficients ``m`` and ``n``).
P. J. Remington, "Wheel/rail rolling noise, I: Theoretical analysis",
J. Acoust. Soc. Am. 81 (1987) 1805-1823.
D. J. Thompson, "Wheel-rail noise generation, part II: contact filter",
J. Sound Vib. 161 (1993) 421-446.
D. J. Thompson, "On the relationship between wheel and rail surface roughness
and rolling noise", J. Sound Vib. 193 (1996) 149-160.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..validation import InputError, check_finite, check_finite_array, check_positive


def _special():
    """``scipy.special``, imported on first use (it takes a quarter of a second)."""
    from scipy import special

    return special

__all__ = [
    "HertzContact",
    "effective_modulus",
    "hertz_contact",
    "hertz_constant",
    "hertz_stiffness",
    "contact_semi_axes",
    "contact_filter_transfer",
    "contact_filter_1d",
    "contact_filter_2d",
    "contact_filter_band_db",
    "apply_contact_filter",
]

Weighting = Literal["uniform", "pressure"]
FilterModel = Literal["1d", "2d"]


# ---------------------------------------------------------------------------
# Hertz contact
# ---------------------------------------------------------------------------


def effective_modulus(youngs_modulus: float = 2.1e11, poisson: float = 0.3) -> float:
    """Contact modulus ``E*`` [Pa] of two bodies of the same material.

    Parameters
    ----------
    youngs_modulus : float
        Young's modulus ``E`` [Pa], > 0.
    poisson : float
        Poisson's ratio ``nu`` [-], in (-1, 0.5].

    Returns
    -------
    float
        ``E* = E / (2 (1 - nu^2))`` [Pa], i.e.
        ``1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2`` with equal materials.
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
    """Minor/major semi-axis ratio ``g = b/a <= 1`` for curvature ratio ``B/A >= 1``.

    Solves ``B/A = R_D(0, 1, g^2) / R_D(0, g^2, 1)``, which is Johnson's
    ``((a/b)^2 E(e) - K(e)) / (K(e) - E(e))`` with ``e^2 = 1 - g^2``.
    """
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
class HertzContact:
    """Result of a Hertz contact calculation (see `hertz_contact`).

    Attributes
    ----------
    load : float or ndarray
        Normal load ``W`` [N].
    constant : float
        ``C_H`` in ``F = C_H delta^{3/2}`` [N/m^1.5].
    stiffness : float or ndarray
        Linearised stiffness ``k_H = dF/d delta = 1.5 C_H^{2/3} W^{1/3}`` [N/m].
    deflection : float or ndarray
        Mutual approach ``delta = (W / C_H)^{2/3}`` [m].
    semi_axis_longitudinal : float or ndarray
        Semi-axis ``a`` of the contact ellipse in the rolling direction [m].
    semi_axis_lateral : float or ndarray
        Semi-axis ``b`` across the rail [m].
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
) -> HertzContact:
    """Full Hertz solution for a wheel on a rail head.

    Parameters
    ----------
    load : float or array_like
        Normal load ``W`` [N], > 0.
    wheel_radius : float
        Rolling radius of the wheel ``R_w`` [m], > 0.
    rail_radius : float
        Transverse (crown) radius of the rail head ``R_r`` [m], > 0; the rail
        is straight along its length.
    wheel_transverse_radius : float, optional
        Transverse radius of the wheel tread ``R_wt`` [m]: positive convex,
        negative concave (then ``|R_wt| > R_r``), ``inf`` (default) flat.
    youngs_modulus : float, optional
        Young's modulus of wheel and rail [Pa] (default 2.1e11).
    poisson : float, optional
        Poisson's ratio [-] (default 0.3).

    Returns
    -------
    HertzContact
        ``C_H``, ``k_H``, ``delta``, semi-axes and peak pressure.

    Raises
    ------
    InputError
        For non-positive loads or radii, or a non-convex gap.

    Notes
    -----
    With ``A'`` the smaller and ``B'`` the larger relative curvature and
    ``g = b'/a' <= 1`` the ratio of the semi-axes lying along them (the major
    axis lies along the direction of smaller curvature),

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

    return HertzContact(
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
    """Hertz constant ``C_H`` [N/m^1.5] in ``F = C_H delta^{3/2}``.

    Parameters are those of `hertz_contact` (radii in m, modulus in Pa); the
    constant does not depend on the load.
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

    Parameters are those of `hertz_contact`. This is the tangent stiffness
    ``dF/d delta`` of ``F = C_H delta^{3/2}`` at the static load, the contact
    spring of the reference paper (Sec. 2, "linearised Hertz contact spring").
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
    """Semi-axes ``(a, b)`` [m] of the Hertz contact ellipse at load ``W`` [N].

    ``a`` lies along the rail (rolling direction), ``b`` across it. Parameters
    are those of `hertz_contact`.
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


# ---------------------------------------------------------------------------
# Contact filter
# ---------------------------------------------------------------------------


def _check_wavenumber(wavenumber: ArrayLike) -> np.ndarray:
    k = check_finite_array("wavenumber", wavenumber)
    if np.any(k < 0):
        raise InputError("wavenumber must be >= 0 rad/m")
    return k


def _check_weighting(weighting: str) -> str:
    if weighting not in ("uniform", "pressure"):
        raise InputError(f"weighting must be 'uniform' or 'pressure', got {weighting!r}")
    return weighting


def contact_filter_transfer(
    wavenumber: ArrayLike, half_length: float, *, weighting: Weighting = "uniform"
) -> np.ndarray:
    """Amplitude transfer ``H(k)`` (real, signed) of the one-dimensional contact filter.

    Parameters
    ----------
    wavenumber : array_like
        Roughness wavenumber ``k = 2 pi / lambda`` [rad/m], >= 0.
    half_length : float
        Semi-axis ``a`` of the contact patch along the rail [m], > 0.
    weighting : {"uniform", "pressure"}
        How the roughness is averaged over the patch (see Notes).

    Returns
    -------
    ndarray
        ``H(k)`` [-], with ``H(0) = 1``.

    Notes
    -----
    The roughness is taken to be the same across the patch width (perfect
    lateral correlation) and the effective roughness is a weighted mean over
    the patch, ``z_eff(x0) = int w(x) z(x0 + x) dx``, so that
    ``H(k) = int w(x) exp(i k x) dx`` (real, since ``w`` is even).

    * ``"uniform"``: every point of the elliptical area counts equally. The
      chord of the ellipse at ``x`` is proportional to ``sqrt(1 - x^2/a^2)``,
      so ``w`` is semi-elliptical and ``H = 2 J_1(ka)/(ka)``. The same form
      follows from weighting by the Hertz pressure along the centre line,
      ``p(x, 0) ~ sqrt(1 - x^2/a^2)``. It is the ``alpha -> 0`` limit of the
      two-dimensional filter (`contact_filter_2d`). At short wavelength
      ``|H|^2 -> (8/pi) cos^2(ka - 3 pi/4)/(ka)^3``: the band-averaged filter
      falls as ``4/(pi (ka)^3)``, i.e. 30 dB per decade (9 dB per octave).
    * ``"pressure"``: weighting by the Hertz pressure
      ``p ~ sqrt(1 - x^2/a^2 - y^2/b^2)`` integrated across the width, which
      is parabolic, ``w ~ 1 - x^2/a^2``; then
      ``H = 3 j_1(ka)/(ka) = 3 (sin ka - ka cos ka)/(ka)^3`` (spherical
      Bessel function). At short wavelength ``|H|^2 -> 9 cos^2(ka)/(ka)^4``:
      band-averaged ``9/(2 (ka)^4)``, 40 dB per decade (12 dB per octave).
    """
    k = _check_wavenumber(wavenumber)
    a = check_positive("half_length", half_length, "m")
    _check_weighting(weighting)
    x = k * a
    small = x < 1e-4
    xs = np.where(small, 1.0, x)
    if weighting == "uniform":
        h = 2.0 * _special().j1(xs) / xs
        h_small = 1.0 - x**2 / 8.0
    else:
        h = 3.0 * _special().spherical_jn(1, xs) / xs
        h_small = 1.0 - x**2 / 10.0
    return np.where(small, h_small, h)


def contact_filter_1d(
    wavenumber: ArrayLike, half_length: float, *, weighting: Weighting = "uniform"
) -> np.ndarray:
    """Power transfer ``|H(k)|^2`` [-] of the one-dimensional contact filter.

    ``wavenumber`` in rad/m (>= 0), ``half_length`` ``a`` in m; see
    `contact_filter_transfer` for the two weightings and their asymptotes.
    """
    return contact_filter_transfer(wavenumber, half_length, weighting=weighting) ** 2


def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w  # nodes and weights on [0, 1]


def contact_filter_2d(
    wavenumber: ArrayLike, half_length: float, half_width: float, alpha: float
) -> np.ndarray:
    """Power transfer ``|H(k)|^2`` [-] of the Remington/Thompson two-dimensional filter.

    Parameters
    ----------
    wavenumber : array_like
        Roughness wavenumber along the rail ``k`` [rad/m], >= 0.
    half_length : float
        Patch semi-axis along the rail ``a`` [m], > 0.
    half_width : float
        Patch semi-axis across the rail ``b`` [m], > 0.
    alpha : float
        Lateral correlation parameter [-], > 0: the roughness of wavenumber
        ``k`` along the rail is spread evenly over lateral wavenumbers
        ``|k_y| <= alpha k``, i.e. its lateral correlation width is about
        ``1/(alpha k)`` — proportional to the wavelength.

    Returns
    -------
    ndarray
        ``|H(k)|^2`` [-], equal to 1 at ``k = 0``.

    Notes
    -----
    The roughness is averaged uniformly over the elliptical patch, whose
    two-dimensional transform is ``2 J_1(q)/q`` with
    ``q = sqrt((k a)^2 + (k_y b)^2)``. Averaging ``|2 J_1(q)/q|^2`` over the
    band ``|k_y| <= alpha k`` and substituting ``k_y b = k a tan(psi)`` gives
    the form of Remington (1987) used by Thompson (1993),

    .. math::
        |H(k)|^2 = \\frac{4}{\\alpha (b/a) (ka)^2}
        \\int_0^{\\arctan(\\alpha b/a)} J_1^2(ka \\sec\\psi)\\, d\\psi
        = \\frac{1}{\\beta}\\int_0^{\\beta}
          \\Big[\\frac{2 J_1(ka\\sqrt{1+t^2})}{ka\\sqrt{1+t^2}}\\Big]^2 dt,
        \\quad \\beta = \\alpha b / a,

    evaluated here in the second form by Gauss-Legendre quadrature with
    enough nodes to resolve the oscillation of ``J_1^2``. Limits: ``1`` as
    ``k -> 0``; the one-dimensional ``|2 J_1(ka)/(ka)|^2`` as
    ``alpha -> 0``; and at short wavelength

    .. math:: |H(k)|^2 \\to \\frac{4}{\\pi \\sqrt{1 + \\beta^2}\\,(ka)^3},

    a fall of 30 dB per decade (9 dB per octave). The lateral averaging fills
    in the zeros of the one-dimensional filter; a ripple about the asymptote
    remains whose relative size decays as ``(ka)^{-1/2}`` and which averages
    out over a 1/3-octave band.
    """
    k = _check_wavenumber(wavenumber)
    a = check_positive("half_length", half_length, "m")
    b = check_positive("half_width", half_width, "m")
    al = check_positive("alpha", alpha)
    beta = al * b / a
    x = (k * a).ravel()
    # |2J1(u)/u|^2 has period ~pi in u; u spans ka .. ka*sqrt(1+beta^2).
    periods = x * (math.sqrt(1.0 + beta * beta) - 1.0) / math.pi
    n_nodes = 2 ** np.ceil(np.log2(64.0 + 16.0 * periods)).astype(int)
    out = np.empty_like(x)
    for n in np.unique(n_nodes):
        idx = np.flatnonzero(n_nodes == n)
        t, w = _gauss_legendre(int(n))
        root = np.sqrt(1.0 + (beta * t) ** 2)
        rows = max(1, 2**22 // int(n))  # bound the work array to ~32 MB
        for start in range(0, idx.size, rows):
            sel = idx[start : start + rows]
            u = x[sel, None] * root[None, :]
            small = u < 1e-4
            us = np.where(small, 1.0, u)
            f = np.where(small, 1.0 - u**2 / 8.0, 2.0 * _special().j1(us) / us) ** 2
            out[sel] = f @ w
    return out.reshape(k.shape)


def _band_wavenumbers(centre_wavelength: np.ndarray, points: int, half_length: float) -> list[np.ndarray]:
    from ..bands import band_edges

    short, long_ = band_edges(centre_wavelength)
    out = []
    for lo, hi in zip(np.atleast_1d(short), np.atleast_1d(long_)):
        k_lo, k_hi = 2 * math.pi / hi, 2 * math.pi / lo
        # |H|^2 oscillates with period ~pi/a in k: resolve it within the band.
        n = max(points, int(math.ceil(16.0 * (k_hi - k_lo) * half_length / math.pi)))
        edges = np.geomspace(k_lo, k_hi, n + 1)
        out.append(np.sqrt(edges[:-1] * edges[1:]))
    return out


def contact_filter_band_db(
    wavelength_m: ArrayLike,
    half_length: float,
    *,
    model: FilterModel = "1d",
    weighting: Weighting = "uniform",
    half_width: float | None = None,
    alpha: float | None = None,
    points_per_band: int = 64,
) -> np.ndarray:
    """Contact-filter attenuation in 1/3-octave wavelength bands [dB].

    Parameters
    ----------
    wavelength_m : array_like
        Band centre wavelengths [m] (IEC 61260-1 base-10 centres or their
        nominal values; see `fourail.roughness.spectrum.band_edges`).
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model : {"1d", "2d"}
        `contact_filter_1d` (with ``weighting``) or `contact_filter_2d`
        (needs ``half_width`` [m] and ``alpha`` [-]).
    points_per_band : int
        Minimum number of wavenumbers per band; more are used where ``|H|^2``
        oscillates within the band.

    Returns
    -------
    ndarray
        ``10 log10 <|H|^2>`` [dB] (<= 0), the band mean taken with the
        roughness energy spread evenly over ``ln k`` within each band (a
        spectrum flat in its 1/3-octave band level density). Add it to a
        roughness level to obtain the filtered level.
    """
    lam = check_finite_array("wavelength_m", wavelength_m)
    if np.any(lam <= 0):
        raise InputError("wavelength_m must be > 0 m")
    a = check_positive("half_length", half_length, "m")
    if not isinstance(points_per_band, (int, np.integer)) or points_per_band < 1:
        raise InputError(f"points_per_band must be an integer >= 1, got {points_per_band!r}")
    if model == "1d":
        _check_weighting(weighting)

        def power(k: np.ndarray) -> np.ndarray:
            return contact_filter_1d(k, a, weighting=weighting)

    elif model == "2d":
        if half_width is None or alpha is None:
            raise InputError("model '2d' needs half_width [m] and alpha [-]")

        def power(k: np.ndarray) -> np.ndarray:
            return contact_filter_2d(k, a, half_width, alpha)

    else:
        raise InputError(f"model must be '1d' or '2d', got {model!r}")
    flat = lam.ravel()
    means = np.array([power(k).mean() for k in _band_wavenumbers(flat, int(points_per_band), a)])
    return (10.0 * np.log10(means)).reshape(lam.shape)


def apply_contact_filter(
    z: ArrayLike,
    period_length: float,
    half_length: float,
    *,
    model: FilterModel = "1d",
    weighting: Weighting = "uniform",
    half_width: float | None = None,
    alpha: float | None = None,
) -> np.ndarray:
    """Filter a sampled periodic roughness profile by the contact filter (FFT).

    Parameters
    ----------
    z : array_like
        Roughness [m] sampled at ``x_i = x_0 + i * period_length / n`` along
        the last axis (one period, ``n`` samples, without the repeated end
        point); leading axes are separate profiles.
    period_length : float
        Period ``N L`` [m].
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model, weighting, half_width, alpha
        As in `contact_filter_band_db`.

    Returns
    -------
    ndarray
        Filtered roughness [m], same shape as ``z``. The mean is kept.

    Notes
    -----
    Line ``m`` (wavenumber ``2 pi m / (N L)``) is multiplied by the signed
    ``H(k)`` of `contact_filter_transfer` for ``model="1d"`` (the exact patch
    average of laterally uniform roughness, phase included) and by
    ``sqrt(|H|^2)`` of `contact_filter_2d` for ``model="2d"``, which is a
    statistical (power) filter with no phase of its own.
    """
    zz = check_finite_array("z", z)
    if zz.ndim == 0 or zz.shape[-1] < 2:
        raise InputError("z must hold at least 2 samples along its last axis")
    p = check_positive("period_length", period_length, "m")
    a = check_positive("half_length", half_length, "m")
    n = zz.shape[-1]
    k = 2.0 * math.pi * np.arange(n // 2 + 1) / p
    if model == "1d":
        h = contact_filter_transfer(k, a, weighting=weighting)
    elif model == "2d":
        if half_width is None or alpha is None:
            raise InputError("model '2d' needs half_width [m] and alpha [-]")
        h = np.sqrt(contact_filter_2d(k, a, half_width, alpha))
    else:
        raise InputError(f"model must be '1d' or '2d', got {model!r}")
    return np.fft.irfft(np.fft.rfft(zz, axis=-1) * h, n=n, axis=-1)
