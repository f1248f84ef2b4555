"""The base class of the periodic roughness types and the rational wavelength decomposition (paper Eq. 8).

Re-exported by `fourail.roughness.periodic` (see its conventions).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

from ..validation import check_positive

__all__ = ["Roughness", "decompose_wavelength", "WAVELENGTH_RTOL", "MAX_PERIOD_BAYS"]

#: Default relative tolerance of the rational approximation of L/lambda.
WAVELENGTH_RTOL = 1e-6
#: Default cap on the number of bays N of the roughness period.
MAX_PERIOD_BAYS = 64


def decompose_wavelength(
    wavelength: float, sleeper_spacing: float, *, rtol: float = WAVELENGTH_RTOL, max_bays: int = MAX_PERIOD_BAYS
) -> tuple[int, int, int]:
    """Write ``L/lambda = k + n/N`` with integers ``k >= 0``, ``0 <= n < N`` (paper Eq. 8).

    Parameters
    ----------
    wavelength, sleeper_spacing : float
        Roughness wavelength ``lambda`` and sleeper spacing ``L`` [m].
    rtol : float
        Accepted relative error of ``k + n/N`` against ``L/lambda``.
    max_bays : int
        Largest period ``N`` [bays]; `InputError` if none up to it is within ``rtol``.

    Returns
    -------
    (k, N, n) : tuple of int
        ``n/N`` in lowest terms (``n = 0, N = 1`` when ``L/lambda`` is an integer).
    """
    lam = check_positive("roughness.wavelength", wavelength, "m")
    ratio = sleeper_spacing / lam
    frac = Fraction(ratio).limit_denominator(max_bays)
    if abs(float(frac) - ratio) > rtol * ratio:
        raise InputError(
            f"roughness.wavelength {lam:g} m: L/lambda = {ratio:.10g} has no representation "
            f"k + n/N with N <= {max_bays} within relative tolerance {rtol:g}; "
            f"choose a wavelength L/(k + n/N) or raise the cap on N"
        )
    k = frac.numerator // frac.denominator
    rem = frac - k
    return int(k), int(rem.denominator), int(rem.numerator)


class Roughness:
    """Base of the periodic roughness types: callable as ``z(x)`` [m], with `period_bays` and `coefficients`."""

    def period_bays(self, sleeper_spacing: float) -> int:
        """Period ``N`` [bays]: the smallest ``N >= 1`` with ``z(x + N L) = z(x)`` (paper Eq. 8).

        Parameters
        ----------
        sleeper_spacing : float
            Sleeper spacing ``L`` [m].

        Returns
        -------
        int
            ``N``; `InputError` if it exceeds the cap of bays or the roughness refers to another ``L``.
        """
        raise NotImplementedError

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        """Complex coefficients ``Z[n, k + K]`` [m], ``n < N``, ``|k| <= K`` (paper Eqs. 6-7).

        Parameters
        ----------
        sleeper_spacing : float
            Sleeper spacing ``L`` [m].
        harmonics : int
            Truncation ``K`` of the solver; a roughness needing orders beyond it raises `InputError`.

        Returns
        -------
        ndarray, shape (N, 2K+1)
            Row ``n`` holds the wavenumbers ``(k + n/N) 2 pi / L``, ``k = -K .. K`` (Eq. 6).
        """
        raise NotImplementedError

    def __call__(self, x: ArrayLike) -> np.ndarray:
        """Heights ``z(x)`` [m], positive upwards, shaped like ``x`` [m] (``x = 0`` on a sleeper)."""
        raise NotImplementedError

    @property
    def max_height(self) -> float:
        """An upper bound of ``|z(x)|`` [m] (exact for a single harmonic)."""
        raise NotImplementedError

    def is_smooth(self) -> bool:
        """True for a smooth rail (no roughness excitation).

        Returns
        -------
        bool
        """
        return False
