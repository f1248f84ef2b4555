"""Transfer functions ``H(k)`` of the contact filter (re-exported by `fourail.roughness.contact_filter`).

The theory, conventions and references are in that module's notes.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

from ..validation import check_finite_array, check_positive

__all__ = ["contact_filter_transfer", "contact_filter_1d", "contact_filter_2d"]

Weighting = Literal["uniform", "pressure"]


def _special():
    """``scipy.special``, imported on first use (it takes a quarter of a second)."""
    from scipy import special

    return special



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

    Raises
    ------
    InputError
        For a negative wavenumber, a non-positive half-length or an unknown
        weighting.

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

    Parameters
    ----------
    wavenumber : array_like
        Roughness wavenumber ``k = 2 pi / lambda`` [rad/m], >= 0.
    half_length : float
        Semi-axis ``a`` of the contact patch along the rail [m], > 0.
    weighting : {"uniform", "pressure"}
        Patch averaging; see `contact_filter_transfer` for the two weightings
        and their asymptotes.

    Returns
    -------
    ndarray
        ``|H(k)|^2`` [-], equal to 1 at ``k = 0``.

    Raises
    ------
    InputError
        For a negative wavenumber, a non-positive half-length or an unknown
        weighting.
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

    Raises
    ------
    InputError
        For a negative wavenumber or non-positive ``a``, ``b`` or ``alpha``.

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
