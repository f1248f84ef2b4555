"""Transfer functions ``H(k)`` of the contact filter (re-exported, with its theory, by `.contact_filter`)."""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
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
    """Amplitude transfer ``H(k)`` [-] (real, signed, ``H(0) = 1``) of the one-dimensional contact filter.

    Parameters
    ----------
    wavenumber : array_like
        Roughness wavenumber ``k = 2 pi / lambda`` [rad/m], >= 0.
    half_length : float
        Semi-axis ``a`` of the contact patch along the rail [m], > 0.
    weighting : {"uniform", "pressure"}
        Patch weight: the elliptical area (``2 J_1(ka)/(ka)``) or the Hertz pressure (``3 j_1(ka)/(ka)``).

    Returns
    -------
    ndarray
        ``H(k)`` [-], shaped like ``wavenumber``.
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
    wavenumber, half_length, weighting : As `contact_filter_transfer`.

    Returns
    -------
    ndarray
        ``|H(k)|^2`` [-], 1 at ``k = 0``.
    """
    return contact_filter_transfer(wavenumber, half_length, weighting=weighting) ** 2


def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w  # nodes and weights on [0, 1]


def contact_filter_2d(
    wavenumber: ArrayLike, half_length: float, half_width: float, alpha: float
) -> np.ndarray:
    r"""Power transfer ``|H(k)|^2`` [-] of the Remington/Thompson two-dimensional filter.

    Parameters
    ----------
    wavenumber : array_like
        Roughness wavenumber along the rail ``k`` [rad/m], >= 0.
    half_length, half_width : float
        Patch semi-axes along (``a``) and across (``b``) the rail [m], > 0.
    alpha : float
        Lateral correlation parameter [-], > 0: roughness of wavenumber ``k`` along the rail is spread
        evenly over lateral wavenumbers ``|k_y| <= alpha k`` (correlation width about ``1/(alpha k)``).

    Returns
    -------
    ndarray
        ``|H(k)|^2`` [-], 1 at ``k = 0``: the uniform patch transform ``2 J_1(q)/q``,
        ``q = sqrt((ka)^2 + (k_y b)^2)``, averaged over that band of ``k_y`` by Gauss-Legendre quadrature,

        .. math::
            |H(k)|^2 = \frac{1}{\beta}\int_0^{\beta}
              \Big[\frac{2 J_1(ka\sqrt{1+t^2})}{ka\sqrt{1+t^2}}\Big]^2 dt,
            \quad \beta = \alpha b / a.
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
    for n in sorted_unique(n_nodes):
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
